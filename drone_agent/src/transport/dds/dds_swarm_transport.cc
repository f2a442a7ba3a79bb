#include "transport/dds/dds_swarm_transport.h"

#include <algorithm>
#include <tuple>
#include <utility>

#include "hexswarm/core/errors.h"

namespace hexswarm::dds {
namespace {

template <typename M>
void SortForDelivery(std::vector<M>& messages) {
  std::stable_sort(messages.begin(), messages.end(), [](const M& a, const M& b) {
    return std::tie(a.step, a.sender, a.sequence) < std::tie(b.step, b.sender, b.sequence);
  });
}

}  // namespace

std::vector<std::string> ListenPartitions(const PartitionNames& names,
                                          const Neighbourhood& hood) {
  std::vector<std::int32_t> zones = hood.listen_zones;
  std::sort(zones.begin(), zones.end());
  zones.erase(std::unique(zones.begin(), zones.end()), zones.end());
  std::vector<std::string> out;
  out.reserve(zones.size());
  for (const auto zone : zones) out.push_back(ZonePartition(names, zone));
  if (out.empty()) out.push_back(names.zone_prefix + "none");
  return out;
}

DdsSwarmTransport::DdsSwarmTransport(std::string implementation, PartitionNames partitions,
                                     Neighbourhood hood, SwarmChannels channels)
    : implementation_(std::move(implementation)),
      partitions_(std::move(partitions)),
      hood_(std::move(hood)),
      channels_(std::move(channels)) {
  if (!channels_.delta_writer || !channels_.delta_reader || !channels_.intent_writer ||
      !channels_.intent_reader) {
    throw TransportError(implementation_ + ": incomplete swarm channels");
  }
}

void DdsSwarmTransport::PublishMapDelta(const MapDelta& delta) {
  std::lock_guard<std::mutex> lock(mu_);
  channels_.delta_writer->Write(delta);
}

void DdsSwarmTransport::PublishIntent(const Intent& intent) {
  std::lock_guard<std::mutex> lock(mu_);
  channels_.intent_writer->Write(intent);
}

std::vector<MapDelta> DdsSwarmTransport::TakeMapDeltas() {
  std::lock_guard<std::mutex> lock(mu_);
  auto out = channels_.delta_reader->Take();
  SortForDelivery(out);
  return out;
}

std::vector<Intent> DdsSwarmTransport::TakeIntents() {
  std::lock_guard<std::mutex> lock(mu_);
  auto out = channels_.intent_reader->Take();
  SortForDelivery(out);
  return out;
}

void DdsSwarmTransport::SetNeighbourhood(const Neighbourhood& hood) {
  std::lock_guard<std::mutex> lock(mu_);
  if (hood.own_zone != hood_.own_zone) {
    channels_.delta_writer->SetPartitions({ZonePartition(partitions_, hood.own_zone)});
  }
  const auto listen = ListenPartitions(partitions_, hood);
  if (listen != ListenPartitions(partitions_, hood_)) {
    channels_.delta_reader->SetPartitions(listen);
  }
  hood_ = hood;
}

}  // namespace hexswarm::dds
