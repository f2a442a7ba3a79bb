#include "hexswarm/view/frame_queue.h"

#include <gtest/gtest.h>

namespace hexswarm::view {
namespace {

Payload Bytes(std::size_t n, char c = 'x') { return MakePayload(std::string(n, c)); }

std::vector<std::uint64_t> DataTimes(FrameQueue* q) {
  std::vector<std::uint64_t> times;
  OutFrame f;
  while (q->Pop(&f)) {
    if (f.kind == OutFrame::Kind::kData) times.push_back(f.time);
  }
  return times;
}

TEST(FrameQueue, KeepsOrderWithinBounds) {
  FrameQueue q({10, 1000});
  q.PushText("{\"op\":\"serverInfo\"}");
  q.PushData(1, 5, Bytes(10));
  q.PushTime(6);
  q.PushData(2, 6, Bytes(10));
  EXPECT_EQ(q.size(), 4u);
  EXPECT_EQ(q.data_frames(), 3u);
  EXPECT_EQ(q.data_bytes(), 20u);
  OutFrame f;
  ASSERT_TRUE(q.Pop(&f));
  EXPECT_EQ(f.kind, OutFrame::Kind::kText);
  ASSERT_TRUE(q.Pop(&f));
  EXPECT_EQ(f.kind, OutFrame::Kind::kData);
  EXPECT_EQ(f.subscription, 1u);
  ASSERT_TRUE(q.Pop(&f));
  EXPECT_EQ(f.kind, OutFrame::Kind::kTime);
  EXPECT_EQ(f.time, 6u);
  EXPECT_EQ(q.dropped(), 0u);
}

TEST(FrameQueue, DropsTheOldestDataFramesPastTheFrameBound) {
  FrameQueue q({3, 1 << 20});
  for (std::uint64_t t = 0; t < 10; ++t) q.PushData(1, t, Bytes(4));
  EXPECT_EQ(q.dropped(), 7u);
  EXPECT_EQ(DataTimes(&q), (std::vector<std::uint64_t>{7, 8, 9}));
  EXPECT_EQ(q.data_bytes(), 0u);
}

TEST(FrameQueue, DropsPastTheByteBoundAndNeverDropsText) {
  FrameQueue q({100, 25});
  q.PushText("advertise");
  for (std::uint64_t t = 0; t < 6; ++t) q.PushData(1, t, Bytes(10));
  q.PushText("status");
  q.PushData(1, 6, Bytes(30));  // larger than the bound: dropped, the rest kept
  EXPECT_EQ(q.data_bytes(), 20u);
  EXPECT_EQ(q.dropped(), 5u);
  OutFrame f;
  ASSERT_TRUE(q.Pop(&f));
  EXPECT_EQ(*f.payload, "advertise");
  EXPECT_EQ(DataTimes(&q), (std::vector<std::uint64_t>{4, 5}));
}

TEST(FrameQueue, ForgetsAnEndedSubscription) {
  FrameQueue q;
  q.PushData(1, 1, Bytes(3));
  q.PushData(2, 1, Bytes(5));
  q.PushData(1, 2, Bytes(3));
  q.Forget(1);
  EXPECT_EQ(q.data_frames(), 1u);
  EXPECT_EQ(q.data_bytes(), 5u);
  EXPECT_EQ(q.dropped(), 0u);  // forgotten, not dropped
}

}  // namespace
}  // namespace hexswarm::view
