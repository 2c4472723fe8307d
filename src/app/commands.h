#pragma once
// Registration of the tacsim subcommands; each lives in its own cmd_*.cc.

#include <CLI/CLI.hpp>
#include <memory>

#include "campaign/exit_status.h"  // kExitMissionIncomplete

namespace tacsim::app {

void RegisterCommands(CLI::App* app);

/// Exit status of the subcommand that ran (0 ok, 1 failed check/run, 2 bad input, 3 no
/// rendering, 4 mission not completed).
int ExitCode();
void SetExitCode(int code);

/// A subcommand and the options its flags fill; the options live as long as the command line.
template <typename Options>
struct Command {
  CLI::App* app;
  Options* options;
};

/// Adds the subcommand `name`, whose chosen run is `run(options)` and whose exit status is what
/// `run` returns. The caller adds its flags to the returned app, bound to the returned options.
template <typename Options, typename Run>
Command<Options> AddCommand(CLI::App* parent, const char* name, const char* description, Run run) {
  auto options = std::make_shared<Options>();
  CLI::App* app = parent->add_subcommand(name, description);
  app->callback([options, run]() { SetExitCode(run(*options)); });
  return {app, options.get()};
}

void RegisterRunCommand(CLI::App* app);
void RegisterKeysCommand(CLI::App* app);
void RegisterBenchCommand(CLI::App* app);
void RegisterReplayCommand(CLI::App* app);
void RegisterCalibrateCommand(CLI::App* app);
void RegisterReportCommand(CLI::App* app);
void RegisterRenderCommand(CLI::App* app);
void RegisterViewCommand(CLI::App* app);
void RegisterBatchCommand(CLI::App* app);
void RegisterMergeCommand(CLI::App* app);
void RegisterCheckCommand(CLI::App* app);
void RegisterEnvelopeCommand(CLI::App* app);
void RegisterSweepCommand(CLI::App* app);
void RegisterBagCommand(CLI::App* app);
void RegisterExportCommand(CLI::App* app);

}  // namespace tacsim::app
