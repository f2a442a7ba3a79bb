// Every parameter of a run, as a plain struct. Loaded and validated by
// LoadScenario (scenario_loader.h); everything downstream trusts it.
#ifndef HEXSWARM_SCENARIO_SCENARIO_H_
#define HEXSWARM_SCENARIO_SCENARIO_H_

#include <cstdint>

#include "hexswarm/core/agent_params.h"
#include "hexswarm/core/grid.h"

namespace hexswarm {

struct Scenario {
  AgentParams agent;
  GridSpec grid;            // kind follows the algorithm unless set
  int drones = 25;
  double obstacles = 0.2;   // density of obstacle cells, [0, 1)
  std::uint64_t seed = 1;
  double mtbf = 0.0;        // mean steps between link failures; 0: never
  double mttr = 1.0;        // mean steps to repair a failed link, >= 1
  int max_steps = 0;        // 0: DefaultMaxSteps
};

// The step limit a scenario gets when max_steps is 0: 50 x free cells /
// drones, at least 5 x free cells and at least 100.
int DefaultMaxSteps(int free_cells, int drones);

}  // namespace hexswarm

#endif  // HEXSWARM_SCENARIO_SCENARIO_H_
