// libFuzzer target: scenario text -> LoadScenarioString (YAML parse, --set overrides, reading into
// the Scenario struct, validation). Bad input must come back as a ScenarioError and nothing else;
// any other exception, a crash, a hang, a leak or undefined behaviour is a finding.
//
// Lines "#set key.path=value" are also passed as --set overrides; they are YAML comments, so the
// seed scenarios stay what they are. A scenario that loads must survive the documented round trip
// (ScenarioToYaml reads back into the same scenario).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "scenario/scenario_io.h"

namespace {

std::vector<std::string> Overrides(const std::string& text) {
  static const std::string kMarker = "#set ";
  std::vector<std::string> overrides;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.compare(0, kMarker.size(), kMarker) == 0) overrides.push_back(line.substr(5));
  }
  return overrides;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string resolved;
  try {
    tacsim::KeyLocations locations;
    const tacsim::Scenario scenario =
        tacsim::LoadScenarioString(text, "fuzz.yaml", Overrides(text), &locations);
    resolved = tacsim::ScenarioToYaml(scenario);
  } catch (const tacsim::ScenarioError&) {
    return 0;  // the only way the loader may reject input
  }
  try {
    const tacsim::Scenario again = tacsim::LoadScenarioString(resolved, "resolved.yaml");
    if (tacsim::ScenarioToYaml(again) == resolved) return 0;
    std::fprintf(stderr, "round trip changed the scenario:\n%s\n", resolved.c_str());
  } catch (const tacsim::ScenarioError& e) {
    std::fprintf(stderr, "resolved scenario does not load back:\n%s\n%s\n", e.what(),
                 resolved.c_str());
  }
  std::abort();
}
