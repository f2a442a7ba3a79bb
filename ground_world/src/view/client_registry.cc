#include "hexswarm/view/client_registry.h"

#include <string>

#include "channel_ids.h"

namespace hexswarm::view {

ClientRegistry::ClientRegistry(ServerInfo info, QueueLimits limits)
    : info_(std::move(info)), limits_(limits) {}

ClientKey ClientRegistry::Connect() {
  std::lock_guard<std::mutex> lock(mu_);
  const ClientKey key = next_client_++;
  Client& c = clients_.emplace(key, Client(limits_)).first->second;
  c.queue.PushText(ServerInfoJson(info_));
  std::vector<ViewChannel> list;
  for (const auto& [id, channel] : channels_) list.push_back(channel);
  c.queue.PushText(AdvertiseJson(list));
  return key;
}

void ClientRegistry::Disconnect(ClientKey client) {
  std::lock_guard<std::mutex> lock(mu_);
  const auto it = clients_.find(client);
  if (it == clients_.end()) return;
  dropped_by_gone_ += it->second.queue.dropped();
  clients_.erase(it);
}

void ClientRegistry::HandleText(ClientKey client, std::string_view text) {
  const ClientRequest request = ParseClientRequest(text);
  std::lock_guard<std::mutex> lock(mu_);
  const auto it = clients_.find(client);
  if (it == clients_.end()) return;
  Client& c = it->second;
  switch (request.kind) {
    case ClientRequest::Kind::kSubscribe:
      for (const Subscription& s : request.subscriptions) Subscribe(&c, s);
      return;
    case ClientRequest::Kind::kUnsubscribe:
      for (SubscriptionId id : request.unsubscriptions) Unsubscribe(&c, id);
      return;
    case ClientRequest::Kind::kUnsupported:
      c.queue.PushText(StatusJson(StatusLevel::kWarning,
                                  "op '" + request.op + "' is not supported by this server"));
      return;
    case ClientRequest::Kind::kInvalid:
      c.queue.PushText(StatusJson(StatusLevel::kError, "invalid message" +
                                  (request.op.empty() ? "" : " '" + request.op + "'") + ": " +
                                  request.error));
      return;
  }
}

void ClientRegistry::HandleBinary(ClientKey client) {
  std::lock_guard<std::mutex> lock(mu_);
  const auto it = clients_.find(client);
  if (it == clients_.end()) return;
  it->second.queue.PushText(StatusJson(
      StatusLevel::kError, "binary messages are not accepted (no clientPublish capability)"));
}

void ClientRegistry::Subscribe(Client* c, const Subscription& s) {
  if (channels_.count(s.channel) == 0) {
    c->queue.PushText(StatusJson(StatusLevel::kWarning, "cannot subscribe: channel " +
                                 std::to_string(s.channel) + " is not advertised"));
    return;
  }
  if (c->subscriptions.count(s.id) != 0) {
    c->queue.PushText(StatusJson(StatusLevel::kError, "cannot subscribe: subscription id " +
                                 std::to_string(s.id) + " is already in use"));
    return;
  }
  if (c->by_channel.count(s.channel) != 0) {
    c->queue.PushText(StatusJson(StatusLevel::kError, "cannot subscribe: channel " +
                                 std::to_string(s.channel) + " is already subscribed"));
    return;
  }
  c->subscriptions[s.id] = s.channel;
  c->by_channel[s.channel] = s.id;
  const auto latched = latched_.find(s.channel);
  if (latched != latched_.end()) {
    c->queue.PushData(s.id, latched->second.log_time, latched->second.payload);
  }
}

void ClientRegistry::Unsubscribe(Client* c, SubscriptionId id) {
  const auto it = c->subscriptions.find(id);
  if (it == c->subscriptions.end()) {
    c->queue.PushText(StatusJson(StatusLevel::kWarning, "cannot unsubscribe: no subscription " +
                                 std::to_string(id)));
    return;
  }
  c->by_channel.erase(it->second);
  c->subscriptions.erase(it);
  c->queue.Forget(id);
}

ChannelId ClientRegistry::Advertise(ViewChannel channel) {
  std::lock_guard<std::mutex> lock(mu_);
  AssignChannelId(channels_, &channel);
  const std::string text = AdvertiseJson({channel});
  for (auto& [key, c] : clients_) c.queue.PushText(text);
  const ChannelId id = channel.id;
  channels_.emplace(id, std::move(channel));
  return id;
}

void ClientRegistry::Unadvertise(ChannelId id) {
  std::lock_guard<std::mutex> lock(mu_);
  if (channels_.erase(id) == 0) return;
  latched_.erase(id);
  const std::string text = UnadvertiseJson({id});
  for (auto& [key, c] : clients_) {
    const auto sub = c.by_channel.find(id);
    if (sub != c.by_channel.end()) {
      c.subscriptions.erase(sub->second);
      c.by_channel.erase(sub);
    }
    c.queue.PushText(text);
  }
}

std::vector<ViewChannel> ClientRegistry::channels() const {
  std::lock_guard<std::mutex> lock(mu_);
  std::vector<ViewChannel> list;
  for (const auto& [id, channel] : channels_) list.push_back(channel);
  return list;
}

void ClientRegistry::Publish(ChannelId channel, std::uint64_t log_time, Payload payload) {
  std::lock_guard<std::mutex> lock(mu_);
  const auto ch = channels_.find(channel);
  if (ch == channels_.end()) return;
  ++published_;
  for (auto& [key, c] : clients_) {
    const auto sub = c.by_channel.find(channel);
    if (sub != c.by_channel.end()) c.queue.PushData(sub->second, log_time, payload);
  }
  if (ch->second.latched) latched_[channel] = Latched{log_time, std::move(payload)};
}

void ClientRegistry::PublishTime(std::uint64_t time_ns) {
  std::lock_guard<std::mutex> lock(mu_);
  for (auto& [key, c] : clients_) c.queue.PushTime(time_ns);
}

std::vector<OutFrame> ClientRegistry::Take(ClientKey client, std::size_t max_bytes) {
  std::lock_guard<std::mutex> lock(mu_);
  std::vector<OutFrame> frames;
  const auto it = clients_.find(client);
  if (it == clients_.end()) return frames;
  std::size_t bytes = 0;
  OutFrame f;
  while (it->second.queue.Pop(&f)) {
    bytes += f.size();
    frames.push_back(std::move(f));
    if (bytes >= max_bytes) break;
  }
  return frames;
}

std::vector<ClientKey> ClientRegistry::Pending() const {
  std::lock_guard<std::mutex> lock(mu_);
  std::vector<ClientKey> keys;
  for (const auto& [key, c] : clients_) {
    if (!c.queue.empty()) keys.push_back(key);
  }
  return keys;
}

void ClientRegistry::CountSent(std::size_t frames, std::size_t bytes) {
  std::lock_guard<std::mutex> lock(mu_);
  sent_frames_ += frames;
  sent_bytes_ += bytes;
}

ServerStats ClientRegistry::stats() const {
  std::lock_guard<std::mutex> lock(mu_);
  ServerStats s;
  s.clients = clients_.size();
  s.messages_published = published_;
  s.frames_sent = sent_frames_;
  s.bytes_sent = sent_bytes_;
  s.frames_dropped = dropped_by_gone_;
  for (const auto& [key, c] : clients_) s.frames_dropped += c.queue.dropped();
  return s;
}

}  // namespace hexswarm::view
