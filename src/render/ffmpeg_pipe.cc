#include "render/ffmpeg_pipe.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <vector>

extern char** environ;

namespace tacsim::render {
namespace {

std::string FormatFps(double fps) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", fps);
  return text;
}

}  // namespace

std::unique_ptr<FfmpegPipe> FfmpegPipe::Open(const std::string& path, int width, int height,
                                             double fps, std::string* error) {
  // a dead ffmpeg must show up as a failed write, not kill tacsim with SIGPIPE
  std::signal(SIGPIPE, SIG_IGN);
  int fds[2];
  if (pipe(fds) != 0) {
    *error = std::string("cannot create a pipe to ffmpeg: ") + std::strerror(errno);
    return nullptr;
  }
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::string rate = FormatFps(fps);
  std::vector<std::string> args = {
      "ffmpeg",   "-hide_banner", "-loglevel", "error",      "-y",      "-f",      "rawvideo",
      "-pix_fmt", "rgb24",        "-s",        size,         "-r",      rate,      "-i",
      "-",        "-vf",          "vflip",     "-c:v",       "libx264", "-preset", "veryfast",
      "-pix_fmt", "yuv420p",      "-movflags", "+faststart", path};
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  pid_t pid = -1;
  const int spawned = posix_spawnp(&pid, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[0]);
  if (spawned != 0) {
    close(fds[1]);
    *error = std::string("cannot start ffmpeg (Debian: ffmpeg): ") + std::strerror(spawned);
    return nullptr;
  }
  std::unique_ptr<FfmpegPipe> result(new FfmpegPipe());
  result->path_ = path;
  result->frame_bytes_ = static_cast<size_t>(width) * height * 3;
  result->fd_ = fds[1];
  result->pid_ = pid;
  return result;
}

FfmpegPipe::~FfmpegPipe() {
  std::string ignored;
  Close(&ignored);
}

bool FfmpegPipe::Write(const unsigned char* rgb) {
  if (fd_ < 0) return false;
  size_t written = 0;
  while (written < frame_bytes_) {
    const ssize_t n = write(fd_, rgb + written, frame_bytes_ - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    written += static_cast<size_t>(n);
  }
  return true;
}

bool FfmpegPipe::Close(std::string* error) {
  if (pid_ < 0) return true;
  if (fd_ >= 0) close(fd_);
  fd_ = -1;
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    *error = "ffmpeg failed writing " + path_ + " (exit status " +
             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")";
    return false;
  }
  return true;
}

}  // namespace tacsim::render
