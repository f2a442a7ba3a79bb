// What a live view serves: channels (a topic with its message encoding and
// schema, as the Foxglove WebSocket protocol advertises them) and message
// payloads shared, without copies, between every client that receives them.
#ifndef HEXSWARM_VIEW_VIEW_CHANNEL_H_
#define HEXSWARM_VIEW_VIEW_CHANNEL_H_

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "hexswarm/core/errors.h"

namespace hexswarm::view {

using ChannelId = std::uint32_t;
using SubscriptionId = std::uint32_t;

// The bytes of one message, shared by every queue that holds it.
using Payload = std::shared_ptr<const std::string>;
inline Payload MakePayload(std::string bytes) {
  return std::make_shared<const std::string>(std::move(bytes));
}
inline Payload MakePayload(const void* data, std::size_t size) {
  return MakePayload(std::string(static_cast<const char*>(data), size));
}

struct ViewChannel {
  ChannelId id = 0;             // 0 when advertised: the server picks one
  std::string topic;            // "/world/grid", "/dds/0/hexswarm_tick", ...
  std::string encoding;         // message encoding: "json", "cdr"
  std::string schema_name;      // "foxglove.Grid", "hexswarm::msg::Tick"
  std::string schema;           // the schema's text (JSON schema, IDL)
  std::string schema_encoding;  // "jsonschema", "omgidl"
  // A client that subscribes gets the channel's last message at once (the
  // world state of a paused replay, or of a live run between two steps).
  bool latched = false;
};

// A view that cannot start or a request it refuses (a port in use, a step
// out of range, ...): says what and why.
class ViewError : public Error {
 public:
  using Error::Error;
};

}  // namespace hexswarm::view

#endif  // HEXSWARM_VIEW_VIEW_CHANNEL_H_
