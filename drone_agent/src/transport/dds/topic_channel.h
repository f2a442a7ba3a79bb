// What a DDS vendor adapter provides: typed writers and readers of one topic,
// in the core's vocabulary. The swarm transport and the world links are
// written once on top of these (dds_swarm_transport.h, dds_world_links.h);
// each vendor only implements the channels.
#ifndef HEXSWARM_TRANSPORT_DDS_TOPIC_CHANNEL_H_
#define HEXSWARM_TRANSPORT_DDS_TOPIC_CHANNEL_H_

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hexswarm/core/messages.h"
#include "hexswarm/transport/world_link.h"
#include "transport/dds/data_signal.h"

namespace hexswarm::dds {

// Not thread-safe: the owner serialises calls.
template <typename T>
class TopicWriter {
 public:
  virtual ~TopicWriter() = default;
  virtual void Write(const T& message) = 0;
};

// Readers never return what their own participant wrote (no self-delivery).
// A reader created with a DataSignal notifies it whenever data arrives (from
// the vendor's listener), in addition to waking its own Wait.
template <typename T>
class TopicReader {
 public:
  virtual ~TopicReader() = default;
  // Appends everything that arrived since the last call to `out`. Invalid
  // samples (disposals, unregistrations) are skipped.
  virtual void TakeInto(std::vector<T>* out) = 0;
  std::vector<T> Take() {
    std::vector<T> out;
    TakeInto(&out);
    return out;
  }
  // Blocks until unread data may be there or `timeout` passed.
  virtual void Wait(std::chrono::nanoseconds timeout) = 0;
};

// An endpoint's partitions are fixed when it is created and never changed
// (Cyclone 0.10 cannot change them, and it ignores a remote endpoint's
// change): the swarm transport creates one map-delta writer per zone it
// publishes in and one reader per zone it listens to, each in that zone's
// partition alone, and keeps them.
template <typename T>
using WriterFactory =
    std::function<std::unique_ptr<TopicWriter<T>>(const std::vector<std::string>& partitions)>;
template <typename T>
using ReaderFactory =
    std::function<std::unique_ptr<TopicReader<T>>(const std::vector<std::string>& partitions)>;

struct SwarmChannels {
  WriterFactory<MapDelta> make_delta_writer;  // one per zone published in
  ReaderFactory<MapDelta> make_delta_reader;  // one per zone listened to
  std::unique_ptr<TopicWriter<Intent>> intent_writer;
  std::unique_ptr<TopicReader<Intent>> intent_reader;
  // Notified by every reader above when data arrives.
  std::shared_ptr<DataSignal> arrivals;
};

struct AgentChannels {
  std::unique_ptr<TopicReader<Tick>> tick_reader;
  std::unique_ptr<TopicReader<Observation>> observation_reader;
  std::unique_ptr<TopicWriter<MoveReport>> move_writer;
  std::unique_ptr<TopicWriter<Heartbeat>> heartbeat_writer;
};

struct WorldChannels {
  std::unique_ptr<TopicWriter<Tick>> tick_writer;
  // One writer per drone, in the drone's observation partition
  // (ObservationPartition), created on the drone's first observation.
  std::function<std::unique_ptr<TopicWriter<Observation>>(DroneId drone)>
      make_observation_writer;
  std::unique_ptr<TopicReader<MoveReport>> move_reader;
  std::unique_ptr<TopicReader<Heartbeat>> heartbeat_reader;
};

}  // namespace hexswarm::dds

#endif  // HEXSWARM_TRANSPORT_DDS_TOPIC_CHANNEL_H_
