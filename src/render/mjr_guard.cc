#include "render/mjr_guard.h"

#include <csetjmp>

namespace tacsim::render {
namespace {

// MuJoCo is C: its error handler must not throw, so it jumps back here (as src/sim does for
// mj_step); the handler is ours only for the duration of the call
thread_local std::jmp_buf* active_guard = nullptr;
thread_local std::string guard_message;

void OnMakeContextError(const char* message) {
  guard_message = message;
  if (active_guard != nullptr) std::longjmp(*active_guard, 1);
}

}  // namespace

bool GuardedMakeContext(const mjModel* m, mjrContext* con, int fontscale, std::string* error) {
  void (*previous_handler)(const char*) = mju_user_error;
  guard_message.clear();
  std::jmp_buf guard;
  if (setjmp(guard) != 0) {
    active_guard = nullptr;
    mju_user_error = previous_handler;
    mjr_defaultContext(con);
    *error = "MuJoCo cannot use the GL context: " + guard_message;
    return false;
  }
  active_guard = &guard;
  mju_user_error = OnMakeContextError;
  mjr_makeContext(m, con, fontscale);
  active_guard = nullptr;
  mju_user_error = previous_handler;
  return true;
}

}  // namespace tacsim::render
