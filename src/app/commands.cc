#include "app/commands.h"

namespace tacsim::app {
namespace {
int exit_code = 0;
}  // namespace

void RegisterCommands(CLI::App* app) {
  RegisterRunCommand(app);
  RegisterKeysCommand(app);
  RegisterBenchCommand(app);
  RegisterReplayCommand(app);
  RegisterCalibrateCommand(app);
  RegisterReportCommand(app);
  RegisterRenderCommand(app);
  RegisterViewCommand(app);
  RegisterBatchCommand(app);
  RegisterMergeCommand(app);
  RegisterCheckCommand(app);
  RegisterEnvelopeCommand(app);
  RegisterSweepCommand(app);
  RegisterBagCommand(app);
  RegisterExportCommand(app);
}
int ExitCode() { return exit_code; }
void SetExitCode(int code) { exit_code = code; }

}  // namespace tacsim::app
