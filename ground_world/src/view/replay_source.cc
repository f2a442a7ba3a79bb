#include "hexswarm/view/replay_source.h"

#include <algorithm>
#include <cmath>

#include "hexswarm/record/foxglove.h"
#include "hexswarm/record/mcap_reader.h"
#include "hexswarm/view/foxglove_server.h"
#include "source_json.h"

namespace hexswarm::view {
namespace {

using nlohmann::json;

// Strict first; a file whose end is missing is read as far as it goes.
mcap::McapReader OpenRecording(const std::string& path, std::vector<std::string>* warnings) {
  try {
    return mcap::McapReader::OpenFile(path);
  } catch (const mcap::McapError& strict) {
    mcap::McapReadOptions recover;
    recover.mode = mcap::ReadMode::kRecover;
    mcap::McapReader reader = mcap::McapReader::OpenFile(path, recover);
    if (reader.report().messages == 0) throw strict;
    warnings->push_back(path + " is incomplete (" + strict.what() + "); read " +
                        std::to_string(reader.report().messages) + " messages up to byte " +
                        std::to_string(reader.report().valid_bytes) + ": " +
                        reader.report().stopped);
    return reader;
  }
}

ViewChannel ToViewChannel(const mcap::Channel& c, const mcap::McapReader& reader) {
  ViewChannel v;
  v.id = c.id;
  v.topic = c.topic;
  v.encoding = c.message_encoding;
  v.latched = IsStateTopic(c.topic);
  const auto s = reader.schemas().find(c.schema_id);
  if (s == reader.schemas().end()) return v;
  v.schema_name = s->second.name;
  v.schema_encoding = s->second.encoding;
  const std::vector<std::uint8_t>& data = s->second.data;
  // Binary schemas travel in base64, as the protocol asks.
  if (v.schema_encoding == "protobuf" || v.schema_encoding == "flatbuffer") {
    v.schema = foxglove::Base64(data.data(), data.size());
  } else {
    v.schema.assign(data.begin(), data.end());
  }
  return v;
}

}  // namespace

ReplaySource::ReplaySource(const std::string& path, ReplayOptions options)
    : path_(path), options_(options), playing_(!options.start_paused), rate_(options.rate) {
  if (!(options.rate > 0) || !std::isfinite(options.rate)) {
    throw ViewError("replay: rate " + std::to_string(options.rate) + " (allowed: a number > 0)");
  }
  Load(path);
  if (!messages_.empty()) now_log_ = messages_.front().log_time;
}

void ReplaySource::Load(const std::string& path) {
  const mcap::McapReader reader = OpenRecording(path, &warnings_);
  std::map<ChannelId, std::string> topics;
  for (const auto& [id, channel] : reader.channels()) {
    channels_.push_back(ToViewChannel(channel, reader));
    topics[id] = channel.topic;
    if (IsStateTopic(channel.topic)) state_channels_[channel.topic] = id;
  }
  for (const mcap::Metadata& m : reader.metadata()) {
    for (const auto& [key, value] : m.values) metadata_[m.name][key] = value;
  }
  reader.ForEachMessage([&](const mcap::MessageView& m) {
    Message copy{m.channel_id, m.log_time, MakePayload(m.data.data, m.data.size)};
    history_.Add(topics[m.channel_id], m.log_time, copy.payload);
    messages_.push_back(std::move(copy));
  });
  if (history_.ignored() > 0) {
    warnings_.push_back(std::to_string(history_.ignored()) +
                        " world messages are not what their schema says and are not drawn");
  }
}

std::int64_t ReplaySource::first_step() const {
  return history_.steps().empty() ? -1 : history_.steps().front().step;
}
std::int64_t ReplaySource::last_step() const {
  return history_.steps().empty() ? -1 : history_.steps().back().step;
}

void ReplaySource::Attach(FoxgloveServer* server) {
  for (const ViewChannel& c : channels_) server->Advertise(c);
  std::lock_guard<std::mutex> lock(mu_);
  server_ = server;
  Reanchor();
}

void ReplaySource::Detach() {
  std::lock_guard<std::mutex> lock(mu_);
  server_ = nullptr;
}

void ReplaySource::RequestStop() {
  std::lock_guard<std::mutex> lock(mu_);
  stop_ = true;
  cv_.notify_all();
}

void ReplaySource::Run() {
  std::unique_lock<std::mutex> lock(mu_);
  while (!stop_) {
    if (!playing_ || server_ == nullptr || messages_.empty()) {
      cv_.wait(lock);
    } else if (next_ >= messages_.size()) {
      if (options_.loop && !history_.steps().empty()) {
        SeekLocked(first_step());
      } else if (options_.loop) {
        next_ = 0;
        now_log_ = messages_.front().log_time;
        Reanchor();
      } else {
        playing_ = false;
      }
    } else if (const Clock::time_point due = DueLocked(messages_[next_].log_time);
               Clock::now() < due) {
      cv_.wait_until(lock, due);
    } else {
      PublishNextLocked();
    }
  }
}

ReplaySource::Clock::time_point ReplaySource::DueLocked(std::uint64_t log_time) const {
  if (log_time <= now_log_) return anchor_wall_;
  const double wall_ns = static_cast<double>(log_time - now_log_) / rate_;
  return anchor_wall_ + std::chrono::duration_cast<Clock::duration>(
                            std::chrono::duration<double, std::nano>(wall_ns));
}

// Every message of the next log time, after a Time frame.
void ReplaySource::PublishNextLocked() {
  const std::uint64_t t = messages_[next_].log_time;
  server_->PublishTime(t);
  for (; next_ < messages_.size() && messages_[next_].log_time == t; ++next_) {
    server_->Publish(messages_[next_].channel, t, messages_[next_].payload);
  }
  // The pace is kept from the time this log time was due, not from when
  // the thread woke, so that lateness does not add up.
  anchor_wall_ = DueLocked(t);
  now_log_ = t;
}

void ReplaySource::Reanchor() { anchor_wall_ = Clock::now(); }

void ReplaySource::SeekLocked(std::int64_t step) {
  const std::optional<StepPoint> at = history_.StepAtOrBefore(step);
  if (!at) throw ViewError("replay: " + path_ + " has no " + kMetricsTopic + " steps to seek by");
  const std::uint64_t t = at->log_time;
  next_ = static_cast<std::size_t>(
      std::upper_bound(messages_.begin(), messages_.end(), t,
                       [](std::uint64_t x, const Message& m) { return x < m.log_time; }) -
      messages_.begin());
  now_log_ = t;
  Reanchor();
  if (server_ == nullptr) return;
  server_->PublishTime(t);
  for (const auto& [topic, id] : state_channels_) {
    if (const TimedPayload* p = history_.LatestAt(topic, t)) server_->Publish(id, p->log_time, p->payload);
  }
}

std::string ReplaySource::Control(const ControlRequest& request) {
  std::lock_guard<std::mutex> lock(mu_);
  if (request.rate) {
    rate_ = *request.rate;
    Reanchor();
  }
  if (request.step) SeekLocked(*request.step);
  if (request.playing) {
    // Play at the end starts again from the first step.
    if (*request.playing && next_ >= messages_.size() && !request.step && !history_.steps().empty()) {
      SeekLocked(first_step());
    }
    playing_ = *request.playing;
    Reanchor();
  }
  cv_.notify_all();
  return InfoJsonLocked();
}

std::string ReplaySource::InfoJson() const {
  std::lock_guard<std::mutex> lock(mu_);
  return InfoJsonLocked();
}

std::string ReplaySource::InfoJsonLocked() const {
  json info = {{"mode", "replay"},
               {"file", path_},
               {"playing", playing_},
               {"at_end", next_ >= messages_.size()},
               {"rate", rate_},
               {"loop", options_.loop},
               {"messages", messages_.size()},
               {"channels", ChannelListJson(channels_)},
               {"metadata", metadata_},
               {"warnings", warnings_},
               {"server", ServerStatsJson(server_)}};
  AddStepsJson(history_, now_log_, &info);
  return DumpJson(info);
}

std::string ReplaySource::FrameJson(std::optional<std::int64_t> step) const {
  std::lock_guard<std::mutex> lock(mu_);
  if (!step) {
    const std::optional<StepPoint> now = history_.StepAtTime(now_log_);
    if (now) step = now->step;
    else if (!history_.steps().empty()) step = first_step();  // before the first step
  }
  return history_.FrameJson(step);
}

}  // namespace hexswarm::view
