// Prints the mutation check's defect catalogue (core/test_defect.h) for scripts/mutation-check:
// one line per defect, "NAME<TAB>KILLER TEST<TAB>EFFECT".
#include <cstdio>

#include "core/test_defect.h"

int main() {
  for (const tacsim::core::TestDefectInfo& info : tacsim::core::TestDefectCatalogue()) {
    std::printf("%s\t%s\t%s\n", info.name, info.killer, info.effect);
  }
  return 0;
}
