#pragma once
// Why rendering did not happen or stopped, so the command line can map it to an exit status
// (2 bad options, 3 no GL context / no encoder, 1 output failed mid-way).

#include <string>
#include <utility>

namespace tacsim::render {

enum class RenderFailure {
  kNone,
  kBadOptions,   ///< frame size, fps, paths: the user's input
  kUnavailable,  ///< no GL context could be made, no display, no ffmpeg: rendering skipped
  kOutput,       ///< writing frames failed part-way
};

struct RenderError {
  RenderFailure kind = RenderFailure::kNone;
  std::string message;  ///< one line

  bool ok() const { return kind == RenderFailure::kNone; }
  static RenderError Make(RenderFailure kind, std::string message) {
    return RenderError{kind, std::move(message)};
  }
};

}  // namespace tacsim::render
