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

struct ModelCheckTick {
  ModelCheckTick() {
    for (Eigen::Vector3d& f : force_model_N) f.setZero();
    for (Eigen::Vector3d& f : force_plant_N) f.setZero();
  }
  double time_s = 0.0;
  int state = 0;
  // The force on the robot at each wrench site, world axes: the model's f* (zero where the site
  // is none of its contacts this tick) and the plant's sensor, fresh.
  std::array<Eigen::Vector3d, hal::kNumWrenchSites> force_model_N;  // Eigen leaves them unset:
  std::array<Eigen::Vector3d, hal::kNumWrenchSites> force_plant_N;  // the constructor zeroes
  std::array<bool, hal::kNumWrenchSites> in_model{};
  // The robot's centroidal momentum rate [N; N m]: the model's A tau + b_H + c, and the plant's
  // over the step (its momentum's change over the period).
  Eigen::Matrix<double, 6, 1> momentum_rate_model = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> momentum_rate_plant = Eigen::Matrix<double, 6, 1>::Zero();
};

struct ModelCheck {
  std::vector<ModelCheckTick> ticks;
};

// One quantity's error over the ticks of one state: RMS and 99th percentile of the error's
// norm, and the plant's RMS for scale.
struct ErrorStats {
  double rms = 0.0, p99 = 0.0, plant_rms = 0.0;
  int ticks = 0;
};

inline constexpr int kModelCheckQuantities = hal::kNumWrenchSites + 2;
inline constexpr std::array<const char*, kModelCheckQuantities> kModelCheckNames = {
    "l_hand N", "r_hand N", "l_sole N", "r_sole N", "l_thigh N", "r_thigh N", "dl N", "dk Nm"};

// [state 1..4][quantity]
using ModelCheckTable = std::array<std::array<ErrorStats, kModelCheckQuantities>, 4>;
ModelCheckTable model_check_table(const ModelCheck& check);
void print_model_check(const ModelCheckTable& table);
bool write_model_check_csv(const ModelCheck& check, const std::string& path);

}  // namespace pact::demo
