// tacsim keys: the reference of every scenario key (path, default, unit and meaning), generated
// from the parameter structs, so docs/scenario-keys.md can never drift from the code.
#include <iostream>

#include "app/commands.h"
#include "scenario/scenario_reference.h"

namespace tacsim::app {

void RegisterKeysCommand(CLI::App* app) {
  CLI::App* keys =
      app->add_subcommand("keys", "print every scenario key with its default (markdown)");
  keys->callback([]() {
    std::cout << ScenarioReference();
    SetExitCode(0);
  });
}

}  // namespace tacsim::app
