// The latest intent heard from every other drone (long-range information).
// Old information stays until replaced: if a link fails, the coordinator
// keeps working with what it last heard.
#ifndef HEXSWARM_CORE_INTENT_TABLE_H_
#define HEXSWARM_CORE_INTENT_TABLE_H_

#include <vector>

#include "hexswarm/core/messages.h"

namespace hexswarm {

class IntentTable {
 public:
  explicit IntentTable(int num_drones);

  // Keeps the intent if it is newer than the one held for its sender.
  void Update(const Intent& intent);
  // nullptr if nothing was heard from that drone.
  const Intent* Get(DroneId d) const {
    return known_[d] ? &intents_[d] : nullptr;
  }
  int num_drones() const { return static_cast<int>(intents_.size()); }

 private:
  std::vector<Intent> intents_;
  std::vector<char> known_;
};

}  // namespace hexswarm

#endif  // HEXSWARM_CORE_INTENT_TABLE_H_
