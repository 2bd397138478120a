// Makes the calling thread a real-time one: SCHED_FIFO at a priority, pinned to a CPU, memory
// locked, stack prefaulted. Each step the OS refuses is a warning, not a failure: a developer
// machine without privileges still runs the loop, only with worse latency.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pact::hal::posix {

struct RealtimeRequest {
  int priority = 0;  // SCHED_FIFO 1..99; 0: leave the scheduler alone
  int cpu = -1;      // -1: no pinning
  bool lock_memory = true;
  std::uint32_t prefault_stack_bytes = 256 * 1024;
};

struct RealtimeOutcome {
  bool fifo = false;
  bool pinned = false;
  bool memory_locked = false;
  bool stack_prefaulted = false;
  std::vector<std::string> warnings;  // one per refused step, with the OS's reason
};

// Call at initialisation, on the thread that will run the loop (allocates the warnings).
RealtimeOutcome make_thread_realtime(const RealtimeRequest& request);

}  // namespace pact::hal::posix
