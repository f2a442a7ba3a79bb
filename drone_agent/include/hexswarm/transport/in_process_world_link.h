// The in-process world link: one world side and one agent side per drone,
// delivering at once (no Deliver step: ticks and moves are the lockstep
// barrier themselves). Thread-safe, so a world and agents may run on threads.
#ifndef HEXSWARM_TRANSPORT_IN_PROCESS_WORLD_LINK_H_
#define HEXSWARM_TRANSPORT_IN_PROCESS_WORLD_LINK_H_

#include <memory>

#include "hexswarm/transport/world_link.h"

namespace hexswarm {

class InProcessWorldHub {
 public:
  InProcessWorldHub();
  ~InProcessWorldHub();
  InProcessWorldHub(const InProcessWorldHub&) = delete;
  InProcessWorldHub& operator=(const InProcessWorldHub&) = delete;

  // The links live as long as the hub.
  WorldAgentLink* World();
  AgentWorldLink* CreateAgentLink(DroneId drone);

  struct State;  // defined in the .cc only

 private:
  std::unique_ptr<State> state_;
};

}  // namespace hexswarm

#endif  // HEXSWARM_TRANSPORT_IN_PROCESS_WORLD_LINK_H_
