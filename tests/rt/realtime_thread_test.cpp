// Real-time setup refusals are warnings that name the step and the OS's reason; the thread
// goes on running. (Run on a thread of its own, so the test process keeps its scheduling.)
#include "pact/hal/posix/realtime_thread.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace pact::hal::posix {
namespace {

TEST(RealtimeThread, ARefusedStepIsAWarningNotAFailure) {
  RealtimeOutcome out;
  std::thread t([&] {
    RealtimeRequest r;
    r.cpu = 1000;  // no such CPU: the OS refuses the pinning
    r.priority = 0;
    r.lock_memory = false;
    r.prefault_stack_bytes = 64 * 1024;
    out = make_thread_realtime(r);
  });
  t.join();
  EXPECT_FALSE(out.pinned);
  EXPECT_FALSE(out.fifo);
  EXPECT_TRUE(out.stack_prefaulted);
  ASSERT_EQ(out.warnings.size(), 1u);
  EXPECT_EQ(out.warnings[0].rfind("pinning to CPU 1000 refused: ", 0), 0u) << out.warnings[0];
}

TEST(RealtimeThread, NothingAskedNothingWarned) {
  RealtimeOutcome out;
  std::thread t([&] {
    RealtimeRequest r;
    r.lock_memory = false;
    r.prefault_stack_bytes = 0;
    out = make_thread_realtime(r);
  });
  t.join();
  EXPECT_TRUE(out.warnings.empty());
}

}  // namespace
}  // namespace pact::hal::posix
