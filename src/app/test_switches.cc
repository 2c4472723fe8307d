#include "app/test_switches.h"

#if TACSIM_TEST_DEFECT_HOOKS  // else the inline no-op of test_switches.h

#include <iostream>

namespace tacsim::app {

void WarnIfTestDefectActive(const char* command) {
  const core::TestDefect defect = core::ActiveTestDefect();
  if (defect == core::TestDefect::kNone) return;
  std::cerr << command << ": warning: TACSIM_TEST_DEFECT=" << core::TestDefectName(defect)
            << ": a defect is injected on purpose (mutation check)\n";
}

}  // namespace tacsim::app

#endif
