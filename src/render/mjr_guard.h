#pragma once
// mjr_makeContext without MuJoCo's exit: a failing call (no usable GL, missing extensions) comes
// back as false with MuJoCo's message instead of ending the process (pitfall P4).

#include <mujoco/mujoco.h>

#include <string>

namespace tacsim::render {

/// Calls mjr_makeContext for the current context; false and MuJoCo's message in `*error` when it
/// reports an error. Call it only with a context current (gl_context.h, the viewer's GLFW
/// window). `con` is left in its default state then (its GL objects are not freed).
bool GuardedMakeContext(const mjModel* m, mjrContext* con, int fontscale, std::string* error);

}  // namespace tacsim::render
