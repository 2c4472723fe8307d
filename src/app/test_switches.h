#pragma once
// Test-only switches of the `tacsim` binary, set through the environment so no scenario or
// command-line user can hit them by accident.
//
//   TACSIM_TEST_DEFECT=NAME
//       injects one defect of the mutation check's catalogue (core/test_defect.h, listed by
//       scripts/mutation-check --list); scripts/mutation-check and ctest -L regression require
//       the suite to fail with each. Only in a test build (CMake option TACSIM_TEST_DEFECTS=ON);
//       the default build ignores the variable.

#include "core/test_defect.h"

namespace tacsim::app {

#if TACSIM_TEST_DEFECT_HOOKS
/// Warns on stderr, naming `command`, when a test defect is active; aborts on an unknown one.
void WarnIfTestDefectActive(const char* command);
#else
/// The shipped build holds no defect hooks and reads no TACSIM_TEST_DEFECT: nothing to warn of.
inline void WarnIfTestDefectActive(const char* /*command*/) {}
#endif

}  // namespace tacsim::app
