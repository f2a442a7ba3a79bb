// ground_world: the world of a hexswarm run, and the commands around it
// (ground_world_main.cc).
#include "hexswarm/cli/ground_world_main.h"

int main(int argc, char** argv) {
  return hexswarm::cli::RunGroundWorld(argc, argv, hexswarm::BuiltinAlgorithms());
}
