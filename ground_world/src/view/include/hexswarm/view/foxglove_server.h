// A Foxglove WebSocket server (subprotocol foxglove.websocket.v1) that also
// answers plain HTTP on the same port (the page and its JSON API).
//
// Threading: one network thread of its own runs every socket. Advertise,
// Unadvertise, Publish and PublishTime may be called from any thread; they
// only queue (ClientRegistry) and never wait for a client: a client that
// reads too slowly has its oldest frames dropped (counted in stats()). The
// HTTP handler runs on the network thread.
#ifndef HEXSWARM_VIEW_FOXGLOVE_SERVER_H_
#define HEXSWARM_VIEW_FOXGLOVE_SERVER_H_

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "hexswarm/view/client_registry.h"
#include "hexswarm/view/frame_queue.h"
#include "hexswarm/view/http_types.h"
#include "hexswarm/view/view_channel.h"

namespace hexswarm::view {

struct ServerOptions {
  std::string bind_address = "127.0.0.1";
  std::uint16_t port = 8765;  // 0: any free port (see port())
  std::string name = "hexswarm";
  std::map<std::string, std::string> metadata;  // in serverInfo
  QueueLimits queue;                            // per client
  // Bytes handed to one client's socket before waiting for it to drain.
  std::size_t socket_buffer = 1u << 20;
};

class FoxgloveServer {
 public:
  explicit FoxgloveServer(ServerOptions options, HttpHandler http = {});
  ~FoxgloveServer();  // Stop()
  FoxgloveServer(const FoxgloveServer&) = delete;
  FoxgloveServer& operator=(const FoxgloveServer&) = delete;

  // Listens and starts the network thread; throws ViewError when the
  // address cannot be bound (naming it and why).
  void Start();
  // Closes every connection and joins the network thread. Idempotent.
  void Stop();
  // The port listened on (the chosen one when options.port was 0).
  std::uint16_t port() const;

  ChannelId Advertise(ViewChannel channel);
  void Unadvertise(ChannelId id);
  void Publish(ChannelId channel, std::uint64_t log_time, Payload payload);
  // A Time frame to every client (capability "time").
  void PublishTime(std::uint64_t time_ns);
  ServerStats stats() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hexswarm::view

#endif  // HEXSWARM_VIEW_FOXGLOVE_SERVER_H_
