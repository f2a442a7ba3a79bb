#include "hexswarm/view/live_feed.h"

#include "channel_ids.h"
#include "hexswarm/record/foxglove.h"
#include "hexswarm/view/foxglove_server.h"
#include "source_json.h"

namespace hexswarm::view {

ChannelId LiveFeed::AddChannel(ViewChannel channel) {
  std::lock_guard<std::mutex> lock(mu_);
  AssignChannelId(channels_, &channel);
  channel.latched = channel.latched || IsStateTopic(channel.topic);
  const ChannelId id = channel.id;
  if (server_ != nullptr) server_->Advertise(channel);
  channels_.emplace(id, std::move(channel));
  return id;
}

void LiveFeed::Publish(ChannelId channel, std::uint64_t log_time, Payload payload) {
  std::lock_guard<std::mutex> lock(mu_);
  const auto it = channels_.find(channel);
  if (it == channels_.end()) {
    throw ViewError("live view: publish on channel " + std::to_string(channel) +
                    ", which was not added");
  }
  ++published_;
  history_.Add(it->second.topic, log_time, payload);
  const bool later = !any_time_ || log_time > last_time_;
  if (later) {
    last_time_ = log_time;
    any_time_ = true;
  }
  if (server_ == nullptr) return;
  if (later) server_->PublishTime(log_time);
  server_->Publish(channel, log_time, std::move(payload));
}

void LiveFeed::SetMetadata(const std::string& key, const std::string& value) {
  std::lock_guard<std::mutex> lock(mu_);
  metadata_[key] = value;
}

void LiveFeed::Attach(FoxgloveServer* server) {
  std::lock_guard<std::mutex> lock(mu_);
  for (const auto& [id, channel] : channels_) server->Advertise(channel);
  // The latest state, for clients that subscribe before the next step.
  for (const auto& [id, channel] : channels_) {
    if (const TimedPayload* p = history_.LatestAt(channel.topic, last_time_)) {
      server->Publish(id, p->log_time, p->payload);
    }
  }
  server_ = server;
}

void LiveFeed::Detach() {
  std::lock_guard<std::mutex> lock(mu_);
  server_ = nullptr;
}

void LiveFeed::Run() {
  std::unique_lock<std::mutex> lock(mu_);
  cv_.wait(lock, [this] { return stop_; });
}

void LiveFeed::RequestStop() {
  std::lock_guard<std::mutex> lock(mu_);
  stop_ = true;
  cv_.notify_all();
}

std::string LiveFeed::InfoJson() const {
  std::lock_guard<std::mutex> lock(mu_);
  std::vector<ViewChannel> list;
  for (const auto& [id, channel] : channels_) list.push_back(channel);
  nlohmann::json info = {{"mode", "live"},
                         {"playing", true},
                         {"rate", 1.0},
                         {"messages", published_},
                         {"channels", ChannelListJson(list)},
                         {"metadata", metadata_},
                         {"warnings", nlohmann::json::array()},
                         {"server", ServerStatsJson(server_)}};
  AddStepsJson(history_, last_time_, &info);
  return DumpJson(info);
}

std::string LiveFeed::FrameJson(std::optional<std::int64_t> /*step*/) const {
  std::lock_guard<std::mutex> lock(mu_);
  return history_.FrameJson(std::nullopt);  // a live run keeps its latest state only
}

std::string LiveFeed::Control(const ControlRequest& request) {
  if (!request.empty()) throw ViewError("a live run cannot seek, pause or change its rate");
  return InfoJson();
}

namespace {

ViewChannel JsonChannel(const char* topic, const foxglove::JsonSchema& schema) {
  ViewChannel c;
  c.topic = topic;
  c.encoding = foxglove::kMessageEncoding;
  c.schema_name = schema.name;
  c.schema = std::string(schema.text);
  c.schema_encoding = foxglove::kSchemaEncoding;
  return c;
}

}  // namespace

WorldChannels AddWorldChannels(LiveFeed* feed) {
  WorldChannels w;
  w.grid = feed->AddChannel(JsonChannel(kGridTopic, foxglove::GridSchema()));
  w.scene = feed->AddChannel(JsonChannel(kSceneTopic, foxglove::SceneUpdateSchema()));
  w.metrics = feed->AddChannel(JsonChannel(kMetricsTopic, foxglove::MetricsSchema()));
  w.events = feed->AddChannel(JsonChannel(kEventsTopic, foxglove::LogSchema()));
  return w;
}

}  // namespace hexswarm::view
