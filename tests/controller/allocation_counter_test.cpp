// The counting hook itself: it must see allocations, or "zero allocations" proves nothing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <vector>

#include "allocation_counter.hpp"

TEST(AllocationCounter, SeesNewAndMalloc) {
  if (!pact::test::allocation_counting_available()) GTEST_SKIP() << "no counting under ASan";
  std::size_t counted = 0;
  {
    pact::test::AllocationCounter counter;
    auto p = std::make_unique<int>(3);
    std::vector<double> v(100);
    void* volatile m = std::malloc(16);  // volatile: the pair may not be elided
    std::free(m);
    counted = counter.count();
    EXPECT_EQ(*p + static_cast<int>(v.size()), 103);
  }
  EXPECT_EQ(counted, 3u);
}
