// The log ring: records arrive in order, a flooded ring drops and counts instead of blocking,
// and a producer and a consumer on two threads lose nothing that is not counted.
#include <gtest/gtest.h>

#include <cstdint>
#include <thread>

#include "runtime/spsc_ring.hpp"

namespace pact::firmware {
namespace {

struct Record {
  std::uint64_t seq;
  double payload[7];
};

TEST(SpscRing, RecordsComeOutInOrder) {
  SpscRing<Record, 8> ring;
  for (std::uint64_t i = 0; i < 5; ++i) ASSERT_TRUE(ring.push({i, {}}));
  Record r{};
  for (std::uint64_t i = 0; i < 5; ++i) {
    ASSERT_TRUE(ring.pop(r));
    EXPECT_EQ(r.seq, i);
  }
  EXPECT_FALSE(ring.pop(r));
  EXPECT_EQ(ring.dropped(), 0u);
}

TEST(SpscRing, AFullRingDropsAndCountsWithoutBlocking) {
  SpscRing<Record, 16> ring;
  int accepted = 0;
  for (std::uint64_t i = 0; i < 100; ++i) accepted += ring.push({i, {}}) ? 1 : 0;
  EXPECT_EQ(accepted, 16);  // push returned at once every time: 84 were refused, not waited on
  EXPECT_EQ(ring.dropped(), 84u);
  Record r{};
  for (std::uint64_t i = 0; i < 16; ++i) {  // the oldest ones are kept
    ASSERT_TRUE(ring.pop(r));
    EXPECT_EQ(r.seq, i);
  }
  EXPECT_TRUE(ring.push({100, {}}));  // room again once drained
}

TEST(SpscRing, TwoThreadsLoseNothingUncounted) {
  static SpscRing<Record, 256> ring;  // large object: not on the test's stack
  constexpr std::uint64_t kRecords = 200000;
  std::uint64_t received = 0, last = 0, out_of_order = 0;
  std::thread consumer([&] {
    Record r{};
    bool first = true;
    while (received + ring.dropped() < kRecords) {
      if (!ring.pop(r)) continue;
      if (!first && r.seq <= last) ++out_of_order;
      if (r.payload[3] != static_cast<double>(r.seq)) ++out_of_order;  // torn record
      first = false;
      last = r.seq;
      ++received;
    }
  });
  for (std::uint64_t i = 0; i < kRecords; ++i) {
    Record r{i, {}};
    r.payload[3] = static_cast<double>(i);
    ring.push(r);
  }
  consumer.join();
  EXPECT_EQ(out_of_order, 0u);
  EXPECT_EQ(received + ring.dropped(), kRecords);
  EXPECT_EQ(ring.pushed(), received);
  RecordProperty("dropped", static_cast<int>(ring.dropped()));
}

}  // namespace
}  // namespace pact::firmware
