#include "hexswarm/core/intent_table.h"

namespace hexswarm {

IntentTable::IntentTable(int num_drones)
    : intents_(static_cast<std::size_t>(num_drones)),
      known_(static_cast<std::size_t>(num_drones), 0) {}

void IntentTable::Update(const Intent& intent) {
  const DroneId d = intent.sender;
  if (known_[d] && intents_[d].sequence >= intent.sequence) return;
  intents_[d] = intent;
  known_[d] = 1;
}

}  // namespace hexswarm
