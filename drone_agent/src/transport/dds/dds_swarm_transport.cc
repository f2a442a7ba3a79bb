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

std::vector<std::int32_t> SortedZones(std::vector<std::int32_t> zones) {
  std::sort(zones.begin(), zones.end());
  zones.erase(std::unique(zones.begin(), zones.end()), zones.end());
  return zones;
}

}  // namespace

DdsSwarmTransport::DdsSwarmTransport(std::string implementation, PartitionNames partitions,
                                     Neighbourhood hood, SwarmChannels channels)
    : implementation_(std::move(implementation)),
      partitions_(std::move(partitions)),
      channels_(std::move(channels)) {
  if (!channels_.make_delta_writer || !channels_.make_delta_reader ||
      !channels_.intent_writer || !channels_.intent_reader || !channels_.arrivals) {
    throw TransportError(implementation_ + ": incomplete swarm channels");
  }
  std::lock_guard<std::mutex> lock(mu_);
  UseLocked(hood);
}

template <typename E, typename F>
E* DdsSwarmTransport::Ensure(std::map<std::int32_t, Cached<E>>* cache, std::int32_t zone,
                             std::size_t cap, const F& make, std::uint64_t* created) {
  auto it = cache->find(zone);
  if (it == cache->end()) {
    if (cache->size() >= cap) {  // delete the one unused the longest
      auto oldest = cache->end();
      for (auto c = cache->begin(); c != cache->end(); ++c) {
        if (c->second.used < use_clock_ && (oldest == cache->end() ||
                                            c->second.used < oldest->second.used)) {
          oldest = c;
        }
      }
      if (oldest != cache->end()) cache->erase(oldest);
    }
    auto endpoint = make(std::vector<std::string>{ZonePartition(partitions_, zone)});
    if (!endpoint) throw TransportError(implementation_ + ": no map-delta endpoint created");
    ++*created;
    it = cache->emplace(zone, Cached<E>{std::move(endpoint), 0}).first;
  }
  it->second.used = use_clock_;
  return it->second.endpoint.get();
}

void DdsSwarmTransport::UseLocked(const Neighbourhood& hood) {
  ++use_clock_;
  // Until this neighbourhood is complete, nothing is written or taken (a
  // failure half-way leaves no pointer to an evicted endpoint, and the same
  // neighbourhood is tried again on the next call).
  hood_ = Neighbourhood{};
  writer_ = nullptr;
  listening_.clear();
  // The zone published in until now keeps its writer through this change:
  // its last sample may still be on its way to readers gathering it.
  const std::int32_t previous_own = own_zone_;
  own_zone_ = hood.own_zone;
  listen_zones_ = SortedZones(hood.listen_zones);
  // The zones ahead: the caps keep what is in use now (and the writer of the
  // zone published in until now), then as many of these as fit (lowest ids
  // first; only with a radius under 2 cells can there be more than fit, and
  // a zone left out only loses its head start).
  std::vector<std::int32_t> publish_ahead = SortedZones(hood.publish_ahead);
  std::vector<std::int32_t> listen_ahead = SortedZones(hood.listen_ahead);
  publish_ahead.resize(std::min(publish_ahead.size(), kMaxCachedWriters - 2));
  listen_ahead.resize(
      std::min(listen_ahead.size(), kMaxCachedReaders - std::min(kMaxCachedReaders, listen_zones_.size())));
  // The endpoints in use or ahead now are marked with the new clock before
  // any other is created, so that eviction never deletes one of them.
  const auto mark = [this](auto* cache, const std::vector<std::int32_t>& zones) {
    for (const auto zone : zones) {
      if (auto it = cache->find(zone); it != cache->end()) it->second.used = use_clock_;
    }
  };
  mark(&readers_, listen_zones_);
  mark(&readers_, listen_ahead);
  mark(&writers_, {own_zone_, previous_own});
  mark(&writers_, publish_ahead);
  writer_ = Ensure(&writers_, own_zone_, kMaxCachedWriters, channels_.make_delta_writer,
                   &writers_created_);
  for (const auto zone : listen_zones_) {
    listening_.push_back(Ensure(&readers_, zone, kMaxCachedReaders, channels_.make_delta_reader,
                                &readers_created_));
  }
  // Ahead: created now (discovered and matched before they carry anything),
  // neither written nor taken.
  for (const auto zone : publish_ahead) {
    Ensure(&writers_, zone, kMaxCachedWriters, channels_.make_delta_writer, &writers_created_);
  }
  for (const auto zone : listen_ahead) {
    Ensure(&readers_, zone, kMaxCachedReaders, channels_.make_delta_reader, &readers_created_);
  }
  hood_ = hood;
}

void DdsSwarmTransport::PublishMapDelta(const MapDelta& delta) {
  std::lock_guard<std::mutex> lock(mu_);
  if (writer_ == nullptr) {
    throw TransportError(implementation_ + ": no map-delta writer (the last neighbourhood failed)");
  }
  writer_->Write(delta);
}

void DdsSwarmTransport::PublishIntent(const Intent& intent) {
  std::lock_guard<std::mutex> lock(mu_);
  channels_.intent_writer->Write(intent);
}

void DdsSwarmTransport::MarkSeenLocked() {
  if (seen_marked_) return;
  seen_ = channels_.arrivals->count();
  seen_marked_ = true;
}

std::vector<MapDelta> DdsSwarmTransport::TakeMapDeltas() {
  std::lock_guard<std::mutex> lock(mu_);
  MarkSeenLocked();
  std::vector<MapDelta> out;
  for (TopicReader<MapDelta>* reader : listening_) reader->TakeInto(&out);
  SortForDelivery(out);
  return out;
}

std::vector<Intent> DdsSwarmTransport::TakeIntents() {
  std::lock_guard<std::mutex> lock(mu_);
  MarkSeenLocked();
  auto out = channels_.intent_reader->Take();
  SortForDelivery(out);
  return out;
}

bool DdsSwarmTransport::WaitForMessages(std::chrono::nanoseconds timeout) {
  std::uint64_t seen = 0;
  {
    std::lock_guard<std::mutex> lock(mu_);
    MarkSeenLocked();  // no Take since the last wait: wait from now
    seen = seen_;
    seen_marked_ = false;
  }
  channels_.arrivals->WaitChange(seen, timeout);  // not under mu_
  return true;
}

void DdsSwarmTransport::SetNeighbourhood(const Neighbourhood& hood) {
  std::lock_guard<std::mutex> lock(mu_);
  if (hood == hood_) return;
  UseLocked(hood);
}

}  // namespace hexswarm::dds
