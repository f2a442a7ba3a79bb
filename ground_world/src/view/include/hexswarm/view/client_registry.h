// The protocol state of a Foxglove WebSocket server without its sockets:
// the advertised channels, each client's subscriptions and its bounded
// frame queue. The network layer hands it what clients send and takes the
// frames to write; a publisher thread calls Publish. Thread-safe: one mutex,
// held only to copy a few pointers into queues, never during I/O.
#ifndef HEXSWARM_VIEW_CLIENT_REGISTRY_H_
#define HEXSWARM_VIEW_CLIENT_REGISTRY_H_

#include <cstddef>
#include <cstdint>
#include <map>
#include <mutex>
#include <string_view>
#include <vector>

#include "hexswarm/view/frame_queue.h"
#include "hexswarm/view/view_channel.h"
#include "hexswarm/view/ws_protocol.h"

namespace hexswarm::view {

using ClientKey = std::uint64_t;

struct ServerStats {
  std::size_t clients = 0;
  std::uint64_t messages_published = 0;  // Publish calls
  std::uint64_t frames_sent = 0;         // written to sockets, every client
  std::uint64_t bytes_sent = 0;
  std::uint64_t frames_dropped = 0;      // every client, also those gone
};

class ClientRegistry {
 public:
  ClientRegistry(ServerInfo info, QueueLimits limits);

  // A new client: its queue starts with serverInfo and the advertised channels.
  ClientKey Connect();
  void Disconnect(ClientKey client);
  // A text message of a client: subscribe, unsubscribe; anything else gets
  // a status message back.
  void HandleText(ClientKey client, std::string_view text);
  // A binary message of a client (client publishing is not offered).
  void HandleBinary(ClientKey client);

  // Returns the channel's id (channel.id, or the next free id when 0);
  // throws ViewError when the id is taken.
  ChannelId Advertise(ViewChannel channel);
  void Unadvertise(ChannelId id);
  std::vector<ViewChannel> channels() const;

  // Queues the message for each client subscribed to `channel`.
  void Publish(ChannelId channel, std::uint64_t log_time, Payload payload);
  void PublishTime(std::uint64_t time_ns);

  // Frames ready for `client`, oldest first: at least one when any is
  // queued, more while they stay within `max_bytes`.
  std::vector<OutFrame> Take(ClientKey client, std::size_t max_bytes);
  // Clients with queued frames.
  std::vector<ClientKey> Pending() const;
  void CountSent(std::size_t frames, std::size_t bytes);
  ServerStats stats() const;

 private:
  struct Client {
    explicit Client(QueueLimits limits) : queue(limits) {}
    FrameQueue queue;
    std::map<SubscriptionId, ChannelId> subscriptions;
    std::map<ChannelId, SubscriptionId> by_channel;
  };
  struct Latched {
    std::uint64_t log_time = 0;
    Payload payload;
  };
  void Subscribe(Client* client, const Subscription& s);
  void Unsubscribe(Client* client, SubscriptionId id);

  mutable std::mutex mu_;
  ServerInfo info_;
  QueueLimits limits_;
  ClientKey next_client_ = 1;
  std::map<ClientKey, Client> clients_;
  std::map<ChannelId, ViewChannel> channels_;
  std::map<ChannelId, Latched> latched_;
  std::uint64_t published_ = 0;
  std::uint64_t sent_frames_ = 0;
  std::uint64_t sent_bytes_ = 0;
  std::uint64_t dropped_by_gone_ = 0;
};

}  // namespace hexswarm::view

#endif  // HEXSWARM_VIEW_CLIENT_REGISTRY_H_
