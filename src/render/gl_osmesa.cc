// OSMesa: Mesa's software rasteriser rendering into client memory; needs no display and no GPU.
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <vector>

#include "render/gl_context.h"

namespace tacsim::render {
namespace {

struct OsmesaApi {
  decltype(&OSMesaCreateContextExt) create_context_ext = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;
};

// loaded once and never unloaded: MuJoCo keeps pointers into the library
const OsmesaApi* LoadOsmesa(std::string* error) {
  static OsmesaApi api;
  static bool loaded = false;
  if (loaded) return &api;
  void* library = nullptr;
  for (const char* name : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"}) {
    library = dlopen(name, RTLD_NOW | RTLD_LOCAL);
    if (library != nullptr) break;
  }
  if (library == nullptr) {
    *error = "OSMesa is not installed (cannot load libOSMesa.so.8; Debian: libosmesa6)";
    return nullptr;
  }
  api.create_context_ext =
      reinterpret_cast<decltype(api.create_context_ext)>(dlsym(library, "OSMesaCreateContextExt"));
  api.make_current =
      reinterpret_cast<decltype(api.make_current)>(dlsym(library, "OSMesaMakeCurrent"));
  api.destroy_context =
      reinterpret_cast<decltype(api.destroy_context)>(dlsym(library, "OSMesaDestroyContext"));
  if (api.create_context_ext == nullptr || api.make_current == nullptr ||
      api.destroy_context == nullptr) {
    *error = "libOSMesa lacks OSMesaCreateContextExt/OSMesaMakeCurrent";
    return nullptr;
  }
  loaded = true;
  return &api;
}

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext(const OsmesaApi* api, OSMesaContext context, int width, int height)
      : api_(api), context_(context), buffer_(static_cast<size_t>(width) * height * 4) {}
  ~OsmesaContext() override { api_->destroy_context(context_); }

  bool MakeCurrent(int width, int height) {
    return api_->make_current(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height) == GL_TRUE;
  }
  std::string Describe() const override { return "osmesa"; }

 private:
  const OsmesaApi* api_;
  OSMesaContext context_;
  // the default framebuffer; MuJoCo renders into its own off-screen FBO
  std::vector<unsigned char> buffer_;
};

}  // namespace

std::unique_ptr<GlContext> CreateOsmesaContext(int width, int height, std::string* error) {
  const OsmesaApi* api = LoadOsmesa(error);
  if (api == nullptr) return nullptr;
  OSMesaContext context = api->create_context_ext(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (context == nullptr) {
    *error = "OSMesaCreateContextExt failed";
    return nullptr;
  }
  auto result = std::make_unique<OsmesaContext>(api, context, width, height);
  if (!result->MakeCurrent(width, height)) {
    *error = "OSMesaMakeCurrent failed";
    return nullptr;
  }
  return result;
}

}  // namespace tacsim::render
