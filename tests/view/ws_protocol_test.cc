#include "hexswarm/view/ws_protocol.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace hexswarm::view {
namespace {

using nlohmann::json;

std::uint64_t ReadLe(const std::string& s, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | static_cast<std::uint8_t>(s[at + i]);
  return v;
}

TEST(WsProtocol, MessageDataFrameIsOpcodeSubscriptionTimeThenPayload) {
  std::string frame;
  const std::string payload("a\0b", 3);
  AppendMessageData(0xA1B2C3D4u, 0x0102030405060708ull, payload, &frame);
  ASSERT_EQ(frame.size(), kMessageDataHeaderSize + 3);
  EXPECT_EQ(static_cast<std::uint8_t>(frame[0]), 0x01);
  EXPECT_EQ(ReadLe(frame, 1, 4), 0xA1B2C3D4u);
  EXPECT_EQ(static_cast<std::uint8_t>(frame[1]), 0xD4);  // little endian
  EXPECT_EQ(ReadLe(frame, 5, 8), 0x0102030405060708ull);
  EXPECT_EQ(frame.substr(13), payload);
}

TEST(WsProtocol, TimeFrame) {
  const std::string frame = TimeFrame(1'234'567'890'123ull);
  ASSERT_EQ(frame.size(), kTimeFrameSize);
  EXPECT_EQ(static_cast<std::uint8_t>(frame[0]), 0x02);
  EXPECT_EQ(ReadLe(frame, 1, 8), 1'234'567'890'123ull);
}

TEST(WsProtocol, AdvertiseCarriesEveryFieldOfEachChannel) {
  ViewChannel a{3, "/world/grid", "json", "foxglove.Grid", "{\"title\":1}", "jsonschema", true};
  ViewChannel b{9, "/dds/0/hexswarm_tick", "cdr", "hexswarm::msg::Tick", "module m {};", "omgidl"};
  const json j = json::parse(AdvertiseJson({a, b}));
  EXPECT_EQ(j["op"], "advertise");
  ASSERT_EQ(j["channels"].size(), 2u);
  EXPECT_EQ(j["channels"][0], (json{{"id", 3}, {"topic", "/world/grid"}, {"encoding", "json"},
                                    {"schemaName", "foxglove.Grid"}, {"schema", "{\"title\":1}"},
                                    {"schemaEncoding", "jsonschema"}}));
  EXPECT_EQ(j["channels"][1]["schemaEncoding"], "omgidl");
  EXPECT_EQ(j["channels"][1]["id"], 9);
  ViewChannel no_encoding{4, "/x", "json", "", "", ""};
  EXPECT_FALSE(json::parse(AdvertiseJson({no_encoding}))["channels"][0].contains("schemaEncoding"));
}

TEST(WsProtocol, ServerInfoUnadvertiseStatus) {
  const json info = json::parse(ServerInfoJson({"hexswarm", {"time"}, {}, {{"k", "v"}}, "42"}));
  EXPECT_EQ(info["op"], "serverInfo");
  EXPECT_EQ(info["name"], "hexswarm");
  EXPECT_EQ(info["capabilities"], json::array({"time"}));
  EXPECT_EQ(info["supportedEncodings"], json::array());
  EXPECT_EQ(info["metadata"]["k"], "v");
  EXPECT_EQ(info["sessionId"], "42");
  EXPECT_EQ(json::parse(UnadvertiseJson({1, 2})), (json{{"op", "unadvertise"}, {"channelIds", {1, 2}}}));
  const json status = json::parse(StatusJson(StatusLevel::kWarning, "slow"));
  EXPECT_EQ(status, (json{{"op", "status"}, {"level", 1}, {"message", "slow"}}));
}

TEST(WsProtocol, ParsesSubscribeAndUnsubscribe) {
  const ClientRequest s = ParseClientRequest(
      R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":3},{"id":4294967295,"channelId":5}]})");
  ASSERT_EQ(s.kind, ClientRequest::Kind::kSubscribe);
  ASSERT_EQ(s.subscriptions.size(), 2u);
  EXPECT_EQ(s.subscriptions[0].id, 0u);
  EXPECT_EQ(s.subscriptions[0].channel, 3u);
  EXPECT_EQ(s.subscriptions[1].id, 4294967295u);
  const ClientRequest u = ParseClientRequest(R"({"op":"unsubscribe","subscriptionIds":[7,8]})");
  ASSERT_EQ(u.kind, ClientRequest::Kind::kUnsubscribe);
  EXPECT_EQ(u.unsubscriptions, (std::vector<SubscriptionId>{7, 8}));
}

TEST(WsProtocol, RefusesMalformedRequestsSayingWhy) {
  const auto kind = [](const char* text) { return ParseClientRequest(text).kind; };
  using K = ClientRequest::Kind;
  EXPECT_EQ(kind("not json"), K::kInvalid);
  EXPECT_EQ(kind("[1]"), K::kInvalid);
  EXPECT_EQ(kind(R"({"no":"op"})"), K::kInvalid);
  EXPECT_EQ(kind(R"({"op":"subscribe"})"), K::kInvalid);
  EXPECT_EQ(kind(R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":1}]})"), K::kInvalid);
  EXPECT_EQ(kind(R"({"op":"subscribe","subscriptions":[{"id":4294967296,"channelId":1}]})"), K::kInvalid);
  EXPECT_EQ(kind(R"({"op":"subscribe","subscriptions":[{"id":1}]})"), K::kInvalid);
  EXPECT_EQ(kind(R"({"op":"unsubscribe","subscriptionIds":["a"]})"), K::kInvalid);
  EXPECT_EQ(kind(R"({"op":"getParameters","parameterNames":[]})"), K::kUnsupported);
  const ClientRequest r = ParseClientRequest(R"({"op":"subscribe","subscriptions":[{"id":1.5,"channelId":1}]})");
  EXPECT_EQ(r.op, "subscribe");
  EXPECT_NE(r.error.find("'id'"), std::string::npos) << r.error;
}

}  // namespace
}  // namespace hexswarm::view
