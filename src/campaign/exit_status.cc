#include "campaign/exit_status.h"

#include <iostream>

#include "campaign/run_folder.h"
#include "scenario/diagnostics.h"

namespace tacsim::app {

int ExitCodeFor(const std::exception& error) {
  return dynamic_cast<const OutputError*>(&error) != nullptr ? 1 : 2;
}

int FailWith(const std::string& who, const std::exception& error) {
  if (dynamic_cast<const ScenarioError*>(&error) != nullptr) {
    std::cerr << error.what() << "\n";  // already `file:line:col: key: message`, one a line
  } else {
    std::cerr << who << ": " << error.what() << "\n";
  }
  return ExitCodeFor(error);
}

}  // namespace tacsim::app
