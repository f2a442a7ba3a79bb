#include "hexswarm/core/agent_params.h"

namespace hexswarm {

std::string ToString(Algorithm a) { return a.name(); }

std::vector<std::string> AlgorithmNames() {
  std::vector<std::string> names;
  for (const Algorithm& a : BuiltinAlgorithms().rows()) names.push_back(a.name());
  return names;
}

Algorithm ParseAlgorithm(const std::string& name) { return BuiltinAlgorithms().Find(name); }

GridKind DefaultGrid(Algorithm a) { return a.spec().default_grid; }

void ApplyAlgorithmDefaults(AgentParams* p) {
  const AlgorithmDefaults& d = p->algorithm.spec().defaults;
  p->map_sharing = d.map_sharing;
  p->silent_while_exploring = d.silent_while_exploring;
  p->weighted = d.weighted;
  p->endgame_bidding = d.endgame_bidding;
  p->decision_delay = d.decision_delay;
}

}  // namespace hexswarm
