// The momentum observer: a first-order estimate of the model's error on the momentum rate, and
// the sensors' momentum rate it is measured against.
#include <gtest/gtest.h>

#include <cmath>

#include "control/momentum_observer.hpp"

namespace {

using pact::firmware::measured_momentum_rate;
using pact::firmware::MomentumObserver;
using pact::firmware::MomentumObserverConfig;
using pact::firmware::WorldWrench;
using Vector6 = MomentumObserver::Vector6;

MomentumObserverConfig on(double time_constant_s) {
  MomentumObserverConfig c;
  c.enabled = true;
  c.time_constant_s = time_constant_s;
  return c;
}

// A constant error between the sensors and the prediction is found at the first-order rate:
// after one time constant 1 - (1 - dt/T)^(T/dt) of it (0.632 at 1 kHz), after ten all of it.
TEST(MomentumObserver, FindsAConstantModelErrorAtItsTimeConstant) {
  MomentumObserver o(on(1.0));
  Vector6 predicted, error;
  predicted << 3.0, -1.0, -320.0, 0.5, 0.2, -0.1;
  error << 30.0, -5.0, 12.0, 1.5, -2.0, 0.3;
  for (int k = 0; k < 1000; ++k) {
    o.set_prediction(predicted);
    o.update(predicted + error, 0.001);
  }
  const double reached = 1.0 - std::pow(1.0 - 0.001, 1000);
  EXPECT_LT((o.bias() - reached * error).norm(), 1e-9 * error.norm());
  for (int k = 0; k < 9000; ++k) {
    o.set_prediction(predicted);
    o.update(predicted + error, 0.001);
  }
  EXPECT_LT((o.bias() - error).norm(), 1e-4 * error.norm());
}

TEST(MomentumObserver, OffOrWithoutAPredictionItEstimatesNothing) {
  MomentumObserverConfig disabled;
  disabled.enabled = false;
  MomentumObserver off(disabled);
  off.set_prediction(Vector6::Zero());
  off.update(Vector6::Constant(10.0), 0.001);
  EXPECT_EQ(off.bias(), Vector6::Zero());

  MomentumObserver waiting(on(1.0));
  waiting.update(Vector6::Constant(10.0), 0.001);  // nothing predicted yet
  EXPECT_EQ(waiting.bias(), Vector6::Zero());
}

TEST(MomentumObserver, ResetForgetsTheEstimateAndThePrediction) {
  MomentumObserver o(on(0.1));
  o.set_prediction(Vector6::Zero());
  o.update(Vector6::Constant(10.0), 0.01);
  ASSERT_GT(o.bias().norm(), 1.0);
  o.reset();
  EXPECT_EQ(o.bias(), Vector6::Zero());
  o.update(Vector6::Constant(10.0), 0.01);  // the old prediction is gone too
  EXPECT_EQ(o.bias(), Vector6::Zero());
}

// Standing still on two feet placed symmetrically about the CoM, each carrying half the weight:
// the rate is zero. Moving one force sideways adds its moment about the CoM, r x f.
TEST(MeasuredMomentumRate, BalancesGravityAndMovesEachWrenchToTheCoM) {
  const double m = 33.0, g = 9.81;
  const Eigen::Vector3d com(0.1, 0.0, 0.5);
  WorldWrench feet[2];
  feet[0].position_m = {0.1, 0.07, 0.0};
  feet[1].position_m = {0.1, -0.07, 0.0};
  for (WorldWrench& w : feet) w.force_N = {0.0, 0.0, m * g / 2.0};
  EXPECT_LT(measured_momentum_rate(feet, 2, com, m, g).norm(), 1e-12);

  feet[0].position_m.x() += 0.02;  // 2 cm ahead: (0.02, 0, 0) x (0, 0, f_z) = (0, -0.02 f_z, 0)
  feet[1].moment_Nm = {0.0, 0.0, 0.4};
  const Vector6 rate = measured_momentum_rate(feet, 2, com, m, g);
  EXPECT_LT(rate.head<3>().norm(), 1e-12);
  EXPECT_NEAR(rate(3), 0.0, 1e-12);
  EXPECT_NEAR(rate(4), -0.02 * m * g / 2.0, 1e-12);
  EXPECT_NEAR(rate(5), 0.4, 1e-12);
}

}  // namespace
