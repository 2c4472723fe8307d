#pragma once
// Test-only switches of the `tacsim` binary, set through the environment so no scenario or
// command-line user can hit them by accident.
//
//   TACSIM_TEST_DEFECT=NAME
//       injects one defect of the mutation check's catalogue (core/test_defect.h, listed by
//       scripts/mutation-check --list); scripts/mutation-check and ctest -L regression require
//       the suite to fail with each.

namespace tacsim::app {

/// Warns on stderr, naming `command`, when a test defect is active; aborts on an unknown one.
void WarnIfTestDefectActive(const char* command);

}  // namespace tacsim::app
