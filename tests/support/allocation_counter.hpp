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

}  // namespace pact::test
