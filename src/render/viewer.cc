#include "render/viewer.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "render/camera_rig.h"
#include "render/png_io.h"
#include "render/run_overlay.h"
#include "render/scene_renderer.h"

namespace tacsim::render {
namespace {

constexpr double kMinSpeed = 0.125, kMaxSpeed = 8.0;
// a slow machine falls behind real time instead of piling up work [us]
constexpr int64_t kMaxLag_us = 200000;

std::string& LastGlfwError() {
  static std::string text;
  return text;
}

void OnGlfwError(int code, const char* description) {
  LastGlfwError() = std::string(description) + " (GLFW error " + std::to_string(code) + ")";
}

// glfwInit / glfwTerminate
class GlfwSession {
 public:
  GlfwSession() {
    glfwSetErrorCallback(OnGlfwError);
    ok_ = glfwInit() == GLFW_TRUE;
  }
  ~GlfwSession() {
    if (ok_) glfwTerminate();
  }
  bool ok() const { return ok_; }

 private:
  bool ok_ = false;
};

struct WindowDeleter {
  void operator()(GLFWwindow* window) const { glfwDestroyWindow(window); }
};

CameraMode NextCamera(CameraMode mode) {
  switch (mode) {
    case CameraMode::kSide:
      return CameraMode::kTop;
    case CameraMode::kTop:
      return CameraMode::kFollow;
    case CameraMode::kFollow:
      return CameraMode::kFree;
    case CameraMode::kFree:
      return CameraMode::kSide;
  }
  return CameraMode::kSide;
}

class Viewer {
 public:
  Viewer(sim::Simulation* simulation, const ViewerOptions& options)
      : simulation_(simulation),
        options_(options),
        mode_(options.frame.camera),
        speed_(std::clamp(options.speed, kMinSpeed, kMaxSpeed)),
        paused_(options.start_paused) {}

  RenderError Run();

 private:
  RenderError Open();
  int64_t SimTimeMicros() const {
    return simulation_->plant().clock().ToMicros(simulation_->tick());
  }
  void AdvanceTo(int64_t target_us);
  CameraPose Draw();
  RenderError SaveScreenshot();
  void FormatExtras(std::string* titles, std::string* values) const;

  static Viewer* From(GLFWwindow* window) {
    return static_cast<Viewer*>(glfwGetWindowUserPointer(window));
  }
  static void OnKey(GLFWwindow* window, int key, int scancode, int action, int mods);
  static void OnChar(GLFWwindow* window, unsigned int codepoint);
  static void OnMouseButton(GLFWwindow* window, int button, int action, int mods);
  static void OnCursor(GLFWwindow* window, double x, double y);
  static void OnScroll(GLFWwindow* window, double dx, double dy);
  void MoveFreeCamera(int action, double dx, double dy);

  sim::Simulation* simulation_;
  ViewerOptions options_;
  CameraMode mode_;
  double speed_;
  bool paused_;
  int step_requests_ = 0;
  bool running_ = true;
  int64_t target_us_ = 0;

  GlfwSession glfw_;
  std::unique_ptr<GLFWwindow, WindowDeleter> window_;
  // after the window: its GL objects go before the context
  std::unique_ptr<SceneRenderer> renderer_;
  std::unique_ptr<CameraRig> rig_;
  RunOverlay overlay_;
  CameraPose last_pose_;
  mjrRect viewport_{0, 0, 0, 0};

  // mouse
  bool button_left_ = false, button_right_ = false, button_middle_ = false;
  double cursor_x_ = 0.0, cursor_y_ = 0.0;
};

RenderError Viewer::Open() {
  if (!glfw_.ok()) {
    return RenderError::Make(RenderFailure::kUnavailable,
                             "no display for the viewer: " + LastGlfwError() +
                                 " (run it under `xvfb-run -a` on a headless machine)");
  }
  const FrameOptions& frame = options_.frame;
  glfwWindowHint(GLFW_SAMPLES, frame.quality == Quality::kHigh ? 4 : 0);
  const std::string title = "tacsim view: " + simulation_->scenario().name;
  window_.reset(glfwCreateWindow(frame.width, frame.height, title.c_str(), nullptr, nullptr));
  if (!window_) {
    return RenderError::Make(RenderFailure::kUnavailable,
                             "cannot open a GL window: " + LastGlfwError());
  }
  glfwMakeContextCurrent(window_.get());
  if (glfwGetCurrentContext() != window_.get()) {
    return RenderError::Make(RenderFailure::kUnavailable, "the window's GL context is not current");
  }
  glfwSwapInterval(options_.screenshot_path.empty() ? 1 : 0);
  std::string message;
  const mjModel* m = simulation_->plant().world().model();
  renderer_ = SceneRenderer::Create(m, mjFB_WINDOW, frame, &message);
  if (!renderer_) return RenderError::Make(RenderFailure::kUnavailable, message);

  const mjData* d = simulation_->plant().world().data();
  const int body = simulation_->plant().world().ids().body;
  rig_ = std::make_unique<CameraRig>(
      ModelWall(m, d),
      Eigen::Vector3d(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]));
  glfwSetWindowUserPointer(window_.get(), this);
  glfwSetKeyCallback(window_.get(), OnKey);
  glfwSetCharCallback(window_.get(), OnChar);
  glfwSetMouseButtonCallback(window_.get(), OnMouseButton);
  glfwSetCursorPosCallback(window_.get(), OnCursor);
  glfwSetScrollCallback(window_.get(), OnScroll);
  return RenderError{};
}

void Viewer::AdvanceTo(int64_t target_us) {
  while (running_ && SimTimeMicros() < target_us) {
    running_ = simulation_->Step();
    if (running_) overlay_.OnTick(*simulation_);
  }
}

void Viewer::FormatExtras(std::string* titles, std::string* values) const {
  char speed[32];
  std::snprintf(speed, sizeof(speed), "%gx", speed_);
  std::string status = paused_ ? "paused" : "running";
  if (!running_) {
    const sim::RunResult& result = simulation_->result();
    status = result.ok ? "run ended" : "FAILED: " + result.failure;
  }
  *titles = "camera\nspeed\nrun\nkeys";
  *values = std::string(ToString(mode_)) + "\n" + speed + "\n" + status +
            "\nspace right +/- c Esc, mouse";
}

CameraPose Viewer::Draw() {
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_.get(), &width, &height);
  viewport_ = mjrRect{0, 0, width, height};
  const Truth& truth = simulation_->plant().truth();
  const CameraPose pose = rig_->Update(mode_, truth.p_WB, 1e-6 * static_cast<double>(truth.t_us));
  std::string titles, values;
  FormatExtras(&titles, &values);
  renderer_->Render(viewport_, simulation_->plant().world().data(), pose, &overlay_, titles,
                    values);
  return pose;
}

RenderError Viewer::SaveScreenshot() {
  std::vector<unsigned char> rgb(static_cast<size_t>(viewport_.width) * viewport_.height * 3);
  renderer_->ReadPixels(viewport_, rgb.data());
  std::string message;
  if (!WritePng(options_.screenshot_path, rgb.data(), viewport_.width, viewport_.height, true,
                &message)) {
    return RenderError::Make(RenderFailure::kOutput, message);
  }
  return RenderError{};
}

RenderError Viewer::Run() {
  RenderError error = Open();
  if (!error.ok()) return error;
  const bool screenshot = !options_.screenshot_path.empty();
  const int64_t frame_us = std::max<int64_t>(1, std::llround(1e6 / options_.frame.fps));
  // one tick first, so the truth and the overlays describe a real state
  running_ = simulation_->Step();
  if (running_) overlay_.OnTick(*simulation_);
  target_us_ = SimTimeMicros();
  double last_real_s = glfwGetTime();
  int frames_drawn = 0;
  while (!glfwWindowShouldClose(window_.get())) {
    const double now_s = glfwGetTime();
    const double real_dt_s = std::min(now_s - last_real_s, 0.1);
    last_real_s = now_s;
    if (screenshot) {
      target_us_ += frame_us;
    } else if (!paused_) {
      target_us_ += std::llround(speed_ * real_dt_s * 1e6);
    }
    target_us_ += static_cast<int64_t>(step_requests_) * frame_us;
    step_requests_ = 0;
    AdvanceTo(target_us_);
    target_us_ = std::min(target_us_, SimTimeMicros() + kMaxLag_us);
    if (!running_) target_us_ = SimTimeMicros();

    last_pose_ = Draw();
    ++frames_drawn;
    if (screenshot && frames_drawn >= options_.frames) return SaveScreenshot();
    glfwSwapBuffers(window_.get());
    glfwPollEvents();
  }
  return RenderError{};
}

void Viewer::OnKey(GLFWwindow* window, int key, int /*scancode*/, int action, int /*mods*/) {
  if (action == GLFW_RELEASE) return;
  Viewer* viewer = From(window);
  switch (key) {
    case GLFW_KEY_ESCAPE:
      glfwSetWindowShouldClose(window, GLFW_TRUE);
      break;
    case GLFW_KEY_SPACE:
      if (action == GLFW_PRESS) viewer->paused_ = !viewer->paused_;
      break;
    case GLFW_KEY_RIGHT:
      if (viewer->paused_) ++viewer->step_requests_;
      break;
    default:
      break;
  }
}

void Viewer::OnChar(GLFWwindow* window, unsigned int codepoint) {
  Viewer* viewer = From(window);
  // characters, not keys: '+' is shift-'=' on many layouts; the keypad sends them too
  switch (codepoint) {
    case '+':
    case '=':
      viewer->speed_ = NextSpeed(viewer->speed_, true);
      break;
    case '-':
    case '_':
      viewer->speed_ = NextSpeed(viewer->speed_, false);
      break;
    case 'c':
    case 'C':
      if (NextCamera(viewer->mode_) == CameraMode::kFree) viewer->rig_->SetFree(viewer->last_pose_);
      viewer->mode_ = NextCamera(viewer->mode_);
      break;
    default:
      break;
  }
}

void Viewer::OnMouseButton(GLFWwindow* window, int /*button*/, int /*action*/, int /*mods*/) {
  Viewer* viewer = From(window);
  viewer->button_left_ = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  viewer->button_right_ = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  viewer->button_middle_ = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
  glfwGetCursorPos(window, &viewer->cursor_x_, &viewer->cursor_y_);
}

void Viewer::OnCursor(GLFWwindow* window, double x, double y) {
  Viewer* viewer = From(window);
  const double dx = x - viewer->cursor_x_, dy = y - viewer->cursor_y_;
  viewer->cursor_x_ = x;
  viewer->cursor_y_ = y;
  if (!viewer->button_left_ && !viewer->button_right_ && !viewer->button_middle_) return;
  const bool shift = glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                     glfwGetKey(window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  int action = mjMOUSE_ZOOM;
  if (viewer->button_left_) {
    action = shift ? mjMOUSE_ROTATE_H : mjMOUSE_ROTATE_V;
  } else if (viewer->button_right_) {
    action = shift ? mjMOUSE_MOVE_H : mjMOUSE_MOVE_V;
  }
  int width = 0, height = 0;
  glfwGetWindowSize(window, &width, &height);
  if (height <= 0) return;
  viewer->MoveFreeCamera(action, dx / height, dy / height);
}

void Viewer::OnScroll(GLFWwindow* window, double /*dx*/, double dy) {
  From(window)->MoveFreeCamera(mjMOUSE_ZOOM, 0.0, -0.05 * dy);
}

void Viewer::MoveFreeCamera(int action, double dx, double dy) {
  // dragging a scripted camera takes it over as the free camera
  if (mode_ != CameraMode::kFree) {
    rig_->SetFree(last_pose_);
    mode_ = CameraMode::kFree;
  }
  CameraPose pose = rig_->free();
  renderer_->MoveCamera(action, dx, dy, &pose);
  rig_->SetFree(KeepInFrontOfWall(pose, rig_->wall()));
}

}  // namespace

double NextSpeed(double speed, bool faster) {
  return std::clamp(faster ? 2.0 * speed : 0.5 * speed, kMinSpeed, kMaxSpeed);
}

RenderError RunViewer(sim::Simulation* simulation, const ViewerOptions& options) {
  if (!(options.frame.fps > 0.0)) {
    return RenderError::Make(RenderFailure::kBadOptions, "--fps must be positive");
  }
  if (!options.screenshot_path.empty() && options.frames < 1) {
    return RenderError::Make(RenderFailure::kBadOptions, "--frames must be at least 1");
  }
  const std::string size_problem = CheckFrameSize(simulation->plant().world().model(),
                                                  options.frame.width, options.frame.height, false);
  if (!size_problem.empty()) return RenderError::Make(RenderFailure::kBadOptions, size_problem);
  Viewer viewer(simulation, options);
  return viewer.Run();
}

}  // namespace tacsim::render
