// SPDX-License-Identifier: MIT
#include "dgap/render/video.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "support/test_paths.hpp"

namespace dgap::render {
namespace {

/// Sets PATH for the scope of one test and restores it afterwards.
class ScopedPath {
 public:
  explicit ScopedPath(const std::string& value) {
    const char* old = std::getenv("PATH");
    had_ = old != nullptr;
    if (had_) old_ = old;
    ::setenv("PATH", value.c_str(), 1);
  }
  ~ScopedPath() {
    if (had_) {
      ::setenv("PATH", old_.c_str(), 1);
    } else {
      ::unsetenv("PATH");
    }
  }
  ScopedPath(const ScopedPath&) = delete;
  ScopedPath& operator=(const ScopedPath&) = delete;

 private:
  bool had_{false};
  std::string old_;
};

TEST(VideoTest, MissingFfmpegReturnsFalseWithActionableMessage) {
  const std::string empty_bin = test::TempDir("video_no_ffmpeg");
  const std::string frames = test::TempDir("video_frames");
  const ScopedPath path(empty_bin);
  std::string message;
  EXPECT_FALSE(EncodeVideo(frames, 10.0, frames + "/../out.mp4", &message));
  EXPECT_NE(message.find("ffmpeg not found"), std::string::npos) << message;
  EXPECT_NE(message.find("apt-get install ffmpeg"), std::string::npos) << message;
  EXPECT_NE(message.find(frames), std::string::npos) << message;
}

TEST(VideoTest, FindInPathSearchesEveryEntry) {
  const std::string empty_bin = test::TempDir("video_path_search");
  const ScopedPath path(empty_bin + ":/bin:/usr/bin");
  EXPECT_FALSE(FindInPath("sh").empty());
  EXPECT_TRUE(FindInPath("definitely-not-a-program-dgap").empty());
}

}  // namespace
}  // namespace dgap::render
