// Loss and recovery from probe records, on hand-made records.
#include "hexswarm/drill/probe_analysis.h"

#include <gtest/gtest.h>

#include "hexswarm/core/errors.h"

namespace hexswarm::drill {
namespace {

// A probe that sent one message every 100 ms from start to end, and received
// from `from` every message whose send time passes `heard`.
template <typename Heard>
ProbeIncarnation Probe(int id, std::int64_t start, std::int64_t end, int from, Heard heard) {
  ProbeIncarnation p;
  p.id = id;
  p.start_ms = start;
  p.end_ms = end;
  for (std::int64_t t = start; t < end; t += 100) p.sent_ms.push_back(t);
  for (std::int64_t t = 0; t < 20000; t += 100) {
    if (!heard(t)) continue;
    const auto seq = static_cast<std::uint32_t>(t / 100);
    p.receipts.push_back({"map_delta", from, seq, t, t + 5});
    p.receipts.push_back({"intent", from, seq, t, t + 5});
  }
  return p;
}

TEST(ProbeAnalysisTest, CountsWhatShouldHaveArrivedAfterTheWarmup) {
  // 0 hears all of 1; 1 misses 1's... 1 hears 0 except [3000, 5000).
  const auto p0 = Probe(0, 0, 10000, 1, [](std::int64_t t) { return t < 10000; });
  const auto p1 = Probe(1, 0, 10000, 0, [](std::int64_t t) { return t < 10000 && (t < 3000 || t >= 5000); });
  const auto loss = ComputeLoss({p0, p1}, 1000);
  // Each direction: sends at 1000..9900 = 90 messages per kind.
  EXPECT_EQ(loss.at("map_delta").expected, 180);
  EXPECT_EQ(loss.at("map_delta").lost(), 20);
  EXPECT_EQ(loss.at("intent").lost(), 20);
}

TEST(ProbeAnalysisTest, RecoveryIsTheSlowestPairAndMissingIsNotRecovered) {
  const auto p0 = Probe(0, 0, 10000, 1, [](std::int64_t t) { return t < 10000 && (t < 3000 || t >= 5400); });
  const auto p1 = Probe(1, 0, 10000, 0, [](std::int64_t t) { return t < 10000 && (t < 3000 || t >= 5100); });
  const auto recovery = RecoveryMs({p0, p1}, 5000);
  ASSERT_TRUE(recovery.has_value());
  EXPECT_EQ(*recovery, 405);  // 0 first hears 1's message sent at 5400, 5 ms later

  const auto never = Probe(0, 0, 10000, 1, [](std::int64_t t) { return t < 3000; });
  EXPECT_FALSE(RecoveryMs({never, p1}, 5000).has_value());
}

TEST(ProbeAnalysisTest, ParsesJsonLinesAndStopsAtACutLine) {
  const auto p = ParseProbeOutput(
      "{\"id\":2,\"dds\":\"fastdds\",\"first_sequence\":1000000,\"period_ms\":50,\"start_ms\":120}\n"
      "[\"s\",1000000,130]\n"
      "[\"r\",\"intent\",1,7,128,131]\n"
      "[\"s\",1000001,180]\n"
      "[\"r\",\"map_d");  // killed mid-line
  EXPECT_EQ(p.id, 2);
  EXPECT_EQ(p.first_sequence, 1000000u);
  EXPECT_EQ(p.sent_ms, (std::vector<std::int64_t>{130, 180}));
  ASSERT_EQ(p.receipts.size(), 1u);
  EXPECT_EQ(p.receipts[0].kind, "intent");
  EXPECT_EQ(p.end_ms, 180);
  EXPECT_THROW(ParseProbeOutput("[\"s\",1,2]\n"), Error);  // no header
}

}  // namespace
}  // namespace hexswarm::drill
