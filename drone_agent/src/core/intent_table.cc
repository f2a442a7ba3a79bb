#include "hexswarm/core/intent_table.h"

namespace hexswarm {

IntentTable::IntentTable(int num_drones, int num_subareas)
    : num_drones_(num_drones), num_subareas_(num_subareas) {}

void IntentTable::Allocate() {
  intents_.resize(static_cast<std::size_t>(num_drones_));
  known_.assign(static_cast<std::size_t>(num_drones_), 0);
  reported_open_.assign(static_cast<std::size_t>(num_subareas_), -1);
}

void IntentTable::Update(const Intent& intent) {
  if (known_.empty()) Allocate();
  const auto report = [this](SubareaId s, int open) {
    if (s < 0 || s >= static_cast<int>(reported_open_.size()) || open < 0) return;
    int& r = reported_open_[s];
    if (r < 0 || open < r) r = open;
  };
  report(intent.target_subarea, intent.target_unexplored);
  report(intent.current_subarea, intent.current_unexplored);
  const DroneId d = intent.sender;
  if (known_[d] && intents_[d].sequence >= intent.sequence) return;
  intents_[d] = intent;
  known_[d] = 1;
}

}  // namespace hexswarm
