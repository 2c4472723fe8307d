// EGL on the device platform, surfaceless: no display server; a GPU when the machine has one,
// Mesa's llvmpipe otherwise.
#include "render/gl_context.h"

#if TACSIM_RENDER_HAVE_EGL
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>

#include <cstdio>

namespace tacsim::render {
namespace {

struct EglApi {
  PFNEGLGETPROCADDRESSPROC get_proc_address = nullptr;
  PFNEGLGETERRORPROC get_error = nullptr;
  PFNEGLINITIALIZEPROC initialize = nullptr;
  PFNEGLTERMINATEPROC terminate = nullptr;
  PFNEGLCHOOSECONFIGPROC choose_config = nullptr;
  PFNEGLBINDAPIPROC bind_api = nullptr;
  PFNEGLCREATECONTEXTPROC create_context = nullptr;
  PFNEGLDESTROYCONTEXTPROC destroy_context = nullptr;
  PFNEGLMAKECURRENTPROC make_current = nullptr;
  PFNEGLQUERYDEVICESEXTPROC query_devices = nullptr;
  PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display = nullptr;
};

template <typename F>
bool Resolve(void* library, const EglApi& api, const char* name, F* f) {
  *f = reinterpret_cast<F>(dlsym(library, name));
  if (*f == nullptr && api.get_proc_address != nullptr) {
    *f = reinterpret_cast<F>(api.get_proc_address(name));
  }
  return *f != nullptr;
}

// loaded once and never unloaded: MuJoCo keeps pointers into the library
const EglApi* LoadEgl(std::string* error) {
  static EglApi api;
  static bool loaded = false;
  if (loaded) return &api;
  void* library = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    *error = "EGL is not installed (cannot load libEGL.so.1; Debian: libegl1)";
    return nullptr;
  }
  api.get_proc_address =
      reinterpret_cast<PFNEGLGETPROCADDRESSPROC>(dlsym(library, "eglGetProcAddress"));
  const bool ok = Resolve(library, api, "eglGetError", &api.get_error) &&
                  Resolve(library, api, "eglInitialize", &api.initialize) &&
                  Resolve(library, api, "eglTerminate", &api.terminate) &&
                  Resolve(library, api, "eglChooseConfig", &api.choose_config) &&
                  Resolve(library, api, "eglBindAPI", &api.bind_api) &&
                  Resolve(library, api, "eglCreateContext", &api.create_context) &&
                  Resolve(library, api, "eglDestroyContext", &api.destroy_context) &&
                  Resolve(library, api, "eglMakeCurrent", &api.make_current);
  if (!ok) {
    *error = "libEGL lacks core EGL 1.4 entry points";
    return nullptr;
  }
  Resolve(library, api, "eglQueryDevicesEXT", &api.query_devices);
  Resolve(library, api, "eglGetPlatformDisplayEXT", &api.get_platform_display);
  if (api.query_devices == nullptr || api.get_platform_display == nullptr) {
    *error = "EGL has no device platform (EGL_EXT_device_enumeration, EGL_EXT_platform_device)";
    return nullptr;
  }
  loaded = true;
  return &api;
}

std::string EglErrorText(const EglApi* api, const char* what) {
  char text[128];
  std::snprintf(text, sizeof(text), "%s failed (EGL error 0x%04x)", what,
                static_cast<unsigned>(api->get_error()));
  return text;
}

class EglContext final : public GlContext {
 public:
  EglContext(const EglApi* api, EGLDisplay display, EGLContext context, int device)
      : api_(api), display_(display), context_(context), device_(device) {}
  ~EglContext() override {
    api_->make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    api_->destroy_context(display_, context_);
    api_->terminate(display_);
  }
  std::string Describe() const override { return "egl (device " + std::to_string(device_) + ")"; }

 private:
  const EglApi* api_;
  EGLDisplay display_;
  EGLContext context_;
  int device_;
};

}  // namespace

std::unique_ptr<GlContext> CreateEglContext(std::string* error) {
  const EglApi* api = LoadEgl(error);
  if (api == nullptr) return nullptr;
  constexpr int kMaxDevices = 8;
  EGLDeviceEXT devices[kMaxDevices];
  EGLint device_count = 0;
  if (api->query_devices(kMaxDevices, devices, &device_count) != EGL_TRUE || device_count < 1) {
    *error = "EGL found no device";
    return nullptr;
  }
  const EGLint config_attributes[] = {EGL_RED_SIZE,
                                      8,
                                      EGL_GREEN_SIZE,
                                      8,
                                      EGL_BLUE_SIZE,
                                      8,
                                      EGL_ALPHA_SIZE,
                                      8,
                                      EGL_DEPTH_SIZE,
                                      24,
                                      EGL_STENCIL_SIZE,
                                      8,
                                      EGL_SURFACE_TYPE,
                                      EGL_PBUFFER_BIT,
                                      EGL_RENDERABLE_TYPE,
                                      EGL_OPENGL_BIT,
                                      EGL_NONE};
  // the first device that gives a desktop-GL context wins
  for (int i = 0; i < device_count; ++i) {
    EGLDisplay display = api->get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
    EGLint major = 0, minor = 0;
    if (display == EGL_NO_DISPLAY || api->initialize(display, &major, &minor) != EGL_TRUE) {
      *error = EglErrorText(api, "eglInitialize");
      continue;
    }
    EGLConfig config;
    EGLint config_count = 0;
    if (api->choose_config(display, config_attributes, &config, 1, &config_count) != EGL_TRUE ||
        config_count < 1 || api->bind_api(EGL_OPENGL_API) != EGL_TRUE) {
      *error = EglErrorText(api, "eglChooseConfig (RGBA8, depth 24, OpenGL)");
      api->terminate(display);
      continue;
    }
    EGLContext context = api->create_context(display, config, EGL_NO_CONTEXT, nullptr);
    if (context == EGL_NO_CONTEXT) {
      *error = EglErrorText(api, "eglCreateContext");
      api->terminate(display);
      continue;
    }
    if (api->make_current(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) != EGL_TRUE) {
      *error = EglErrorText(api, "eglMakeCurrent (surfaceless)");
      api->destroy_context(display, context);
      api->terminate(display);
      continue;
    }
    return std::make_unique<EglContext>(api, display, context, i);
  }
  return nullptr;
}

}  // namespace tacsim::render

#else  // no EGL headers at build time

namespace tacsim::render {

std::unique_ptr<GlContext> CreateEglContext(std::string* error) {
  *error = "tacsim was built without EGL headers (Debian: libegl-dev)";
  return nullptr;
}

}  // namespace tacsim::render

#endif
