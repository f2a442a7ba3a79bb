// What a DDS vendor adapter provides: typed writers and readers of one topic,
// in the core's vocabulary. The swarm transport and the world links are
// written once on top of these (dds_swarm_transport.h, dds_world_links.h);
// each vendor only implements the channels.
#ifndef HEXSWARM_TRANSPORT_DDS_TOPIC_CHANNEL_H_
#define HEXSWARM_TRANSPORT_DDS_TOPIC_CHANNEL_H_

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "hexswarm/core/messages.h"
#include "hexswarm/transport/world_link.h"

namespace hexswarm::dds {

// Not thread-safe: the owner serialises calls.
template <typename T>
class TopicWriter {
 public:
  virtual ~TopicWriter() = default;
  virtual void Write(const T& message) = 0;
  // Moves the writer to other partitions (the vendor may recreate it).
  virtual void SetPartitions(const std::vector<std::string>& partitions) = 0;
};

// Readers never return what their own participant wrote (no self-delivery).
template <typename T>
class TopicReader {
 public:
  virtual ~TopicReader() = default;
  // Everything that arrived since the last call. Invalid samples (disposals,
  // unregistrations) are skipped.
  virtual std::vector<T> Take() = 0;
  // Blocks until unread data may be there or `timeout` passed.
  virtual void Wait(std::chrono::nanoseconds timeout) = 0;
  // Moves the reader to other partitions; what arrived before is kept.
  virtual void SetPartitions(const std::vector<std::string>& partitions) = 0;
};

struct SwarmChannels {
  std::unique_ptr<TopicWriter<MapDelta>> delta_writer;
  std::unique_ptr<TopicReader<MapDelta>> delta_reader;
  std::unique_ptr<TopicWriter<Intent>> intent_writer;
  std::unique_ptr<TopicReader<Intent>> intent_reader;
};

struct AgentChannels {
  std::unique_ptr<TopicReader<Tick>> tick_reader;
  std::unique_ptr<TopicReader<Observation>> observation_reader;
  std::unique_ptr<TopicWriter<MoveReport>> move_writer;
  std::unique_ptr<TopicWriter<Heartbeat>> heartbeat_writer;
};

struct WorldChannels {
  std::unique_ptr<TopicWriter<Tick>> tick_writer;
  std::unique_ptr<TopicWriter<Observation>> observation_writer;
  std::unique_ptr<TopicReader<MoveReport>> move_reader;
  std::unique_ptr<TopicReader<Heartbeat>> heartbeat_reader;
};

}  // namespace hexswarm::dds

#endif  // HEXSWARM_TRANSPORT_DDS_TOPIC_CHANNEL_H_
