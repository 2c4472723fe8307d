#include "sim/share_dir.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace tacsim::sim {
namespace fs = std::filesystem;

std::string SelfExecutablePath() {
  std::error_code error;
  const fs::path path = fs::read_symlink("/proc/self/exe", error);
  return error ? std::string() : path.string();
}

std::string FindShareDir(const std::string& what) {
  const std::string exe = SelfExecutablePath();
  if (exe.empty()) return {};
  std::error_code error;
  // <prefix>/bin/tacsim -> <prefix>/share; the build tree's binaries sit one folder deeper
  // (build/src/app/tacsim, build/tests/sim/...) -> build/share. No further: a binary copied
  // somewhere else must not pick up an unrelated tree's data.
  fs::path dir = fs::path(exe).parent_path();
  for (int up = 0; up < 2 && dir.has_parent_path() && dir != dir.root_path(); ++up) {
    dir = dir.parent_path();
    const fs::path candidate = dir / "share" / "tacsim" / what;
    if (fs::is_directory(candidate, error)) return candidate.string();
  }
  return {};
}

std::string DefaultModelDir() {
  const char* env = std::getenv("TACSIM_MODEL_DIR");
  if (env != nullptr && *env != '\0') return env;
  const std::string found = FindShareDir("models");
  if (found.empty()) {
    const std::string exe = SelfExecutablePath();
    const std::string where = exe.empty() ? std::string("the executable") : exe;
    throw std::runtime_error(
        "no model templates: TACSIM_MODEL_DIR is not set and there is no "
        "../share/tacsim/models (nor ../../share/tacsim/models) beside " +
        where + "; set TACSIM_MODEL_DIR or physics.model_dir");
  }
  return found;
}

}  // namespace tacsim::sim
