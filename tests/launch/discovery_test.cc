// --discovery: parsing, template rendering, and the vendor files it renders.
#include "hexswarm/node/discovery.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "hexswarm/core/errors.h"

namespace hexswarm {
namespace {

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// XML forbids "--" inside a comment; a vendor may or may not mind.
bool CommentsAreWellFormed(const std::string& xml) {
  for (std::size_t at = xml.find("<!--"); at != std::string::npos; at = xml.find("<!--", at + 4)) {
    const std::size_t end = xml.find("-->", at + 4);
    if (end == std::string::npos) return false;
    if (xml.substr(at + 4, end - at - 4).find("--") != std::string::npos) return false;
  }
  return true;
}

TEST(DiscoveryTest, ParsesEachRange) {
  EXPECT_EQ(ParseDiscovery("localhost").range, DiscoveryRange::kLocalhost);
  EXPECT_EQ(ParseDiscovery("").range, DiscoveryRange::kLocalhost);
  EXPECT_EQ(ParseDiscovery("subnet").range, DiscoveryRange::kSubnet);
  const Discovery d = ParseDiscovery("peers:10.0.0.2,drone-7.lab");
  EXPECT_EQ(d.range, DiscoveryRange::kPeers);
  EXPECT_EQ(d.peers, (std::vector<std::string>{"10.0.0.2", "drone-7.lab"}));
  EXPECT_EQ(DiscoveryText(d), "peers:10.0.0.2,drone-7.lab");
  EXPECT_EQ(DiscoveryText(ParseDiscovery("subnet")), "subnet");
}

TEST(DiscoveryTest, RefusesBadValuesNamingTheFlag) {
  for (const std::string bad : {"lan", "peers:", "peers:a,,b", "peers:a b", "Subnet"}) {
    try {
      ParseDiscovery(bad);
      FAIL() << bad << " accepted";
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("discovery"), std::string::npos) << what;
      EXPECT_NE(what.find(bad), std::string::npos) << what;
    }
  }
}

TEST(DiscoveryTest, RendersEveryPlaceholderAndOnePeerLinePerPeer) {
  DiscoveryValues v;
  v.host = "m1";
  v.address = "10.1.0.5";
  v.peers = {"10.1.0.5", "10.1.0.6"};
  v.participants_per_host = 8;
  v.max_participant_index = 15;
  const std::string out = RenderDiscoveryTemplate(
      "<!-- @HOST@ -->\n<If a=\"@ADDRESS@\"/>\n  <Peer address=\"@PEER@\"/>\n"
      "<R>@PARTICIPANTS_PER_HOST@</R><M>@MAX_PARTICIPANT_INDEX@</M>\n",
      v);
  EXPECT_EQ(out,
            "<!-- m1 -->\n<If a=\"10.1.0.5\"/>\n  <Peer address=\"10.1.0.5\"/>\n"
            "  <Peer address=\"10.1.0.6\"/>\n<R>8</R><M>15</M>\n");
  EXPECT_THROW(RenderDiscoveryTemplate("<x>@PORT@</x>\n", v), ConfigError);
  EXPECT_NO_THROW(RenderDiscoveryTemplate("mail me@example.org\n", v));
}

TEST(DiscoveryTest, LocalhostIsTheQosDirsOwnFiles) {
  const auto files = DiscoveryVendorFiles(HEXSWARM_TEST_QOS_DIR, ParseDiscovery("localhost"));
  ASSERT_FALSE(files.empty());
  for (const auto& [vendor, path] : files) {
    EXPECT_EQ(path.rfind(HEXSWARM_TEST_QOS_DIR, 0), 0u) << vendor << ": " << path;
  }
}

TEST(DiscoveryTest, PeersRenderTheTemplatesWithThisMachineAndThePeers) {
  const Discovery d = ParseDiscovery("peers:127.0.0.1,localhost");
  const DiscoveryValues v = DiscoveryValuesFor(d);
  EXPECT_EQ(v.address, "127.0.0.1");
  EXPECT_EQ(v.peers, std::vector<std::string>{"127.0.0.1"});  // resolved, once
  const auto files = DiscoveryVendorFiles(HEXSWARM_TEST_QOS_DIR, d);
  ASSERT_EQ(files.count("cyclonedds"), 1u);
  ASSERT_EQ(files.count("fastdds"), 1u);
  const std::string cyclone = Read(files.at("cyclonedds"));
  EXPECT_NE(cyclone.find("<Peer address=\"127.0.0.1\"/>"), std::string::npos) << cyclone;
  EXPECT_NE(cyclone.find("<NetworkInterface address=\"127.0.0.1\"/>"), std::string::npos);
  EXPECT_EQ(cyclone.find('@'), std::string::npos) << cyclone;
  EXPECT_TRUE(CommentsAreWellFormed(cyclone)) << cyclone;
  const std::string fast = Read(files.at("fastdds"));
  EXPECT_NE(fast.find("<address>127.0.0.1</address>"), std::string::npos) << fast;
  EXPECT_NE(fast.find("hexswarm_participant"), std::string::npos);
  EXPECT_TRUE(CommentsAreWellFormed(fast)) << fast;
  // Equal configurations share one rendered file.
  EXPECT_EQ(DiscoveryVendorFiles(HEXSWARM_TEST_QOS_DIR, d), files);
}

TEST(DiscoveryTest, AnUnresolvableHostIsRefusedByName) {
  try {
    DiscoveryValuesFor(ParseDiscovery("peers:no-such-host.invalid"));
    FAIL() << "resolved";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-host.invalid"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hexswarm
