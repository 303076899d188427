// SPDX-License-Identifier: MIT
#pragma once

// MP4 encoding of a frames directory through an external `ffmpeg`, when one is installed.

#include <string>

namespace dgap::render {

/// Full path of the executable `name` found in the PATH environment variable, or "" if none.
std::string FindInPath(const std::string& name);

/// Encodes `frames_dir`/frame_%06d.png (see FrameFileName) at `fps` frames per second into the
/// H.264 MP4 `out_mp4` by running ffmpeg. Returns false with a message a user can act on when
/// ffmpeg is not in PATH ("ffmpeg not found; install it with apt-get install ffmpeg; frames are
/// in ...") or when ffmpeg fails; true with a short confirmation otherwise. Never throws for
/// these expected outcomes. `message` may be null.
bool EncodeVideo(const std::string& frames_dir, double fps, const std::string& out_mp4,
                 std::string* message);

}  // namespace dgap::render
