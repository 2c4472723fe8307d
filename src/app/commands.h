#pragma once
// Registration of the tacsim subcommands; each lives in its own cmd_*.cc.

#include <CLI/CLI.hpp>

#include "campaign/exit_status.h"  // kExitMissionIncomplete

namespace tacsim::app {

void RegisterCommands(CLI::App* app);

/// Exit status of the subcommand that ran (0 ok, 1 failed check/run, 2 bad input, 3 no
/// rendering, 4 mission not completed).
int ExitCode();
void SetExitCode(int code);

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
