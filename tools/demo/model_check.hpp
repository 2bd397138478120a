// The open-loop check of the controller's coupled model (`tools/pact validate`): on each tick of
// a run, what the model predicts for the torque the controller sent, against what the plant
// did over the step that torque drove. A model change is judged on this table before any
// closed-loop verdict (docs/simulation.md, "The coupled model against the plant").
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "pact/hal/sensor_frame.hpp"

namespace pact::demo {

// One model's prediction on one tick: the force on the robot at each wrench site, world axes
// (zero where the site is none of its contacts), the robot's centroidal momentum rate
// [N; N m], its joint accelerations and its base's angular acceleration (world axes), for the
// torque the controller sent, and the partner's hands' accelerations.
inline constexpr int kModelCheckMaxJoints = 32;
struct ModelPrediction {
  ModelPrediction() {
    for (Eigen::Vector3d& f : force_N) f.setZero();  // Eigen leaves them unset
    joint_accel_rad_s2.fill(0.0);
  }
  std::array<Eigen::Vector3d, hal::kNumWrenchSites> force_N;
  Eigen::Matrix<double, 6, 1> momentum_rate = Eigen::Matrix<double, 6, 1>::Zero();
  std::array<double, kModelCheckMaxJoints> joint_accel_rad_s2;
  Eigen::Vector3d base_angular_accel_rad_s2 = Eigen::Vector3d::Zero();
  // The partner's hands (l_hand_contact, r_hand_contact frames' origins), world axes.
  std::array<Eigen::Vector3d, 2> partner_hand_accel_m_s2{Eigen::Vector3d::Zero(),
                                                         Eigen::Vector3d::Zero()};
};

// The models the check compares: the controller's own, as its tick used it, and the scene's
// contacts modelled other ways on the same tick (model_alternatives.hpp).
inline constexpr int kModelCheckModels = 9;
inline constexpr std::array<const char*, kModelCheckModels> kModelCheckModelNames = {
    "the controller's model (seated: compliant grips, the bar's share of the partner's hands; "
    "on the feet the design note's; rigid soles and thighs, the feet too when seated)",
    "every contact compliant (soles and thighs with the bench's contact material)",
    "rigid contacts, seated on the thighs alone (the design note's)",
    "the controller's model, and the robot's joints on their stops held (end_stops.hpp)",
    "the controller's model without the bar's share of the partner's hand forces (the pairs "
    "alone)",
    "the controller's model, and on the feet the bar's loop between the robot's hands "
    "(ContactModel::rigid_bar_loop)",
    "the controller's model driven by the torque the boards applied over the step (their lag "
    "and the gearbox friction, the plant's values) instead of the command",
    "the controller's model with the partner's joint torques those its boards applied over the "
    "step (their servo's response since the reading, the lag and the friction) instead of the "
    "one-tick-old reading",
    "the controller's model with the bar's share of the partner's hand forces on the feet too "
    "(from both agents' hand readings)"};

struct ModelCheckTick {
  double time_s = 0.0;
  int state = 0;
  std::array<ModelPrediction, kModelCheckModels> model;
  // The plant's: each site's sensor, fresh after the step, and the momentum's, the joints' and
  // the base's angular velocity's change over it.
  ModelPrediction plant;
  int joints = 0;  // of joint_accel_rad_s2
};

struct ModelCheck {
  std::vector<ModelCheckTick> ticks;
};

// One quantity's error over the ticks of one state: RMS, 95th and 99th percentiles of the
// error's norm, and the plant's RMS for scale.
struct ErrorStats {
  double rms = 0.0, p95 = 0.0, p99 = 0.0, plant_rms = 0.0;
  int ticks = 0;
};

inline constexpr int kModelCheckQuantities = hal::kNumWrenchSites + 5;
inline constexpr std::array<const char*, kModelCheckQuantities> kModelCheckNames = {
    "l_hand N", "r_hand N", "l_sole N",    "r_sole N",     "l_thigh N",    "r_thigh N",
    "dl N",     "dk Nm",    "dds rad/s^2", "dw_B rad/s^2", "H hands m/s^2"};

// [state 1..4][quantity]
using ModelCheckTable = std::array<std::array<ErrorStats, kModelCheckQuantities>, 4>;
ModelCheckTable model_check_table(const ModelCheck& check, int model = 0);
void print_model_check(const ModelCheckTable& table, const char* title);
void print_model_check_legend();  // what the tables' cells are
bool write_model_check_csv(const ModelCheck& check, const std::string& path, int model = 0);

}  // namespace pact::demo
