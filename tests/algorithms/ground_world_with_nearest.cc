// ground_world with one more algorithm: the program as users run it, its
// table extended by a test target; neither the loader nor the commands know
// the new row.
#include "hexswarm/cli/ground_world_main.h"
#include "nearest_algorithm.h"

int main(int argc, char** argv) {
  return hexswarm::cli::RunGroundWorld(argc, argv, hexswarm::testing::AlgorithmsWithNearest());
}
