// The one validating loader of scenarios. Sources are layered: embedded
// defaults, then a YAML file, then command-line overrides (key -> text, as
// typed). Every value is checked; a bad one raises ConfigError naming the
// key, the value and what is allowed. Unknown keys are errors.
//
// Keys: algorithm, grid, width, height, subarea, drones, obstacles, radius,
// relay, alpha, beta, mtbf, mttr, seed, max_steps, endgame_factor,
// map_sharing, silent_while_exploring, weighted, endgame_bidding, decision_delay, and the map pso
// with inertia, cognitive, social, max_speed, cone_degrees.
#ifndef HEXSWARM_SCENARIO_SCENARIO_LOADER_H_
#define HEXSWARM_SCENARIO_SCENARIO_LOADER_H_

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "hexswarm/core/algorithm.h"
#include "hexswarm/scenario/scenario.h"

namespace hexswarm {

using Overrides = std::vector<std::pair<std::string, std::string>>;

// yaml_path may be empty (no file). The algorithm is one of `algorithms`
// (hexswarm/core/algorithm.h). Throws ConfigError.
Scenario LoadScenario(const std::string& yaml_path, const Overrides& overrides,
                      const AlgorithmTable& algorithms = BuiltinAlgorithms());
// The same from YAML text (tests, and scenario files embedded elsewhere).
Scenario LoadScenarioFromText(const std::string& yaml_text, const Overrides& overrides,
                              const AlgorithmTable& algorithms = BuiltinAlgorithms());

// The scenario as key -> value text, in the loader's own keys (echoed in the
// metrics; loading it back gives the same scenario).
std::vector<std::pair<std::string, std::string>> DescribeScenario(const Scenario& s);

}  // namespace hexswarm

#endif  // HEXSWARM_SCENARIO_SCENARIO_LOADER_H_
