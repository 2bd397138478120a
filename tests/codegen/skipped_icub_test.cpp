// Stands in for the iCubGenova04 generator test when the URDF is not beside the checkout.
#include <gtest/gtest.h>

TEST(GeneratedModel, IcubGenova04) {
  GTEST_SKIP() << "iCubGenova04 URDF not found at " << PACT_ICUB_URDF
               << " (it comes with ../shared; set -DPACT_ICUB_URDF=... to point at a copy)";
}
