#pragma once
// H.264 MP4 encoding by an ffmpeg child process fed raw RGB frames through a pipe (libx264,
// yuv420p; OpenGL's bottom-up rows flipped by ffmpeg's vflip). No shell: the output path is
// passed as one argument.

#include <sys/types.h>

#include <memory>
#include <string>

namespace tacsim::render {

class FfmpegPipe {
 public:
  /// Starts `ffmpeg` writing `path`; nullptr and `*error` when it cannot be started.
  static std::unique_ptr<FfmpegPipe> Open(const std::string& path, int width, int height,
                                          double fps, std::string* error);
  ~FfmpegPipe();
  FfmpegPipe(const FfmpegPipe&) = delete;
  FfmpegPipe& operator=(const FfmpegPipe&) = delete;

  /// Sends one width x height x 3 RGB frame (rows bottom-up); false when ffmpeg has gone.
  bool Write(const unsigned char* rgb);
  /// Ends the stream and waits for ffmpeg; false and `*error` when it failed.
  bool Close(std::string* error);

 private:
  FfmpegPipe() = default;

  std::string path_;
  size_t frame_bytes_ = 0;
  int fd_ = -1;
  pid_t pid_ = -1;
};

}  // namespace tacsim::render
