// The moving state's coordinator: where to go once the drone's subarea is
// explored. Implementations: RnnCoordinator (qrnn, qrnn-src, hrnn-src,
// whrnn-src) and PsoCoordinator (the PSO baseline).
#ifndef HEXSWARM_CORE_COORDINATOR_H_
#define HEXSWARM_CORE_COORDINATOR_H_

#include "hexswarm/core/drone_map.h"
#include "hexswarm/core/grid.h"
#include "hexswarm/core/intent_table.h"
#include "hexswarm/core/path_planner.h"
#include "hexswarm/core/types.h"

namespace hexswarm {

struct CoordinationInput {
  const DroneMap* map;
  const IntentTable* intents;  // the other drones' latest intents
  PathPlanner* planner;
  DroneId self;
  CellIndex position;
  Step step;
};

struct Decision {
  CellIndex next = kNoCell;  // next cell (position to stay)
  SubareaId target_subarea = kNoSubarea;
  CellIndex target_cell = kNoCell;
};

class Coordinator {
 public:
  virtual ~Coordinator() = default;
  virtual Decision Decide(const CoordinationInput& in) = 0;
  // The drone is exploring `subarea` (its intent will say so).
  virtual void OnExploring(SubareaId subarea, Step step) = 0;
  // The subarea being approached and since when (for the intent).
  virtual SubareaId target() const = 0;
  virtual Step since() const = 0;
};

}  // namespace hexswarm

#endif  // HEXSWARM_CORE_COORDINATOR_H_
