// Torque saturation that keeps the task: a joint over its limit is held at the limit and the
// law is solved again for the others. Checked against the unsaturated controller's predicted
// momentum rate: re-solving must come closer to it than clipping alone.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <memory>

#include "control/sit_to_stand_controller.hpp"
#include "pact_icub_algorithms.hpp"
#include "seated_sensor_frame.hpp"

namespace {

using Model = pact::model::pact_icub::Model;
using Controller = pact::firmware::SitToStandController<Model, Model>;
using pact::firmware::ControllerConfig;
using pact::firmware::TickStatus;
constexpr int kN = Model::kNumJoints;

struct OneTick {
  TickStatus status;
  Controller::Commands cmd;
};

OneTick first_tick(const ControllerConfig& config) {
  auto c = std::make_unique<Controller>(config);
  const auto s0 = pact::test::seated_sensor_frame<Model>(0.0);
  EXPECT_TRUE(c->init(s0));
  OneTick r{};
  c->tick(pact::test::seated_sensor_frame<Model>(0.001), r.cmd, r.status);
  EXPECT_EQ(r.status.faults, 0u);
  return r;
}

Eigen::Matrix<double, 6, 1> rate(const TickStatus& st) {
  return Eigen::Map<const Eigen::Matrix<double, 6, 1>>(st.chi_rate_model.data());
}

TEST(Saturation, ReSolvingKeepsTheMomentumRateCloserThanClipping) {
  const OneTick free = first_tick(ControllerConfig{});
  ASSERT_EQ(free.status.torque_limited_joints, 0u) << "the reference must not saturate";
  double peak_Nm = 0.0;
  for (int j = 0; j < kN; ++j) peak_Nm = std::max(peak_Nm, std::abs(free.cmd.joints[j].setpoint));
  ASSERT_GT(peak_Nm, 1.0);

  ControllerConfig clip_cfg;
  clip_cfg.torque_limit_Nm = 0.6 * peak_Nm;
  clip_cfg.saturation_resolves = 0;
  ControllerConfig resolve_cfg = clip_cfg;
  resolve_cfg.saturation_resolves = 4;
  const OneTick clip = first_tick(clip_cfg);
  const OneTick resolve = first_tick(resolve_cfg);

  EXPECT_NE(clip.status.torque_limited_joints, 0u);
  EXPECT_NE(resolve.status.torque_limited_joints, 0u);
  for (int j = 0; j < kN; ++j) {
    EXPECT_LE(std::abs(resolve.cmd.joints[j].setpoint), clip_cfg.torque_limit_Nm + 1e-12) << j;
  }
  const double clip_error = (rate(clip.status) - rate(free.status)).norm();
  const double resolve_error = (rate(resolve.status) - rate(free.status)).norm();
  EXPECT_GT(clip_error, 1e-3);
  EXPECT_LT(resolve_error, 0.5 * clip_error) << "clipping misses the unsaturated rate by "
                                             << clip_error << ", re-solving by " << resolve_error;
}

}  // namespace
