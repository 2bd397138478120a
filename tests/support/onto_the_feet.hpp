// Drives a sit-to-stand controller from seated onto its feet with synthetic sensor frames: the
// seated frame, 20 N of world +x pull at each hand, and from 3.1 s each sole loaded with 80 N
// until the controller is on its feet, then with on_feet_N. Light soles (10 N) keep it in
// state 3, where the soles' limits bind; over the state machine's 50 N it goes on to state 4
// and, 2 s into it, stands. For tests and benchmarks of the tick on the feet.
#pragma once

#include <Eigen/Core>

#include "control/sit_to_stand_controller.hpp"
#include "seated_sensor_frame.hpp"

namespace pact::test {

// The frame of tick k (t = k ms), from the controller's state after tick k - 1.
template <typename Model, typename Controller>
typename Controller::Sensors onto_the_feet_frame(const Controller& controller,
                                                 const firmware::TickStatus& status, int k,
                                                 double on_feet_N) {
  using FR = typename Model::FrameId;
  using hal::WrenchSite;
  typename Controller::Sensors s = seated_sensor_frame<Model>(0.001 * k);
  auto set_force = [&](WrenchSite site, FR frame, const Eigen::Vector3d& world) {
    const Eigen::Vector3d local =
        controller.robot_data().frame_rotation[static_cast<int>(frame)].transpose() * world;
    s.robot.wrenches[static_cast<int>(site)].wrench = {local.x(), local.y(), local.z(), 0, 0, 0};
  };
  const bool on_feet = status.state >= firmware::SitToStandState::kTransferToFeet;
  const double foot_N = k < 3100 ? 0.0 : on_feet ? on_feet_N : 80.0;
  set_force(WrenchSite::kLeftHand, FR::l_hand_contact, {20.0, 0.0, 0.0});
  set_force(WrenchSite::kRightHand, FR::r_hand_contact, {20.0, 0.0, 0.0});
  set_force(WrenchSite::kLeftFoot, FR::l_sole, {0.0, 0.0, foot_N});
  set_force(WrenchSite::kRightFoot, FR::r_sole, {0.0, 0.0, foot_N});
  return s;
}

// Ticks 1..ticks, calling check() after every tick on the feet; the number of those ticks, or
// -1 at the first fault.
template <typename Model, typename Controller, typename Check>
int run_onto_the_feet(Controller& controller, typename Controller::Commands& cmd,
                      firmware::TickStatus& status, Check check, double on_feet_N = 10.0,
                      int ticks = 5000) {
  int checked = 0;
  for (int k = 1; k <= ticks; ++k) {
    const bool on_feet = status.state >= firmware::SitToStandState::kTransferToFeet;
    controller.tick(onto_the_feet_frame<Model>(controller, status, k, on_feet_N), cmd, status);
    if (status.faults != 0) return -1;
    if (on_feet && status.state >= firmware::SitToStandState::kTransferToFeet) {
      ++checked;
      check();
    }
  }
  return checked;
}

}  // namespace pact::test
