#include "hexswarm/transport/in_process_transport.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace hexswarm {

void InProcessTransport::PublishMapDelta(const MapDelta& delta) {
  bus_->deltas_.push_back({endpoint_, hood_.own_zone, delta});
}

void InProcessTransport::PublishIntent(const Intent& intent) {
  bus_->intents_.emplace_back(endpoint_, intent);
}

std::vector<MapDelta> InProcessTransport::TakeMapDeltas() {
  std::vector<MapDelta> out;
  out.reserve(deltas_in_.size());
  for (const auto& m : deltas_in_) out.push_back(*m);
  deltas_in_.clear();
  return out;
}

std::vector<Intent> InProcessTransport::TakeIntents() {
  std::vector<Intent> out;
  out.reserve(intents_in_.size());
  for (const auto& m : intents_in_) out.push_back(*m);
  intents_in_.clear();
  return out;
}

void InProcessTransport::TakeShared(std::vector<std::shared_ptr<const MapDelta>>* out) {
  out->clear();
  out->swap(deltas_in_);
}

void InProcessTransport::TakeShared(std::vector<std::shared_ptr<const Intent>>* out) {
  out->clear();
  out->swap(intents_in_);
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
  if (!deltas_.empty()) {
    // Each delta to the endpoints listening to its zone: found in an index
    // of the listeners instead of asking every endpoint.
    listeners_.clear();
    for (const auto& ep : endpoints_) {
      const auto& zones = ep->hood_.listen_zones;
      for (std::size_t i = 0; i < zones.size(); ++i) {
        if (i == 0 || zones[i] != zones[i - 1]) listeners_.emplace_back(zones[i], ep->endpoint_);
      }
    }
    std::sort(listeners_.begin(), listeners_.end());
  }
  for (auto& p : deltas_) {
    auto shared = std::make_shared<const MapDelta>(std::move(p.delta));
    auto it = std::lower_bound(listeners_.begin(), listeners_.end(),
                               std::make_pair(p.zone, std::numeric_limits<int>::min()));
    for (; it != listeners_.end() && it->first == p.zone; ++it) {
      if (it->second != p.from) endpoints_[static_cast<std::size_t>(it->second)]->deltas_in_.push_back(shared);
    }
  }
  shared_intents_.clear();
  for (auto& entry : intents_) {
    shared_intents_.push_back(std::make_shared<const Intent>(entry.second));
  }
  for (auto& ep : endpoints_) {
    for (std::size_t i = 0; i < intents_.size(); ++i) {
      if (intents_[i].first != ep->endpoint_) ep->intents_in_.push_back(shared_intents_[i]);
    }
  }
  deltas_.clear();
  intents_.clear();
}

}  // namespace hexswarm
