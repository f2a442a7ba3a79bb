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
// (A*, cached while its goal stays the same) towards the open cell nearest to
// x + v within two cells of it, or towards p if there is none. docs/ALGORITHMS.md gives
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
  CellIndex GlobalBest(const CoordinationInput& in, CellIndex own_best);
  CellIndex NearestOpen(const DroneMap& map, const Eigen::Vector2d& p,
                        double within) const;
  // The next cell on a shortest path to goal, or kNoCell if unreachable.
  CellIndex StepTowards(const CoordinationInput& in, CellIndex goal);

  const Grid* grid_;
  PsoParams pso_;
  int num_drones_;
  Rng rng_;
  Eigen::Vector2d velocity_ = Eigen::Vector2d::Zero();
  CellIndex personal_ = kNoCell;
  std::vector<double> bearings_;  // scratch for GlobalBest
  std::vector<CellIndex> path_;
  std::size_t path_pos_ = 0;
  SubareaId target_ = kNoSubarea;
  Step since_ = 0;
};

}  // namespace hexswarm

#endif  // HEXSWARM_CORE_PSO_COORDINATOR_H_
