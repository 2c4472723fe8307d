// tacsim: the command line (docs/architecture.md, "Layers").
#include <CLI/CLI.hpp>
#include <iostream>

#include "app/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"tacsim: simulation and software-in-the-loop testbed for aerial tactile odometry"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "tacsim 0.1.0");
  tacsim::app::RegisterCommands(&app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return tacsim::app::ExitCode();
}
