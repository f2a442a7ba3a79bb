// The SwarmTransport of every DDS vendor, over the vendor's channels.
//
// Short range: map deltas are written in partition "<zone_prefix><own_zone>"
// and read from the partitions of the listen zones. Long range: intents in the
// global partition of the long-range domain. No self-delivery. A Take returns
// its batch ordered by (step, sender, sequence): DDS keeps each sender's order
// but not the order between senders, and this order is the in-process bus's
// when drones publish in id order.
#ifndef HEXSWARM_TRANSPORT_DDS_DDS_SWARM_TRANSPORT_H_
#define HEXSWARM_TRANSPORT_DDS_DDS_SWARM_TRANSPORT_H_

#include <mutex>
#include <string>
#include <vector>

#include "hexswarm/core/transport.h"
#include "hexswarm/transport/qos_profile.h"
#include "transport/dds/topic_channel.h"

namespace hexswarm::dds {

// The partitions of a neighbourhood's listen zones. An empty list would be
// DDS's default partition, so it becomes "<zone_prefix>none", which nobody
// publishes in.
std::vector<std::string> ListenPartitions(const PartitionNames& names,
                                          const Neighbourhood& hood);

class DdsSwarmTransport final : public SwarmTransport {
 public:
  // `channels` must be complete; they were created in `hood`.
  DdsSwarmTransport(std::string implementation, PartitionNames partitions,
                    Neighbourhood hood, SwarmChannels channels);

  void PublishMapDelta(const MapDelta& delta) override;
  void PublishIntent(const Intent& intent) override;
  std::vector<MapDelta> TakeMapDeltas() override;
  std::vector<Intent> TakeIntents() override;
  void SetNeighbourhood(const Neighbourhood& hood) override;
  std::string Implementation() const override { return implementation_; }

 private:
  const std::string implementation_;
  const PartitionNames partitions_;
  std::mutex mu_;
  Neighbourhood hood_;
  SwarmChannels channels_;
};

}  // namespace hexswarm::dds

#endif  // HEXSWARM_TRANSPORT_DDS_DDS_SWARM_TRANSPORT_H_
