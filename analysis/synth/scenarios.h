// Named built-in stepping scenarios, each a StepScript whose truth follows from the generator.
#pragma once

#include <string>
#include <vector>

#include "analysis/io/read_error.h"
#include "analysis/synth/step_script.h"

namespace holostep::synth {

struct ScenarioInfo {
  std::string name;
  std::string description;
};

// The product's story, used when no scenario is named.
inline constexpr const char* kDefaultScenario = "turn135-left50";

const std::vector<ScenarioInfo>& scenario_list();
// The script of a named scenario, or an error listing the known names.
io::Result<StepScript> make_scenario(const std::string& name);

}  // namespace holostep::synth
