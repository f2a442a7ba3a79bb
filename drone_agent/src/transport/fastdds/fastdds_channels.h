// Fast DDS implementations of the vendor-free TopicWriter / TopicReader.
// A partition change is a set_qos on the publisher / subscriber.
#ifndef HEXSWARM_TRANSPORT_FASTDDS_FASTDDS_CHANNELS_H_
#define HEXSWARM_TRANSPORT_FASTDDS_FASTDDS_CHANNELS_H_

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

#include "hexswarm/transport/qos_profile.h"
#include "transport/dds/topic_channel.h"
#include "transport/fastdds/conversions.h"
#include "transport/fastdds/fastdds_error.h"
#include "transport/fastdds/fastdds_participant.h"
#include "transport/fastdds/qos_mapping.h"

namespace hexswarm::fastdds {

// Wire<Core>: the generated type of a core message, and its type support.
template <typename Core> struct Wire;
template <> struct Wire<MapDelta> { using Type = msg::MapDelta; using PubSub = msg::MapDeltaPubSubType; };
template <> struct Wire<Intent> { using Type = msg::Intent; using PubSub = msg::IntentPubSubType; };
template <> struct Wire<Tick> { using Type = msg::Tick; using PubSub = msg::TickPubSubType; };
template <> struct Wire<Observation> { using Type = msg::Observation; using PubSub = msg::ObservationPubSubType; };
template <> struct Wire<MoveReport> { using Type = msg::Move; using PubSub = msg::MovePubSubType; };
template <> struct Wire<Heartbeat> { using Type = msg::Heartbeat; using PubSub = msg::HeartbeatPubSubType; };

template <typename Core>
eprosima::fastdds::dds::Topic* TopicOf(FastDdsParticipant& participant, const std::string& name) {
  return participant.GetTopic(
      name, eprosima::fastdds::dds::TypeSupport(new typename Wire<Core>::PubSub()));
}

template <typename Core>
class FastDdsWriter final : public dds::TopicWriter<Core> {
 public:
  FastDdsWriter(std::shared_ptr<FastDdsParticipant> participant, const std::string& topic,
                const QosProfile& qos, const std::vector<std::string>& partitions)
      : participant_(std::move(participant)), topic_(topic) {
    publisher_ = CheckCreated(participant_->get()->create_publisher(ToPublisherQos(partitions)),
                              "create_publisher for " + topic_);
    writer_ = CheckCreated(publisher_->create_datawriter(TopicOf<Core>(*participant_, topic_),
                                                         ToDataWriterQos(qos)),
                           "create_datawriter for " + topic_);
  }
  ~FastDdsWriter() override {
    publisher_->delete_datawriter(writer_);
    participant_->get()->delete_publisher(publisher_);
  }

  void Write(const Core& message) override {
    typename Wire<Core>::Type sample;
    ToWire(message, &sample);
    if (!writer_->write(&sample)) ThrowFastDdsError("write on " + topic_, "DataWriter::write failed");
  }

  void SetPartitions(const std::vector<std::string>& partitions) override {
    Check(publisher_->set_qos(ToPublisherQos(partitions)), "set_qos (partition) on " + topic_);
  }

 private:
  std::shared_ptr<FastDdsParticipant> participant_;
  std::string topic_;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

template <typename Core>
class FastDdsReader final : public dds::TopicReader<Core> {
 public:
  FastDdsReader(std::shared_ptr<FastDdsParticipant> participant, const std::string& topic,
                const QosProfile& qos, const std::vector<std::string>& partitions)
      : participant_(std::move(participant)),
        topic_(topic),
        own_prefix_(participant_->get()->guid().guidPrefix) {
    subscriber_ = CheckCreated(participant_->get()->create_subscriber(ToSubscriberQos(partitions)),
                               "create_subscriber for " + topic_);
    reader_ = CheckCreated(subscriber_->create_datareader(TopicOf<Core>(*participant_, topic_),
                                                          ToDataReaderQos(qos)),
                           "create_datareader for " + topic_);
  }
  ~FastDdsReader() override {
    subscriber_->delete_datareader(reader_);
    participant_->get()->delete_subscriber(subscriber_);
  }

  std::vector<Core> Take() override {
    std::vector<Core> out;
    typename Wire<Core>::Type sample;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader_->take_next_sample(&sample, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      // No self-delivery: skip what this participant's own writers wrote.
      if (info.sample_identity.writer_guid().guidPrefix == own_prefix_) continue;
      out.push_back(FromWire(sample));
    }
    return out;
  }

  void Wait(std::chrono::nanoseconds timeout) override {
    const auto ns = std::max<std::int64_t>(0, timeout.count());
    reader_->wait_for_unread_message(eprosima::fastrtps::Duration_t(
        static_cast<std::int32_t>(ns / 1000000000), static_cast<std::uint32_t>(ns % 1000000000)));
  }

  void SetPartitions(const std::vector<std::string>& partitions) override {
    Check(subscriber_->set_qos(ToSubscriberQos(partitions)), "set_qos (partition) on " + topic_);
  }

 private:
  std::shared_ptr<FastDdsParticipant> participant_;
  std::string topic_;
  eprosima::fastrtps::rtps::GuidPrefix_t own_prefix_;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace hexswarm::fastdds

#endif  // HEXSWARM_TRANSPORT_FASTDDS_FASTDDS_CHANNELS_H_
