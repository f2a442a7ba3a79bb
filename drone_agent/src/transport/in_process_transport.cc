#include "hexswarm/transport/in_process_transport.h"

#include <algorithm>
#include <utility>

namespace hexswarm {

void InProcessTransport::PublishMapDelta(const MapDelta& delta) {
  bus_->deltas_.push_back({endpoint_, hood_.own_zone, delta});
}

void InProcessTransport::PublishIntent(const Intent& intent) {
  bus_->intents_.emplace_back(endpoint_, intent);
}

std::vector<MapDelta> InProcessTransport::TakeMapDeltas() {
  return std::exchange(deltas_in_, {});
}

std::vector<Intent> InProcessTransport::TakeIntents() {
  return std::exchange(intents_in_, {});
}

void InProcessTransport::SetNeighbourhood(const Neighbourhood& hood) {
  hood_ = hood;
  std::sort(hood_.listen_zones.begin(), hood_.listen_zones.end());
}

InProcessTransport* InProcessBus::CreateEndpoint() {
  const int id = static_cast<int>(endpoints_.size());
  endpoints_.push_back(
      std::unique_ptr<InProcessTransport>(new InProcessTransport(this, id)));
  return endpoints_.back().get();
}

void InProcessBus::Deliver() {
  for (const auto& p : deltas_) {
    for (auto& ep : endpoints_) {
      if (ep->endpoint_ == p.from) continue;
      const auto& zones = ep->hood_.listen_zones;
      if (std::binary_search(zones.begin(), zones.end(), p.zone)) {
        ep->deltas_in_.push_back(p.delta);
      }
    }
  }
  for (const auto& [from, intent] : intents_) {
    for (auto& ep : endpoints_) {
      if (ep->endpoint_ != from) ep->intents_in_.push_back(intent);
    }
  }
  deltas_.clear();
  intents_.clear();
}

}  // namespace hexswarm
