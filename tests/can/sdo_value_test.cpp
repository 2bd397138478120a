// The configuration values an SDO carries survive the trip: float32 gains and limits to float
// precision, angles to a micro-radian, negative angles with their sign.
#include "pact/socketcan/sdo_value.hpp"

#include <gtest/gtest.h>

namespace {

using namespace pact::socketcan;

TEST(SdoValue, Float32RoundTripsToFloatPrecision) {
  for (double v : {0.0, 1.0, -2.5, 34.0, 200.0, 1e-3}) {
    EXPECT_FLOAT_EQ(sdo_to_f32(sdo_from_f32(v)), static_cast<float>(v)) << v;
  }
  EXPECT_EQ(sdo_from_f32(1.0), 0x3F800000u);  // IEEE 754 single, as on the wire
}

TEST(SdoValue, AnglesRoundTripToAMicroradianWithTheirSign) {
  for (double rad : {0.0, 0.2618, -2.1642, 2.3387, -0.000'000'4}) {
    EXPECT_NEAR(sdo_to_rad(sdo_from_rad(rad)), rad, 0.5e-6) << rad;
  }
  EXPECT_EQ(sdo_from_rad(-1e-6), 0xFFFFFFFFu);  // two's complement micro-radians
}

}  // namespace
