// A trivial algorithm added in a test target, the way a new algorithm is
// added (docs/ARCHITECTURE.md): its coordinator and one row of the table.
// "nearest": in the moving state, go to the nearest open cell of the map
// (breadth-first), ignoring the other drones. Reads the radius only.
#ifndef HEXSWARM_TESTS_ALGORITHMS_NEAREST_ALGORITHM_H_
#define HEXSWARM_TESTS_ALGORITHMS_NEAREST_ALGORITHM_H_

#include "hexswarm/core/algorithm.h"

namespace hexswarm::testing {

extern const AlgorithmSpec kNearestSpec;

// BuiltinAlgorithms() and the nearest row.
AlgorithmTable AlgorithmsWithNearest();

}  // namespace hexswarm::testing

#endif  // HEXSWARM_TESTS_ALGORITHMS_NEAREST_ALGORITHM_H_
