#include "hexswarm/view/ws_protocol.h"

#include <limits>

#include <nlohmann/json.hpp>

namespace hexswarm::view {
namespace {

using nlohmann::json;

void AppendLittleEndian(std::uint64_t value, int bytes, std::string* out) {
  for (int i = 0; i < bytes; ++i) out->push_back(static_cast<char>((value >> (8 * i)) & 0xFF));
}

// An unsigned 32-bit id field of `item`, or a description of what is wrong.
bool ReadId(const json& item, const char* key, std::uint32_t* id, std::string* error) {
  const auto it = item.find(key);
  if (it == item.end() || !it->is_number_integer() ||
      it->get<std::int64_t>() < 0 ||
      it->get<std::int64_t>() > std::numeric_limits<std::uint32_t>::max()) {
    *error = std::string("'") + key + "' must be an unsigned 32-bit integer";
    return false;
  }
  *id = it->get<std::uint32_t>();
  return true;
}

ClientRequest Invalid(std::string op, std::string error) {
  ClientRequest r;
  r.kind = ClientRequest::Kind::kInvalid;
  r.op = std::move(op);
  r.error = std::move(error);
  return r;
}

ClientRequest ParseSubscribe(const json& j) {
  ClientRequest r;
  r.kind = ClientRequest::Kind::kSubscribe;
  r.op = "subscribe";
  const auto list = j.find("subscriptions");
  if (list == j.end() || !list->is_array()) return Invalid(r.op, "'subscriptions' must be an array");
  for (const json& item : *list) {
    Subscription s;
    std::string error;
    if (!item.is_object()) return Invalid(r.op, "a subscription must be an object");
    if (!ReadId(item, "id", &s.id, &error) || !ReadId(item, "channelId", &s.channel, &error)) {
      return Invalid(r.op, error);
    }
    r.subscriptions.push_back(s);
  }
  return r;
}

ClientRequest ParseUnsubscribe(const json& j) {
  ClientRequest r;
  r.kind = ClientRequest::Kind::kUnsubscribe;
  r.op = "unsubscribe";
  const auto list = j.find("subscriptionIds");
  if (list == j.end() || !list->is_array()) {
    return Invalid(r.op, "'subscriptionIds' must be an array");
  }
  for (const json& item : *list) {
    std::uint32_t id = 0;
    std::string error;
    if (!ReadId(json{{"id", item}}, "id", &id, &error)) return Invalid(r.op, error);
    r.unsubscriptions.push_back(id);
  }
  return r;
}

}  // namespace

std::string ServerInfoJson(const ServerInfo& info) {
  json j = {{"op", "serverInfo"},
            {"name", info.name},
            {"capabilities", info.capabilities},
            {"supportedEncodings", info.supported_encodings},
            {"metadata", info.metadata}};
  if (!info.session_id.empty()) j["sessionId"] = info.session_id;
  return j.dump();
}

std::string AdvertiseJson(const std::vector<ViewChannel>& channels) {
  json list = json::array();
  for (const ViewChannel& c : channels) {
    json item = {{"id", c.id},
                 {"topic", c.topic},
                 {"encoding", c.encoding},
                 {"schemaName", c.schema_name},
                 {"schema", c.schema}};
    if (!c.schema_encoding.empty()) item["schemaEncoding"] = c.schema_encoding;
    list.push_back(std::move(item));
  }
  return json{{"op", "advertise"}, {"channels", std::move(list)}}.dump(
      -1, ' ', false, json::error_handler_t::replace);
}

std::string UnadvertiseJson(const std::vector<ChannelId>& ids) {
  return json{{"op", "unadvertise"}, {"channelIds", ids}}.dump();
}

std::string StatusJson(StatusLevel level, const std::string& message) {
  return json{{"op", "status"}, {"level", static_cast<int>(level)}, {"message", message}}.dump(
      -1, ' ', false, json::error_handler_t::replace);
}

void AppendMessageData(SubscriptionId subscription, std::uint64_t log_time,
                       std::string_view payload, std::string* out) {
  out->reserve(out->size() + kMessageDataHeaderSize + payload.size());
  out->push_back(static_cast<char>(BinaryOpcode::kMessageData));
  AppendLittleEndian(subscription, 4, out);
  AppendLittleEndian(log_time, 8, out);
  out->append(payload);
}

std::string TimeFrame(std::uint64_t time_ns) {
  std::string out;
  out.push_back(static_cast<char>(BinaryOpcode::kTime));
  AppendLittleEndian(time_ns, 8, &out);
  return out;
}

ClientRequest ParseClientRequest(std::string_view text) {
  const json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return Invalid("", "not JSON");
  if (!j.is_object()) return Invalid("", "not a JSON object");
  const auto op = j.find("op");
  if (op == j.end() || !op->is_string()) return Invalid("", "no string field 'op'");
  const std::string name = op->get<std::string>();
  if (name == "subscribe") return ParseSubscribe(j);
  if (name == "unsubscribe") return ParseUnsubscribe(j);
  ClientRequest r;
  r.kind = ClientRequest::Kind::kUnsupported;
  r.op = name;
  return r;
}

}  // namespace hexswarm::view
