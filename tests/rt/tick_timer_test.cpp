// Deadlines, overruns and the histogram, on synthetic times (no clock, no timing in pass/fail).
#include <gtest/gtest.h>

#include "runtime/latency_histogram.hpp"
#include "runtime/tick_timer.hpp"

namespace pact::firmware {
namespace {

constexpr std::int64_t kPeriod = 1'000'000;

TEST(TickTimer, OnTimeTicksKeepThePeriod) {
  TickTimer t;
  t.start(0, kPeriod, 3);
  for (int k = 1; k <= 10; ++k) {
    TickTiming tt;
    const std::int64_t due = t.next_deadline_ns();
    EXPECT_EQ(due, k * kPeriod);
    t.finish(tt, due + 20'000, due + 120'000);
    EXPECT_EQ(tt.wake_latency_ns, 20'000);
    EXPECT_EQ(tt.compute_ns, 100'000);
    EXPECT_FALSE(tt.overrun);
  }
  EXPECT_EQ(t.overruns(), 0u);
  EXPECT_FALSE(t.overrun_fault());
}

TEST(TickTimer, AnOverrunSkipsMissedPeriodsOnTheSamePhase) {
  TickTimer t;
  t.start(0, kPeriod, 3);
  TickTiming tt;
  t.finish(tt, kPeriod, 3 * kPeriod + 500'000);  // due at 1 ms, done at 3.5 ms
  EXPECT_TRUE(tt.overrun);
  EXPECT_EQ(t.next_deadline_ns(), 4 * kPeriod);  // 2 and 3 ms skipped, not run late
  EXPECT_EQ(t.missed_periods(), 2u);
  EXPECT_EQ(t.overruns(), 1u);
}

TEST(TickTimer, ConsecutiveOverrunsBecomeAFaultAndAnOnTimeTickEndsTheRun) {
  TickTimer t;
  t.start(0, kPeriod, 3);
  auto late = [&] {
    TickTiming tt;
    const std::int64_t due = t.next_deadline_ns();
    t.finish(tt, due, due + kPeriod + 1);
  };
  auto on_time = [&] {
    TickTiming tt;
    const std::int64_t due = t.next_deadline_ns();
    t.finish(tt, due, due + 10);
  };
  late();
  late();
  EXPECT_FALSE(t.overrun_fault());
  on_time();
  late();
  late();
  EXPECT_FALSE(t.overrun_fault());  // the run was broken
  late();
  EXPECT_TRUE(t.overrun_fault());
  EXPECT_EQ(t.overruns(), 5u);
}

TEST(TickTimer, ZeroLimitNeverFaults) {
  TickTimer t;
  t.start(0, kPeriod, 0);
  for (int k = 0; k < 50; ++k) {
    TickTiming tt;
    const std::int64_t due = t.next_deadline_ns();
    t.finish(tt, due, due + 2 * kPeriod);
  }
  EXPECT_FALSE(t.overrun_fault());
  EXPECT_EQ(t.overruns(), 50u);
}

TEST(LatencyHistogram, PercentilesAndMaximum) {
  LatencyHistogram h;
  for (int i = 1; i <= 100; ++i) h.add(i * 1000 - 500);  // 0.5 us .. 99.5 us
  h.add(5'000'000);                                      // one 5 ms outlier
  EXPECT_EQ(h.count(), 101u);
  EXPECT_EQ(h.percentile_ns(0.5), 51'000);  // upper edge of the bin of the 51st value
  EXPECT_EQ(h.percentile_ns(0.99), 100'000);
  EXPECT_EQ(h.max_ns(), 5'000'000);
  EXPECT_EQ(h.percentile_ns(1.0), 5'000'000);  // beyond the bins: the exact maximum
  EXPECT_EQ(h.min_ns(), 500);
}

}  // namespace
}  // namespace pact::firmware
