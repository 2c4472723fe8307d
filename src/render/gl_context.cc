#include "render/gl_context.h"

namespace tacsim::render {

std::unique_ptr<GlContext> CreateOffscreenContext(Backend backend, int width, int height,
                                                  std::string* error) {
  switch (backend) {
    case Backend::kOsmesa:
      return CreateOsmesaContext(width, height, error);
    case Backend::kEgl:
      return CreateEglContext(error);
  }
  *error = "unknown GL backend";
  return nullptr;
}

}  // namespace tacsim::render
