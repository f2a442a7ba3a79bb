#include "hexswarm/view/client_registry.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace hexswarm::view {
namespace {

using nlohmann::json;

ViewChannel Channel(const char* topic, bool latched = false) {
  ViewChannel c;
  c.topic = topic;
  c.encoding = "json";
  c.schema_name = "S";
  c.latched = latched;
  return c;
}

// The frames queued for a client: text as parsed JSON ops, data as "sub@time".
std::vector<std::string> Drain(ClientRegistry* r, ClientKey c) {
  std::vector<std::string> out;
  for (const OutFrame& f : r->Take(c, SIZE_MAX)) {
    if (f.kind == OutFrame::Kind::kText) {
      const json j = json::parse(*f.payload);
      out.push_back(j["op"].get<std::string>() +
                    (j.contains("message") ? ":" + j["message"].get<std::string>() : ""));
    } else if (f.kind == OutFrame::Kind::kTime) {
      out.push_back("time@" + std::to_string(f.time));
    } else {
      out.push_back(std::to_string(f.subscription) + "@" + std::to_string(f.time) + "=" + *f.payload);
    }
  }
  return out;
}

TEST(ClientRegistry, NewClientGetsServerInfoThenEveryChannel) {
  ClientRegistry r({"hexswarm", {"time"}, {}, {}, ""}, {});
  EXPECT_EQ(r.Advertise(Channel("/a")), 1u);
  EXPECT_EQ(r.Advertise(Channel("/b")), 2u);
  const ClientKey c = r.Connect();
  const std::vector<OutFrame> frames = r.Take(c, SIZE_MAX);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(json::parse(*frames[0].payload)["op"], "serverInfo");
  const json adv = json::parse(*frames[1].payload);
  ASSERT_EQ(adv["channels"].size(), 2u);
  EXPECT_EQ(adv["channels"][1]["topic"], "/b");
  // A channel advertised later reaches connected clients.
  EXPECT_EQ(r.Advertise(Channel("/c")), 3u);
  EXPECT_EQ(Drain(&r, c), (std::vector<std::string>{"advertise"}));
  EXPECT_THROW(r.Advertise(ViewChannel{2, "/again", "json", "", "", ""}), ViewError);
}

TEST(ClientRegistry, OnlySubscribersGetMessagesUnderTheirSubscriptionId) {
  ClientRegistry r({}, {});
  const ChannelId a = r.Advertise(Channel("/a"));
  const ChannelId b = r.Advertise(Channel("/b"));
  const ClientKey c1 = r.Connect(), c2 = r.Connect();
  Drain(&r, c1);
  Drain(&r, c2);
  r.HandleText(c1, R"({"op":"subscribe","subscriptions":[{"id":7,"channelId":)" + std::to_string(a) + "}]}");
  r.HandleText(c2, R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":)" + std::to_string(b) + "}]}");
  r.Publish(a, 100, MakePayload("A"));
  r.Publish(b, 100, MakePayload("B"));
  r.PublishTime(200);
  EXPECT_EQ(Drain(&r, c1), (std::vector<std::string>{"7@100=A", "time@200"}));
  EXPECT_EQ(Drain(&r, c2), (std::vector<std::string>{"0@100=B", "time@200"}));
  r.HandleText(c1, R"({"op":"unsubscribe","subscriptionIds":[7]})");
  r.Publish(a, 300, MakePayload("A2"));
  EXPECT_TRUE(Drain(&r, c1).empty());
  EXPECT_EQ(r.stats().messages_published, 3u);
}

TEST(ClientRegistry, RefusesBadSubscriptionsWithStatus) {
  ClientRegistry r({}, {});
  const ChannelId a = r.Advertise(Channel("/a"));
  const ClientKey c = r.Connect();
  Drain(&r, c);
  const std::string sub = R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":)" + std::to_string(a) + "}]}";
  r.HandleText(c, sub);
  r.HandleText(c, sub);  // the same id again
  r.HandleText(c, R"({"op":"subscribe","subscriptions":[{"id":2,"channelId":)" + std::to_string(a) + "}]}");
  r.HandleText(c, R"({"op":"subscribe","subscriptions":[{"id":3,"channelId":99}]})");
  r.HandleText(c, R"({"op":"unsubscribe","subscriptionIds":[42]})");
  r.HandleText(c, R"({"op":"setParameters","parameters":[]})");
  r.HandleText(c, "garbage");
  r.HandleBinary(c);
  const std::vector<std::string> got = Drain(&r, c);
  ASSERT_EQ(got.size(), 7u);
  EXPECT_NE(got[0].find("subscription id 1 is already in use"), std::string::npos) << got[0];
  EXPECT_NE(got[1].find("channel 1 is already subscribed"), std::string::npos) << got[1];
  EXPECT_NE(got[2].find("channel 99 is not advertised"), std::string::npos) << got[2];
  EXPECT_NE(got[3].find("no subscription 42"), std::string::npos) << got[3];
  EXPECT_NE(got[4].find("'setParameters' is not supported"), std::string::npos) << got[4];
  EXPECT_NE(got[5].find("not JSON"), std::string::npos) << got[5];
  EXPECT_NE(got[6].find("binary messages are not accepted"), std::string::npos) << got[6];
}

TEST(ClientRegistry, LatchedChannelGivesItsLastMessageOnSubscribe) {
  ClientRegistry r({}, {});
  const ChannelId grid = r.Advertise(Channel("/world/grid", true));
  const ChannelId dds = r.Advertise(Channel("/dds/0/x", false));
  r.Publish(grid, 10, MakePayload("g1"));
  r.Publish(grid, 20, MakePayload("g2"));
  r.Publish(dds, 20, MakePayload("d"));
  const ClientKey c = r.Connect();
  Drain(&r, c);
  r.HandleText(c, R"({"op":"subscribe","subscriptions":[{"id":5,"channelId":)" + std::to_string(grid) +
                      R"(},{"id":6,"channelId":)" + std::to_string(dds) + "}]}");
  EXPECT_EQ(Drain(&r, c), (std::vector<std::string>{"5@20=g2"}));
}

TEST(ClientRegistry, UnadvertiseEndsSubscriptionsAndTellsClients) {
  ClientRegistry r({}, {});
  const ChannelId a = r.Advertise(Channel("/a", true));
  const ClientKey c = r.Connect();
  Drain(&r, c);
  r.HandleText(c, R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":)" + std::to_string(a) + "}]}");
  r.Unadvertise(a);
  r.Publish(a, 5, MakePayload("late"));
  EXPECT_EQ(Drain(&r, c), (std::vector<std::string>{"unadvertise"}));
  EXPECT_TRUE(r.channels().empty());
}

TEST(ClientRegistry, SlowClientDropsAndIsCountedEvenAfterItLeaves) {
  ClientRegistry r({}, {4, 1 << 20});
  const ChannelId a = r.Advertise(Channel("/a"));
  const ClientKey slow = r.Connect(), fast = r.Connect();
  for (ClientKey c : {slow, fast}) {
    Drain(&r, c);
    r.HandleText(c, R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":)" + std::to_string(a) + "}]}");
  }
  for (int i = 0; i < 10; ++i) {
    r.Publish(a, i, MakePayload("m"));
    Drain(&r, fast);
  }
  EXPECT_EQ(r.stats().frames_dropped, 6u);
  EXPECT_EQ(r.Pending(), (std::vector<ClientKey>{slow}));
  // The four newest remain for the slow client; Take honours its byte budget.
  EXPECT_EQ(r.Take(slow, 1).size(), 1u);
  r.Disconnect(slow);
  EXPECT_EQ(r.stats().frames_dropped, 6u);
  EXPECT_EQ(r.stats().clients, 1u);
}

}  // namespace
}  // namespace hexswarm::view
