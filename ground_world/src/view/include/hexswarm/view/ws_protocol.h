// The Foxglove WebSocket protocol (subprotocol foxglove.websocket.v1), the
// part a server that streams data needs: the JSON messages it sends
// (serverInfo, advertise, unadvertise, status), the binary frames (Message
// Data, Time) and the client's requests (subscribe, unsubscribe). Pure
// functions; integers in binary frames are little endian.
#ifndef HEXSWARM_VIEW_WS_PROTOCOL_H_
#define HEXSWARM_VIEW_WS_PROTOCOL_H_

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "hexswarm/view/view_channel.h"

namespace hexswarm::view {

inline constexpr char kSubprotocol[] = "foxglove.websocket.v1";

enum class BinaryOpcode : std::uint8_t { kMessageData = 0x01, kTime = 0x02 };
// Opcode, subscription id (u32), log time (u64).
inline constexpr std::size_t kMessageDataHeaderSize = 13;
inline constexpr std::size_t kTimeFrameSize = 9;

struct ServerInfo {
  std::string name;
  std::vector<std::string> capabilities;        // e.g. "time"
  std::vector<std::string> supported_encodings;  // of client publishing: none
  std::map<std::string, std::string> metadata;
  std::string session_id;
};
std::string ServerInfoJson(const ServerInfo& info);

std::string AdvertiseJson(const std::vector<ViewChannel>& channels);
std::string UnadvertiseJson(const std::vector<ChannelId>& ids);

enum class StatusLevel { kInfo = 0, kWarning = 1, kError = 2 };
std::string StatusJson(StatusLevel level, const std::string& message);

// Appends a Message Data frame to *out.
void AppendMessageData(SubscriptionId subscription, std::uint64_t log_time,
                       std::string_view payload, std::string* out);
std::string TimeFrame(std::uint64_t time_ns);

struct Subscription {
  SubscriptionId id = 0;
  ChannelId channel = 0;
};

// A text message of a client, parsed.
struct ClientRequest {
  enum class Kind { kSubscribe, kUnsubscribe, kUnsupported, kInvalid };
  Kind kind = Kind::kInvalid;
  std::string op;  // as sent ("" when there was none)
  std::vector<Subscription> subscriptions;         // kSubscribe
  std::vector<SubscriptionId> unsubscriptions;     // kUnsubscribe
  std::string error;  // kInvalid: what was wrong with it
};
ClientRequest ParseClientRequest(std::string_view text);

}  // namespace hexswarm::view

#endif  // HEXSWARM_VIEW_WS_PROTOCOL_H_
