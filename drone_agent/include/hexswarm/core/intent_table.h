// The latest intent heard from every other drone (long-range information).
// Old information stays until replaced: if a link fails, the coordinator
// keeps working with what it last heard.
//
// It also remembers, per subarea, the fewest open cells any drone ever
// reported for it (W). A report is an upper bound of the true count when it
// is made, and true counts only fall, so the minimum stays an upper bound.
#ifndef HEXSWARM_CORE_INTENT_TABLE_H_
#define HEXSWARM_CORE_INTENT_TABLE_H_

#include <vector>

#include "hexswarm/core/messages.h"

namespace hexswarm {

//
// A table takes no memory until its first Update (a drone that reads a
// table shared by the whole swarm never fills its own).
class IntentTable {
 public:
  IntentTable(int num_drones, int num_subareas);

  // Keeps the intent if it is newer than the one held for its sender.
  void Update(const Intent& intent);
  // nullptr if nothing was heard from that drone.
  const Intent* Get(DroneId d) const {
    return !known_.empty() && known_[d] ? &intents_[d] : nullptr;
  }
  int num_drones() const { return num_drones_; }
  // The fewest open cells reported for a subarea; -1 if none was reported.
  int ReportedOpen(SubareaId s) const {
    return reported_open_.empty() ? -1 : reported_open_[s];
  }

 private:
  void Allocate();

  int num_drones_;
  int num_subareas_;
  std::vector<Intent> intents_;
  std::vector<char> known_;
  std::vector<int> reported_open_;
};

}  // namespace hexswarm

#endif  // HEXSWARM_CORE_INTENT_TABLE_H_
