#pragma once
// Where tacsim's data (model templates, plot scripts, example scenarios) is at run time. It is
// found from the running binary, never through a path compiled in, so an installed, moved or
// copied prefix works: <prefix>/bin/tacsim next to <prefix>/share/tacsim/<what>. The build tree
// mirrors that layout (CMake stages <build>/share/tacsim), so build/src/app/tacsim and the test
// binaries, one folder deeper than <prefix>/bin, find it the same way.

#include <string>

namespace tacsim::sim {

/// The running executable (/proc/self/exe); empty when it cannot be read.
std::string SelfExecutablePath();

/// <exe folder>/../share/tacsim/<what> (installed), else <exe folder>/../../share/tacsim/<what>
/// (the build tree), for the running executable; empty when neither is a folder.
std::string FindShareDir(const std::string& what);

/// The model templates: $TACSIM_MODEL_DIR when set, else FindShareDir("models").
/// @throws std::runtime_error saying where it looked when there is neither.
std::string DefaultModelDir();

}  // namespace tacsim::sim
