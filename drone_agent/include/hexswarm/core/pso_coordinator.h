// The frontier-based PSO baseline (after Wang et al. 2011), as the paper
// describes it: in the moving state a drone's velocity is pulled towards its
// personal best and the global best,
//
//   v <- w v + c1 r1 (p - x) + c2 r2 (g - x),   |v| <= v_max,
//
// with r1, r2 ~ U[0, 1) from the drone's own seeded random stream. p, the
// personal best, is the nearest open cell on the drone's map (path length);
// g, the global best, is, among the personal bests announced by the others
// (their intents' target cells) and its own, the open cell with the fewest
// other drones "in its direction" (within cone_degrees of the bearing to it;
// ties: nearer, then lower index). The drone then steps along a shortest path
// towards the open cell nearest to x + v among those it can reach in at most
// 2 v_max steps more than p (the cells the velocity can point at). docs/ALGORITHMS.md gives
// the reasons for the constants.
#ifndef HEXSWARM_CORE_PSO_COORDINATOR_H_
#define HEXSWARM_CORE_PSO_COORDINATOR_H_

#include <vector>

#include <Eigen/Core>

#include "hexswarm/core/agent_params.h"
#include "hexswarm/core/coordinator.h"
#include "hexswarm/core/rng.h"

namespace hexswarm {

class PsoCoordinator final : public Coordinator {
 public:
  PsoCoordinator(const Grid& grid, const AgentParams& params, int num_drones,
                 Rng rng);

  Decision Decide(const CoordinationInput& in) override;
  void OnExploring(SubareaId subarea, Step step) override;
  SubareaId target() const override { return target_; }
  Step since() const override { return since_; }

 private:
  CellIndex GlobalBest(const CoordinationInput& in, CellIndex own_best) const;

  const Grid* grid_;
  PsoParams pso_;
  int num_drones_;
  Rng rng_;
  Eigen::Vector2d velocity_ = Eigen::Vector2d::Zero();
  std::vector<CellIndex> candidates_;
  SubareaId target_ = kNoSubarea;
  Step since_ = 0;
};

}  // namespace hexswarm

#endif  // HEXSWARM_CORE_PSO_COORDINATOR_H_
