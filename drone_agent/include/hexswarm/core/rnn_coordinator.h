// Reverse-nearest-neighbour coordination (the paper's Algorithm 2) and its
// weighted variant. For every open cell U_j the drone can reach:
//
//   cost(D_i, U_j) = g(i, j) + h(i, j) + alpha * S(U_j)
//                    [ - beta * W_Sj / |subarea of U_j| ]        (weighted)
//
// g: path length on the drone's own map, h: straight-line distance,
// S: drones (other than this one) whose latest intent approaches U_j's
// subarea, W: open cells of that subarea as known (own map, or fewer if a
// peer reported fewer), |subarea|: its real number of cells. The drone steps
// towards the cheapest cell.
//
// Timestamp mechanism (decision_delay): a drone's claim on its target carries
// the step it was made; on its own target a drone counts only the claims that
// are older than its own (ties: lower id), and a switch to another subarea
// happens only when that subarea is still the best one iteration later. Both
// together break the symmetric oscillation of the paper's Fig. 4.
//
// End game (endgame_bidding): once the open cells left as far as the drone
// knows (the sum of W over the subareas) are at most endgame_factor x drones,
// every cell is auctioned among the drones that target it: a drone's bid is
// its straight-line distance to the cell (computable by every drone from the
// intents' positions and target cells); a drone skips the cells on which
// another drone bid better (ties: lower id) in the previous iteration and
// takes the cheapest of the rest.
#ifndef HEXSWARM_CORE_RNN_COORDINATOR_H_
#define HEXSWARM_CORE_RNN_COORDINATOR_H_

#include <vector>

#include "hexswarm/core/agent_params.h"
#include "hexswarm/core/coordinator.h"

namespace hexswarm {

class RnnCoordinator final : public Coordinator {
 public:
  RnnCoordinator(const Grid& grid, const AgentParams& params, int num_drones);

  Decision Decide(const CoordinationInput& in) override;
  void OnExploring(SubareaId subarea, Step step) override;
  SubareaId target() const override { return target_; }
  Step since() const override { return since_; }

  // Exposed for tests: the per-subarea penalty alpha*S - beta*W/size that
  // the last Decide used.
  const std::vector<double>& last_penalty() const { return penalty_; }

 private:
  void ComputePenalties(const CoordinationInput& in);
  // End game: the best bid of the other drones on each cell they target.
  void CollectClaims(const CoordinationInput& in);
  // True if another drone bid better for cell c.
  bool OutBid(const CoordinationInput& in, CellIndex c) const;
  void SetTarget(SubareaId s, Step step);

  // The current target's own lower bound (the decision delay's search).
  struct OwnBound {
    bool open = false;
    double lb = 0;
    double lb_plus_penalty = 0;
  };
  // The best open cell overall and the best of the current target.
  struct Search {
    double best = 0;
    CellIndex best_cell = kNoCell;
    double best_own = 0;
    CellIndex best_own_cell = kNoCell;
  };
  // Fills near_ and far_ from the subareas with open cells, as seen from
  // `here`; returns the current target's bound.
  OwnBound PrepareLowerBounds(const DroneMap& map, const Eigen::Vector2d& here);
  // The least cost any open cell at BFS level g (or farther) can have; of
  // the current target only if own_only.
  double CheapestPossible(int g, bool own_only, const OwnBound& own) const;
  // The BFS from the drone's cell with the early exit.
  Search FindBest(const CoordinationInput& in, const OwnBound& own, bool endgame, bool delay);
  // The goal cell: the best cell, or, under the decision delay, the target's
  // best while a better subarea waits one iteration to be confirmed.
  CellIndex Commit(const Search& found, bool delay, Step step);

  const Grid* grid_;
  AgentParams params_;
  int num_drones_;
  SubareaId target_ = kNoSubarea;
  Step since_ = 0;
  SubareaId pending_ = kNoSubarea;
  std::vector<int> approaching_;  // S per subarea
  std::vector<int> reported_open_;
  std::vector<double> penalty_;
  // The end game's claims, sorted by cell: per claimed cell the best bid and
  // its owner (a few entries per drone, not one per cell of the map).
  struct Claim {
    CellIndex cell;
    double bid;
    DroneId owner;
  };
  std::vector<Claim> claims_;
  // The early exit's lower bounds by BFS level: a subarea j whose
  // straight-line bound lb_j is at most the level g costs at least
  // g + (lb_j + penalty_j), one farther at least lb_j + (lb_j + penalty_j);
  // per k = ceil(lb_j), the least of the first (near_) and of the second
  // (far_), then prefix minima of near_ and suffix minima of far_, so that
  // a level's bound is two look-ups instead of a pass over the subareas.
  std::vector<double> near_;
  std::vector<double> far_;
};

}  // namespace hexswarm

#endif  // HEXSWARM_CORE_RNN_COORDINATOR_H_
