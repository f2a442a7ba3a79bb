// The server on a loopback port: the page and its API over HTTP, the
// WebSocket handshake, a replay streamed to a client, a client that stops
// reading (frames dropped and counted, the publisher never held up), and a
// stop with clients connected.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <thread>

#include "hexswarm/view/live_feed.h"
#include "hexswarm/view/replay_source.h"
#include "hexswarm/view/serve_view.h"
#include "hexswarm/view/ws_protocol.h"
#include "raw_ws_client.h"
#include "synthetic_run.h"

namespace hexswarm::view {
namespace {

using nlohmann::json;
using view_test::RawWsClient;

ViewOptions AnyPort() {
  ViewOptions o;
  o.server.port = 0;
  return o;
}

std::string Subscribe(SubscriptionId id, ChannelId channel) {
  return json{{"op", "subscribe"}, {"subscriptions", {{{"id", id}, {"channelId", channel}}}}}.dump();
}

// Reads frames until one satisfies `want` (or 5 s pass).
std::optional<view_test::WsFrame> ReadUntil(RawWsClient* c, const std::function<bool(const view_test::WsFrame&)>& want) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (std::chrono::steady_clock::now() < deadline) {
    std::optional<view_test::WsFrame> f = c->Read(200);
    if (f && want(*f)) return f;
  }
  return std::nullopt;
}

class ReplayServerTest : public ::testing::Test {
 protected:
  view_test::SyntheticRun run_ = view_test::Sized(5, 16, 12, 40);
  view_test::TempRecording recording_{run_, "server"};
  const std::string& path_ = recording_.path();
};

TEST_F(ReplayServerTest, ServesPageApiAndRefusesOtherSubprotocols) {
  ReplaySource source(path_, ReplayOptions{1.0, false, true});
  ViewService view(AnyPort(), source);
  ASSERT_NE(view.port(), 0);
  EXPECT_EQ(view.Url(), "http://127.0.0.1:" + std::to_string(view.port()) + "/");
  const view_test::HttpReply page = view_test::HttpRequestTo(view.port(), "GET", "/");
  EXPECT_EQ(page.status, 200);
  EXPECT_NE(page.headers.find("text/html"), std::string::npos) << page.headers;
  EXPECT_NE(page.body.find("<canvas"), std::string::npos);
  const json info = json::parse(view_test::HttpRequestTo(view.port(), "GET", "/api/info").body);
  EXPECT_EQ(info["last_step"], run_.steps - 1);
  const view_test::HttpReply seek =
      view_test::HttpRequestTo(view.port(), "POST", "/api/control?step=12", "X-Hexswarm-View: 1\r\n");
  EXPECT_EQ(seek.status, 200) << seek.body;
  EXPECT_EQ(json::parse(seek.body)["step"], 12);
  EXPECT_EQ(view_test::HttpRequestTo(view.port(), "POST", "/api/control?step=12").status, 403);
  RawWsClient plain(view.port(), "");
  EXPECT_EQ(plain.handshake_status(), 400);
  RawWsClient foxglove(view.port(), std::string("other, ") + kSubprotocol);
  EXPECT_EQ(foxglove.handshake_status(), 101);
  EXPECT_NE(foxglove.handshake_headers().find(kSubprotocol), std::string::npos);
}

TEST_F(ReplayServerTest, StreamsTheReplayToASubscriberInLogTimeOrder) {
  ReplaySource source(path_, ReplayOptions{50.0, false, true});
  ViewService view(AnyPort(), source);
  RawWsClient c(view.port(), kSubprotocol);
  const auto info = c.Read(2000);
  ASSERT_TRUE(info);
  EXPECT_EQ(json::parse(info->payload)["op"], "serverInfo");
  const auto adv = c.Read(2000);
  ASSERT_TRUE(adv);
  const json channels = json::parse(adv->payload)["channels"];
  ASSERT_EQ(channels.size(), source.channels().size());
  ChannelId metrics = 0;
  for (const json& ch : channels) if (ch["topic"] == "/world/metrics") metrics = ch["id"];
  c.SendText(Subscribe(9, metrics));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the subscription before play
  view_test::HttpRequestTo(view.port(), "POST", "/api/control?play=1", "X-Hexswarm-View: 1\r\n");
  int expected_step = 0;
  std::uint64_t last_time = 0;
  while (expected_step < run_.steps) {
    const auto f = ReadUntil(&c, [](const view_test::WsFrame& w) { return w.opcode == 2 && w.payload[0] == 1; });
    ASSERT_TRUE(f) << "no metrics for step " << expected_step;
    std::uint32_t sub = 0;
    std::uint64_t t = 0;
    for (int i = 3; i >= 0; --i) sub = (sub << 8) | static_cast<std::uint8_t>(f->payload[1 + i]);
    for (int i = 7; i >= 0; --i) t = (t << 8) | static_cast<std::uint8_t>(f->payload[5 + i]);
    EXPECT_EQ(sub, 9u);
    const json m = json::parse(f->payload.substr(kMessageDataHeaderSize));
    if (m["step"] == 0 && expected_step > 0) continue;  // the latched frame before play
    EXPECT_EQ(m["step"], expected_step);
    EXPECT_GE(t, last_time);
    last_time = t;
    ++expected_step;
  }
  EXPECT_EQ(view.stats().frames_dropped, 0u);
}

// The metrics steps a subscriber receives until `count` arrived.
std::vector<int> MetricsSteps(RawWsClient* c, ChannelId metrics, std::size_t count) {
  c->SendText(Subscribe(3, metrics));
  std::vector<int> steps;
  while (steps.size() < count) {
    const auto f = ReadUntil(c, [](const view_test::WsFrame& w) { return w.opcode == 2 && w.payload[0] == 1; });
    if (!f) break;
    steps.push_back(json::parse(f->payload.substr(kMessageDataHeaderSize))["step"].get<int>());
  }
  return steps;
}

ChannelId MetricsChannel(const ReplaySource& source) {
  for (const ViewChannel& c : source.channels()) {
    if (c.topic == "/world/metrics") return c.id;
  }
  return 0;
}

TEST_F(ReplayServerTest, LoopsBackToTheFirstStep) {
  ReplaySource source(path_, ReplayOptions{200.0, true, false});
  ViewService view(AnyPort(), source);
  RawWsClient c(view.port(), kSubprotocol);
  c.Read(2000);
  c.Read(2000);
  const std::vector<int> steps = MetricsSteps(&c, MetricsChannel(source), 3 * std::size_t(run_.steps));
  ASSERT_EQ(steps.size(), 3 * std::size_t(run_.steps));
  int wraps = 0;
  for (std::size_t i = 1; i < steps.size(); ++i) {
    if (steps[i] == steps[i - 1] + 1) continue;
    EXPECT_EQ(steps[i - 1], run_.steps - 1) << "a jump from " << steps[i - 1] << " to " << steps[i];
    EXPECT_EQ(steps[i], 0);
    ++wraps;
  }
  EXPECT_GE(wraps, 1);
}

TEST_F(ReplayServerTest, StopsOnTheLastStepWithoutLoop) {
  ReplaySource source(path_, ReplayOptions{200.0, false, false});
  ViewService view(AnyPort(), source);
  json info;
  for (int i = 0; i < 100; ++i) {
    info = json::parse(view_test::HttpRequestTo(view.port(), "GET", "/api/info").body);
    if (!info["playing"].get<bool>()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_FALSE(info["playing"].get<bool>());
  EXPECT_TRUE(info["at_end"].get<bool>());
  EXPECT_EQ(info["step"], run_.steps - 1);
  // Play at the end starts again from the first step.
  info = json::parse(view_test::HttpRequestTo(view.port(), "POST", "/api/control?play=1&rate=0.01",
                                              "X-Hexswarm-View: 1\r\n").body);
  EXPECT_EQ(info["step"], 0);
  EXPECT_TRUE(info["playing"].get<bool>());
}

TEST(LiveServer, AClientThatStopsReadingDropsFramesAndNeverHoldsUpThePublisher) {
  LiveFeed feed;
  const WorldChannels world = AddWorldChannels(&feed);
  ViewOptions options = AnyPort();
  options.server.queue = QueueLimits{64, 4u << 20};
  ViewService view(options, feed);
  RawWsClient stalled(view.port(), kSubprotocol);
  stalled.SetReceiveBuffer(4096);
  RawWsClient reader(view.port(), kSubprotocol);
  for (RawWsClient* c : {&stalled, &reader}) {
    ASSERT_TRUE(c->Read(2000));  // serverInfo
    ASSERT_TRUE(c->Read(2000));  // advertise
    c->SendText(Subscribe(1, world.grid));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const std::string big(100000, 'g');
  const int kMessages = 2000;  // 200 MB for each client
  for (int i = 0; i < kMessages; ++i) {
    feed.Publish(world.grid, std::uint64_t(i), "{\"n\":" + std::to_string(i) + ",\"pad\":\"" + big + "\"}");
    if (i % 50 == 0) while (reader.Read(0)) {}
  }
  // The reader gets the last message; the stalled client lost frames.
  const auto last = ReadUntil(&reader, [&](const view_test::WsFrame& f) {
    return f.opcode == 2 && f.payload.find("\"n\":" + std::to_string(kMessages - 1) + ",") != std::string::npos;
  });
  EXPECT_TRUE(last);
  const ServerStats s = view.stats();
  EXPECT_EQ(s.clients, 2u);
  EXPECT_EQ(s.messages_published, std::uint64_t(kMessages));
  EXPECT_GT(s.frames_dropped, 0u);
  view.Stop();  // with the stalled client still connected
  EXPECT_EQ(view.stats().clients, 0u);
}

TEST(LiveServer, LateClientGetsTheLatestStateAndFrameApi) {
  LiveFeed feed;
  const WorldChannels world = AddWorldChannels(&feed);
  feed.Publish(world.metrics, 100, R"({"step":3,"coverage_percent":12.5})");
  feed.Publish(world.grid, 100, R"({"g":3})");
  ViewService view(AnyPort(), feed);
  feed.Publish(world.metrics, 200, R"({"step":4,"coverage_percent":13.5})");
  const json frame = json::parse(view_test::HttpRequestTo(view.port(), "GET", "/api/frame").body);
  EXPECT_EQ(frame["step"], 4);
  EXPECT_EQ(frame["grid"], (json{{"g", 3}}));
  EXPECT_EQ(frame["curve"], (json{{3, 12.5}, {4, 13.5}}));
  EXPECT_EQ(view_test::HttpRequestTo(view.port(), "POST", "/api/control?step=1", "X-Hexswarm-View: 1\r\n").status, 400);
  RawWsClient c(view.port(), kSubprotocol);
  c.Read(2000);
  c.Read(2000);
  c.SendText(Subscribe(2, world.grid));
  const auto latched = ReadUntil(&c, [](const view_test::WsFrame& f) { return f.opcode == 2 && f.payload[0] == 1; });
  ASSERT_TRUE(latched);
  EXPECT_EQ(latched->payload.substr(kMessageDataHeaderSize), R"({"g":3})");
}

TEST(LiveServer, PortInUseIsAClearError) {
  LiveFeed a, b;
  ViewService first(AnyPort(), a);
  ViewOptions same;
  same.server.port = first.port();
  try {
    ViewService second(same, b);
    ADD_FAILURE() << "a second server listened on the same port";
  } catch (const ViewError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot listen on 127.0.0.1:" + std::to_string(first.port())),
              std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hexswarm::view
