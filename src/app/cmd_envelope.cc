// tacsim envelope --count N [--seed S] [--fault none|contact_loss] [--first I] --out DIR
// Writes N random valid scenarios drawn from the declared operating envelope
// (docs/results/envelope.md) as DIR/<name>.yaml, ready for `tacsim batch DIR`.
#include <filesystem>
#include <iostream>

#include "app/commands.h"
#include "campaign/run_folder.h"
#include "scenario/envelope_draw.h"

namespace tacsim::app {
namespace {
namespace fs = std::filesystem;

struct EnvelopeOptions {
  int count = 40;
  int first = 0;
  uint64_t seed = 1;
  std::string fault = "none";
  std::string out_dir;
};

int WriteDraws(const EnvelopeOptions& options) {
  if (options.fault != "none" && options.fault != "contact_loss") {
    std::cerr << "tacsim envelope: --fault " << options.fault
              << ": expected none or contact_loss\n";
    return 2;
  }
  if (options.count < 1 || options.first < 0) {
    std::cerr << "tacsim envelope: --count must be >= 1 and --first >= 0\n";
    return 2;
  }
  const EnvelopeFault fault =
      options.fault == "contact_loss" ? EnvelopeFault::kContactLoss : EnvelopeFault::kNone;
  try {
    std::error_code error;
    fs::create_directories(options.out_dir, error);
    if (error) throw OutputError(options.out_dir + ": " + error.message());
    for (int i = options.first; i < options.first + options.count; ++i) {
      const Scenario scenario = DrawEnvelopeScenario(options.seed, i, fault);
      WriteFileAtomic((fs::path(options.out_dir) / (scenario.name + ".yaml")).string(),
                      "# drawn by tacsim envelope --seed " + std::to_string(options.seed) +
                          " (draw " + std::to_string(i) + ")\n" + EnvelopeScenarioYaml(scenario));
    }
  } catch (const std::exception& e) {
    std::cerr << "tacsim envelope: " << e.what() << "\n";
    return 1;
  }
  std::cout << "tacsim envelope: " << options.count << " scenarios in " << options.out_dir << "\n";
  return 0;
}

}  // namespace

void RegisterEnvelopeCommand(CLI::App* app) {
  const auto [cmd, options] = AddCommand<EnvelopeOptions>(
      app, "envelope", "write random valid scenarios drawn from the operating envelope",
      WriteDraws);
  cmd->add_option("--count", options->count, "number of scenarios (default 40)");
  cmd->add_option("--first", options->first, "index of the first draw (default 0)");
  cmd->add_option("--seed", options->seed, "seed of the draws (default 1)");
  cmd->add_option("--fault", options->fault, "none | contact_loss (default none)");
  cmd->add_option("--out", options->out_dir, "folder for the scenario files")->required();
}

}  // namespace tacsim::app
