// What a drone's coordination algorithm needs to know: a plain struct. The
// validating loader (ground_world's config) fills it; the core trusts it.
#ifndef HEXSWARM_CORE_AGENT_PARAMS_H_
#define HEXSWARM_CORE_AGENT_PARAMS_H_

#include <string>
#include <vector>

#include "hexswarm/core/algorithm.h"
#include "hexswarm/core/grid.h"

namespace hexswarm {

// The row's name: "pso", "qrnn", "qrnn-src", "hrnn-src", "whrnn-src", ...
std::string ToString(Algorithm a);
// A built-in algorithm by name; throws ConfigError("algorithm", name, <the
// names>) for an unknown name.
Algorithm ParseAlgorithm(const std::string& name);
std::vector<std::string> AlgorithmNames();

// The constants of the PSO baseline (docs/ALGORITHMS.md explains them).
struct PsoParams {
  double inertia = 0.729;     // w
  double cognitive = 1.49445;  // c1, pull towards the personal best
  double social = 1.49445;     // c2, pull towards the global best
  double max_speed = 4.0;      // |v| cap, in cell widths
  double cone_degrees = 45.0;  // "in its direction": within this half-angle
};

struct AgentParams {
  Algorithm algorithm = Algorithm::kWhrnnSrc;
  double radius = 10.0;   // short range, Euclidean between cell centres
  bool relay = true;      // multi-hop: re-send what was learned from others
  double alpha = 4.0;     // weight of S, drones approaching a subarea
  double beta = 10.0;     // weight of W / size, unexplored share (whrnn-src)
  // The following follow the algorithm unless set explicitly (see
  // ApplyAlgorithmDefaults); they are separate so that tests and ablations
  // can switch one off.
  bool map_sharing = true;        // short-range map deltas
  bool silent_while_exploring = false;  // qrnn: talk and listen only when moving
  bool weighted = true;           // the -beta * W / size term
  bool endgame_bidding = true;    // assignment once few cells are left
  bool decision_delay = true;     // timestamp mechanism against deadlock
  double endgame_factor = 1.0;    // bidding once open cells <= factor * drones
  PsoParams pso;
};

// The grid an algorithm runs on unless told otherwise (its row's).
GridKind DefaultGrid(Algorithm a);

// Sets map_sharing, silent_while_exploring, weighted, endgame_bidding and
// decision_delay to what the algorithm's row defines.
void ApplyAlgorithmDefaults(AgentParams* p);

}  // namespace hexswarm

#endif  // HEXSWARM_CORE_AGENT_PARAMS_H_
