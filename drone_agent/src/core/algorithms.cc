// The built-in rows of the algorithm table (hexswarm/core/algorithm.h).
#include <memory>

#include "hexswarm/core/agent_params.h"
#include "hexswarm/core/errors.h"
#include "hexswarm/core/pso_coordinator.h"
#include "hexswarm/core/rng.h"
#include "hexswarm/core/rnn_coordinator.h"

namespace hexswarm {
namespace {

constexpr std::uint64_t kPsoStreamTag = 0x70736f;  // "pso"

std::unique_ptr<Coordinator> MakePso(const CoordinatorContext& c) {
  return std::make_unique<PsoCoordinator>(
      c.grid, c.params, c.num_drones,
      Rng(c.seed, MixStream(kPsoStreamTag, static_cast<std::uint64_t>(c.id))));
}

std::unique_ptr<Coordinator> MakeRnn(const CoordinatorContext& c) {
  return std::make_unique<RnnCoordinator>(c.grid, c.params, c.num_drones);
}

}  // namespace

// map_sharing, silent_while_exploring, weighted, endgame_bidding, decision_delay.
// qrnn shares maps and intents, but only in the moving state; the -src variants
// add short-range sharing while exploring (the paper's SRC). Every RNN variant
// has the timestamp mechanism (decision_delay) by default, so that no run
// deadlocks; decision_delay=false is the paper's literal rule (an ablation).
const AlgorithmSpec kPsoSpec{
    "pso", "frontier PSO baseline (after Wang et al. 2011)", GridKind::kSquare,
    {true, false, false, false, false}, {true, false, false}, 3.0, false, &MakePso};
const AlgorithmSpec kQrnnSpec{
    "qrnn", "reverse nearest neighbour, square subareas, talks only when moving",
    GridKind::kSquare, {true, true, false, false, true}, {false, true, false}, 1.0, false,
    &MakeRnn};
const AlgorithmSpec kQrnnSrcSpec{
    "qrnn-src", "qrnn with short-range communication while exploring", GridKind::kSquare,
    {true, false, false, false, true}, {true, true, false}, 1.0, true, &MakeRnn};
const AlgorithmSpec kHrnnSrcSpec{
    "hrnn-src", "qrnn-src on a hexagonal grid and subareas", GridKind::kHex,
    {true, false, false, false, true}, {true, true, false}, 1.0, true, &MakeRnn};
const AlgorithmSpec kWhrnnSrcSpec{
    "whrnn-src", "hrnn-src weighted by unexplored share, timestamps and end-game bidding",
    GridKind::kHex, {true, false, true, true, true}, {true, true, true}, 1.0, false, &MakeRnn};

AlgorithmTable& AlgorithmTable::Add(const AlgorithmSpec& spec) {
  if (Has(spec.name)) {
    throw ConfigError("algorithm", std::string("'") + spec.name + "'", "a name not in the table yet");
  }
  rows_.emplace_back(&spec);
  return *this;
}

bool AlgorithmTable::Has(const std::string& name) const {
  for (const Algorithm& a : rows_) {
    if (name == a.spec().name) return true;
  }
  return false;
}

Algorithm AlgorithmTable::Find(const std::string& name) const {
  for (const Algorithm& a : rows_) {
    if (name == a.spec().name) return a;
  }
  throw ConfigError("algorithm", "'" + name + "'", Names());
}

std::string AlgorithmTable::Names(const char* last) const {
  std::string text;
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    if (i > 0) text += i + 1 == rows_.size() ? last : ", ";
    text += rows_[i].spec().name;
  }
  return text;
}

const AlgorithmTable& BuiltinAlgorithms() {
  static const AlgorithmTable* const table = [] {
    auto* t = new AlgorithmTable;
    for (const AlgorithmSpec* spec : {&kPsoSpec, &kQrnnSpec, &kQrnnSrcSpec, &kHrnnSrcSpec,
                                      &kWhrnnSrcSpec}) {
      t->Add(*spec);
    }
    return t;
  }();
  return *table;
}

}  // namespace hexswarm
