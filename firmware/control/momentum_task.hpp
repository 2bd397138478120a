// The robot's task: its centroidal momentum chi = J_cmm nu_R, with chi_d = [m dx_com_d; 0]
// from a CoM reference (design note, section 4). The integral of chi~ has an exact linear part,
// m (x_com - x_com_d) (less its value at reset), and an angular part integrated with a bound.
#pragma once

#include <Eigen/Core>

namespace pact::firmware {

struct MomentumTaskConfig {
  double angular_integral_bound_kgm2_s = 1.0;  // |integral of angular momentum error|
};

class MomentumTask {
 public:
  using Vector6 = Eigen::Matrix<double, 6, 1>;

  explicit MomentumTask(const MomentumTaskConfig& c = {}) noexcept : config_(c) {}

  // The integral starts at zero from here (CoM and its reference as they are now).
  void reset(double mass_kg, const Eigen::Vector3d& com_m,
             const Eigen::Vector3d& com_d_m) noexcept {
    mass_kg_ = mass_kg;
    linear_offset_ = mass_kg * (com_m - com_d_m);
    angular_integral_.setZero();
  }

  // The angular part of the integral starts again from zero (the rows were not regulated).
  void clear_angular_integral() noexcept { angular_integral_.setZero(); }

  // chi: measured centroidal momentum; the CoM reference with its first two derivatives.
  void update(double dt_s, const Vector6& chi, const Eigen::Vector3d& com_m,
              const Eigen::Vector3d& com_d_m, const Eigen::Vector3d& dcom_d_m_s,
              const Eigen::Vector3d& ddcom_d_m_s2) noexcept {
    chi_d_.head<3>() = mass_kg_ * dcom_d_m_s;
    chi_d_.tail<3>().setZero();
    dchi_d_.head<3>() = mass_kg_ * ddcom_d_m_s2;
    dchi_d_.tail<3>().setZero();
    error_ = chi - chi_d_;
    angular_integral_ += dt_s * error_.tail<3>();
    const double norm = angular_integral_.norm();
    if (norm > config_.angular_integral_bound_kgm2_s) {
      angular_integral_ *= config_.angular_integral_bound_kgm2_s / norm;
    }
    integral_.head<3>() = mass_kg_ * (com_m - com_d_m) - linear_offset_;
    integral_.tail<3>() = angular_integral_;
  }

  const Vector6& error() const noexcept { return error_; }          // chi~ = chi - chi_d
  const Vector6& desired() const noexcept { return chi_d_; }        // chi_d
  const Vector6& desired_rate() const noexcept { return dchi_d_; }  // dchi_d
  const Vector6& integral() const noexcept { return integral_; }    // I

 private:
  MomentumTaskConfig config_;
  double mass_kg_ = 0.0;
  Eigen::Vector3d linear_offset_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_integral_ = Eigen::Vector3d::Zero();
  Vector6 chi_d_ = Vector6::Zero();
  Vector6 dchi_d_ = Vector6::Zero();
  Vector6 error_ = Vector6::Zero();
  Vector6 integral_ = Vector6::Zero();
};

}  // namespace pact::firmware
