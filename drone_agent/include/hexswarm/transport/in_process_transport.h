// The in-process transport: what the simulator uses. A bus holds what was
// published during a step; Deliver() hands it to every endpoint listening to
// the sender's zone (map deltas) or to every endpoint (intents), so that
// messages of step t are read at step t + 1, exactly as in lockstep over DDS.
#ifndef HEXSWARM_TRANSPORT_IN_PROCESS_TRANSPORT_H_
#define HEXSWARM_TRANSPORT_IN_PROCESS_TRANSPORT_H_

#include <memory>
#include <string>
#include <vector>

#include "hexswarm/core/transport.h"

namespace hexswarm {

class InProcessBus;

class InProcessTransport final : public SwarmTransport {
 public:
  void PublishMapDelta(const MapDelta& delta) override;
  void PublishIntent(const Intent& intent) override;
  std::vector<MapDelta> TakeMapDeltas() override;
  std::vector<Intent> TakeIntents() override;
  void SetNeighbourhood(const Neighbourhood& hood) override;
  std::string Implementation() const override { return "inprocess"; }

  // The same as the Take* calls without copying the messages (the
  // simulator's path; the bus shares one copy of each message). `out` is
  // replaced; its old capacity is reused for the next delivery.
  void TakeShared(std::vector<std::shared_ptr<const MapDelta>>* out);
  void TakeShared(std::vector<std::shared_ptr<const Intent>>* out);

 private:
  friend class InProcessBus;
  InProcessTransport(InProcessBus* bus, int endpoint) : bus_(bus), endpoint_(endpoint) {}

  InProcessBus* bus_;
  int endpoint_;
  Neighbourhood hood_;
  std::vector<std::shared_ptr<const MapDelta>> deltas_in_;
  std::vector<std::shared_ptr<const Intent>> intents_in_;
};

class InProcessBus {
 public:
  InProcessBus() = default;
  InProcessBus(const InProcessBus&) = delete;
  InProcessBus& operator=(const InProcessBus&) = delete;

  // Endpoints live as long as the bus.
  InProcessTransport* CreateEndpoint();
  // Moves everything published since the last call to the endpoints' inboxes.
  void Deliver();

 private:
  friend class InProcessTransport;
  struct Pending {
    int from;
    std::int32_t zone;
    MapDelta delta;
  };
  std::vector<std::unique_ptr<InProcessTransport>> endpoints_;
  std::vector<Pending> deltas_;
  std::vector<std::pair<int, Intent>> intents_;
  std::vector<std::shared_ptr<const Intent>> shared_intents_;
  // Who listens to which zone, (zone, endpoint) sorted, made at each Deliver.
  std::vector<std::pair<std::int32_t, int>> listeners_;
};

}  // namespace hexswarm

#endif  // HEXSWARM_TRANSPORT_IN_PROCESS_TRANSPORT_H_
