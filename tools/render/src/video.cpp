// SPDX-License-Identifier: MIT
#include "dgap/render/video.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "dgap/render/frame_sampler.hpp"

extern char** environ;

namespace dgap::render {
namespace {

void SetMessage(std::string* message, std::string text) {
  if (message != nullptr) *message = std::move(text);
}

bool IsExecutableFile(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

// Runs argv[0] (a full path) with stdout and stderr appended to `log_path`; returns the wait
// status, or -1 with errno set when the process could not be started.
int RunProcess(const std::vector<std::string>& args, const std::string& log_path) {
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    errno = rc;
    return -1;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return status;
}

}  // namespace

std::string FindInPath(const std::string& name) {
  if (name.find('/') != std::string::npos) return IsExecutableFile(name) ? name : "";
  const char* path = std::getenv("PATH");
  if (path == nullptr) return "";
  const std::string dirs(path);
  std::size_t begin = 0;
  while (begin <= dirs.size()) {
    std::size_t end = dirs.find(':', begin);
    if (end == std::string::npos) end = dirs.size();
    // An empty PATH entry means the current directory (POSIX).
    const std::string dir = end > begin ? dirs.substr(begin, end - begin) : ".";
    const std::string candidate = dir + "/" + name;
    if (IsExecutableFile(candidate)) return candidate;
    begin = end + 1;
  }
  return "";
}

bool EncodeVideo(const std::string& frames_dir, double fps, const std::string& out_mp4,
                 std::string* message) {
  const std::string ffmpeg = FindInPath("ffmpeg");
  if (ffmpeg.empty()) {
    SetMessage(message,
               "ffmpeg not found in PATH; install it with `apt-get install ffmpeg` to get "
               "a video; frames are in " +
                   frames_dir);
    return false;
  }
  if (!(std::isfinite(fps) && fps > 0.0)) {
    SetMessage(message, "video frame rate must be > 0 (got " + std::to_string(fps) + ")");
    return false;
  }
  const std::string first_frame = frames_dir + "/" + FrameFileName(0);
  std::error_code ec;
  if (!std::filesystem::exists(first_frame, ec)) {
    SetMessage(message, "no frames to encode: " + first_frame + " does not exist");
    return false;
  }
  char fps_text[32];
  std::snprintf(fps_text, sizeof(fps_text), "%g", fps);
  const std::string log_path = out_mp4 + ".log";
  // yuv420p for player compatibility; H.264 needs even sides, hence the pad filter.
  const std::vector<std::string> args = {ffmpeg,
                                         "-nostdin",
                                         "-y",
                                         "-loglevel",
                                         "error",
                                         "-framerate",
                                         fps_text,
                                         "-i",
                                         frames_dir + "/frame_%06d.png",
                                         "-vf",
                                         "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                         "-c:v",
                                         "libx264",
                                         "-pix_fmt",
                                         "yuv420p",
                                         out_mp4};
  const int status = RunProcess(args, log_path);
  if (status == -1) {
    SetMessage(message, "cannot run " + ffmpeg + ": " + std::strerror(errno));
    return false;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    SetMessage(message, "ffmpeg failed (exit status " + std::to_string(code) + ") encoding " +
                            frames_dir + "; see " + log_path + "; frames are kept");
    return false;
  }
  std::filesystem::remove(log_path, ec);
  SetMessage(message, "video written to " + out_mp4);
  return true;
}

}  // namespace dgap::render
