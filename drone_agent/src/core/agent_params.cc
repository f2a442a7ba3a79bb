#include "hexswarm/core/agent_params.h"

#include <array>
#include <utility>

#include "hexswarm/core/errors.h"

namespace hexswarm {
namespace {

constexpr std::array<std::pair<Algorithm, const char*>, 5> kNames = {{
    {Algorithm::kPso, "pso"},
    {Algorithm::kQrnn, "qrnn"},
    {Algorithm::kQrnnSrc, "qrnn-src"},
    {Algorithm::kHrnnSrc, "hrnn-src"},
    {Algorithm::kWhrnnSrc, "whrnn-src"},
}};

}  // namespace

std::string ToString(Algorithm a) {
  for (const auto& [alg, name] : kNames) {
    if (alg == a) return name;
  }
  return "?";
}

std::vector<std::string> AlgorithmNames() {
  std::vector<std::string> names;
  for (const auto& entry : kNames) names.emplace_back(entry.second);
  return names;
}

Algorithm ParseAlgorithm(const std::string& name) {
  for (const auto& [alg, n] : kNames) {
    if (name == n) return alg;
  }
  throw ConfigError("algorithm", "'" + name + "'",
                    "pso, qrnn, qrnn-src, hrnn-src, whrnn-src");
}

GridKind DefaultGrid(Algorithm a) {
  return (a == Algorithm::kHrnnSrc || a == Algorithm::kWhrnnSrc) ? GridKind::kHex
                                                                 : GridKind::kSquare;
}

void ApplyAlgorithmDefaults(AgentParams* p) {
  const Algorithm a = p->algorithm;
  // qrnn shares maps and intents, but only in the moving state; the -src
  // variants add short-range sharing while exploring (the paper's SRC).
  p->map_sharing = true;
  p->silent_while_exploring = a == Algorithm::kQrnn;
  p->weighted = a == Algorithm::kWhrnnSrc;
  p->endgame_bidding = a == Algorithm::kWhrnnSrc;
  p->decision_delay = a == Algorithm::kWhrnnSrc;
}

}  // namespace hexswarm
