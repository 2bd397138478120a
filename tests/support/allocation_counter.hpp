// Counts heap allocations made by this process while a scope is open: operator new (all forms)
// and malloc/calloc/realloc are hooked in allocation_counter.cpp, which a test links in.
// Under AddressSanitizer the sanitizer owns malloc, so counting is unavailable there.
#pragma once

#include <cstddef>

namespace pact::test {

bool allocation_counting_available();

class AllocationCounter {
 public:
  AllocationCounter();   // starts counting
  ~AllocationCounter();  // stops
  std::size_t count() const;

 private:
  std::size_t start_;
};

// Counts only the allocations of the thread that constructs it, from then on (call count() on
// that thread too). Between pause() and resume() this thread's allocations are counted apart
// (paused_count): work that is not the code under test, such as a simulated plant's physics.
class ThreadAllocationCounter {
 public:
  ThreadAllocationCounter();
  std::size_t count() const;
  std::size_t paused_count() const;
  static void pause();
  static void resume();

 private:
  std::size_t start_;
  std::size_t paused_start_;
};

}  // namespace pact::test
