// Stands in for the iCubGenova04 generator test when the URDF is not beside the checkout, or
// in builds that leave large models out.
#include <gtest/gtest.h>

TEST(GeneratedModel, IcubGenova04) {
  GTEST_SKIP() << PACT_ICUB_SKIP_REASON;
}
