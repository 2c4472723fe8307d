#pragma once
// RAII off-screen GL contexts. A context is current from construction to destruction.
//
// The GL platform libraries (libOSMesa, libEGL) are loaded at run time with dlopen, never linked:
// MuJoCo 2.2.2's GL loader picks the platform library from the ones loaded into the process, and
// with OSMesa and EGL both linked mjr_makeContext fails with "gladLoadGL error" (measured). So
// exactly one platform library is loaded, the binary starts where none is installed, and a
// missing one is an ordinary error. One backend per process: MuJoCo keeps the GL entry points of
// the first context it saw.

#include <memory>
#include <string>

#include "render/render_options.h"

namespace tacsim::render {

class GlContext {
 public:
  virtual ~GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// The backend and what it runs on, e.g. "osmesa" or "egl (device 0)".
  virtual std::string Describe() const = 0;

 protected:
  GlContext() = default;
};

/// A current off-screen context of at least `width` x `height`, or nullptr with a one-line reason
/// in `*error` (library missing, no EGL device, context creation refused).
std::unique_ptr<GlContext> CreateOffscreenContext(Backend backend, int width, int height,
                                                  std::string* error);

// the backends (gl_osmesa.cc, gl_egl.cc)
std::unique_ptr<GlContext> CreateOsmesaContext(int width, int height, std::string* error);
std::unique_ptr<GlContext> CreateEglContext(std::string* error);

}  // namespace tacsim::render
