#include "pact/hal/posix/realtime_thread.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

namespace pact::hal::posix {

namespace {

std::string os_reason(int err) {
  std::string why = std::strerror(err);
  if (err == EPERM) why += " (needs root, CAP_SYS_NICE / CAP_IPC_LOCK, or an rtprio limit)";
  return why;
}

// Touches `bytes` of stack below this frame, so later ticks never page-fault on it. Not
// inlined, so each page is really on the stack; the empty asm makes the writes observable.
[[gnu::noinline]] void prefault_stack(std::uint32_t bytes) {
  constexpr std::uint32_t kChunk = 4096;
  unsigned char page[kChunk];
  std::memset(page, 0, sizeof(page));
  asm volatile("" : : "r"(page) : "memory");
  if (bytes > kChunk) prefault_stack(bytes - kChunk);
  asm volatile("" : : "r"(page) : "memory");  // keeps the frame live: no tail call
}

}  // namespace

RealtimeOutcome make_thread_realtime(const RealtimeRequest& r) {
  RealtimeOutcome out;
  if (r.lock_memory) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      out.memory_locked = true;
    } else {
      out.warnings.push_back("mlockall(MCL_CURRENT | MCL_FUTURE) refused: " + os_reason(errno) +
                             "; pages may fault in during ticks");
    }
  }
  if (r.prefault_stack_bytes > 0) {
    prefault_stack(r.prefault_stack_bytes);
    out.stack_prefaulted = true;
  }
  if (r.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(r.cpu, &set);
    const int rc = pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
    if (rc == 0) {
      out.pinned = true;
    } else {
      out.warnings.push_back("pinning to CPU " + std::to_string(r.cpu) +
                             " refused: " + os_reason(rc) + "; the loop may migrate");
    }
  }
  if (r.priority > 0) {
    sched_param p{};
    p.sched_priority = r.priority;
    const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p);
    if (rc == 0) {
      out.fifo = true;
    } else {
      out.warnings.push_back("SCHED_FIFO priority " + std::to_string(r.priority) +
                             " refused: " + os_reason(rc) + "; running with the default scheduler");
    }
  }
  return out;
}

}  // namespace pact::hal::posix
