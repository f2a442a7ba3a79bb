// The SwarmTransport of every DDS vendor, over the vendor's channels.
//
// Short range: one map-delta writer per zone the drone publishes in and one
// reader per zone it listens to, each created the first time the zone is
// needed, in that zone's partition "<zone_prefix><zone>" alone, and then kept:
// a zone change only switches which cached writer is written and which
// readers are taken from. Partitions never change at run time (Cyclone 0.10
// cannot, and ignores a remote endpoint's change), and discovery and matching
// happen once per (drone, zone) instead of on every move. Readers of zones
// no longer listened to keep what arrives (bounded by the history depth) and
// are not taken from until the zone is listened again; the receiver (the
// InboxGatherer) discards what is older than the step it gathers. Caches are
// bounded: beyond kMaxCachedReaders / kMaxCachedWriters the endpoint unused
// the longest is deleted.
//
// Every reader notifies one DataSignal (SwarmChannels::arrivals), so that
// WaitForMessages blocks on all of them at once.
//
// Long range: intents in the global partition of the long-range domain. No
// self-delivery. A Take returns its batch ordered by (step, sender,
// sequence): DDS keeps each sender's order but not the order between
// senders, and this order is the in-process bus's when drones publish in id
// order.
#ifndef HEXSWARM_TRANSPORT_DDS_DDS_SWARM_TRANSPORT_H_
#define HEXSWARM_TRANSPORT_DDS_DDS_SWARM_TRANSPORT_H_

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "hexswarm/core/transport.h"
#include "hexswarm/transport/qos_profile.h"
#include "transport/dds/topic_channel.h"

namespace hexswarm::dds {

// Zones listened to and published in that keep their endpoints; a drone needs
// 9 readers and 1 writer at a time.
inline constexpr std::size_t kMaxCachedReaders = 36;
inline constexpr std::size_t kMaxCachedWriters = 9;

class DdsSwarmTransport final : public SwarmTransport {
 public:
  // `channels` must be complete. Creates the endpoints of `hood`.
  DdsSwarmTransport(std::string implementation, PartitionNames partitions,
                    Neighbourhood hood, SwarmChannels channels);

  void PublishMapDelta(const MapDelta& delta) override;
  void PublishIntent(const Intent& intent) override;
  std::vector<MapDelta> TakeMapDeltas() override;
  std::vector<Intent> TakeIntents() override;
  bool WaitForMessages(std::chrono::nanoseconds timeout) override;
  void SetNeighbourhood(const Neighbourhood& hood) override;
  std::string Implementation() const override { return implementation_; }

  // Map-delta endpoints created so far (discovery cost; tests).
  std::uint64_t delta_writers_created() const { return writers_created_; }
  std::uint64_t delta_readers_created() const { return readers_created_; }

 private:
  template <typename E>
  struct Cached {
    std::unique_ptr<E> endpoint;
    std::uint64_t used = 0;  // use_clock_ when last made current
  };
  void UseLocked(const Neighbourhood& hood);
  void MarkSeenLocked();
  template <typename E, typename F>
  E* Ensure(std::map<std::int32_t, Cached<E>>* cache, std::int32_t zone, std::size_t cap,
            const F& make, std::uint64_t* created);

  const std::string implementation_;
  const PartitionNames partitions_;
  std::mutex mu_;
  SwarmChannels channels_;
  std::map<std::int32_t, Cached<TopicWriter<MapDelta>>> writers_;
  std::map<std::int32_t, Cached<TopicReader<MapDelta>>> readers_;
  TopicWriter<MapDelta>* writer_ = nullptr;          // the own zone's
  std::vector<TopicReader<MapDelta>*> listening_;    // the listen zones'
  std::vector<std::int32_t> listen_zones_;           // sorted, unique
  Neighbourhood hood_;                               // as last set
  std::int32_t own_zone_ = 0;
  std::uint64_t use_clock_ = 0;
  // arrivals count at the first Take after the last wait (what that wait
  // compares with, so that nothing notified during the Takes is missed).
  std::uint64_t seen_ = 0;
  bool seen_marked_ = false;
  std::uint64_t writers_created_ = 0;
  std::uint64_t readers_created_ = 0;
};

}  // namespace hexswarm::dds

#endif  // HEXSWARM_TRANSPORT_DDS_DDS_SWARM_TRANSPORT_H_
