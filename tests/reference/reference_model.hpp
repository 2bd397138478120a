// Generic, deliberately simple reference implementation of rigid-body kinematics and dynamics
// built from a URDF parsed at run time. It is an independent test oracle for generated code:
//  - every URDF link is a body (no merging of fixed-joint links);
//  - forward kinematics composes URDF joint transforms link by link;
//  - Jacobians are built geometrically from the world joint axes;
//  - the mass matrix is computed by its definition (sum of Jv^T m Jv + Jw^T I Jw over links);
//  - inverse dynamics is a textbook Featherstone RNEA in body-local coordinates;
//  - centroidal quantities are computed by their definitions (sums over links).
//
// Conventions: floating base `base_link`, any link; links above it (towards the URDF root) must
// hang on fixed or locked joints. Generalized velocity in the
// mixed representation nu = [dp_B (world); omega_B (world); ds]. Generalized forces dual to nu:
// [force on base (world); torque about base origin (world); joint torques]. Gravity (0,0,-9.81).
#pragma once
#include <Eigen/Dense>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace pact::reference {

struct Configuration {
  Eigen::Vector3d base_position_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d base_rotation = Eigen::Matrix3d::Identity();  // world_R_base
  Eigen::VectorXd joint_positions_rad;                          // n, actuated order
};

class ReferenceModel {
 public:
  // Throws std::runtime_error naming the file / element on any problem.
  ReferenceModel(const std::string& urdf_path, const std::string& base_link,
                 const std::vector<std::string>& actuated_joints,
                 const std::map<std::string, double>& locked_positions = {});
  ~ReferenceModel();
  int dof() const;  // n (actuated joints)
  double total_mass() const;

  Eigen::Isometry3d frame_pose(const Configuration& q,
                               const std::string& link) const;  // world_T_link
  Eigen::MatrixXd frame_jacobian(const Configuration& q,
                                 const std::string& link) const;  // 6 x (n+6)
  Eigen::Matrix<double, 6, 1> frame_bias(const Configuration& q, const Eigen::VectorXd& nu,
                                         const std::string& link) const;  // dJ nu
  Eigen::MatrixXd mass_matrix(const Configuration& q) const;              // (n+6)^2
  Eigen::VectorXd inverse_dynamics(const Configuration& q, const Eigen::VectorXd& nu,
                                   const Eigen::VectorXd& dnu) const;  // M dnu + h
  Eigen::VectorXd bias_forces(const Configuration& q, const Eigen::VectorXd& nu) const;  // h
  Eigen::VectorXd gravity_forces(const Configuration& q) const;                          // g
  Eigen::Vector3d com_position(const Configuration& q) const;
  Eigen::MatrixXd com_jacobian(const Configuration& q) const;                // 3 x (n+6)
  Eigen::MatrixXd centroidal_momentum_matrix(const Configuration& q) const;  // 6 x (n+6)
  Eigen::Matrix<double, 6, 1> centroidal_momentum(const Configuration& q,
                                                  const Eigen::VectorXd& nu) const;
  Eigen::Matrix<double, 6, 1> centroidal_bias(const Configuration& q,
                                              const Eigen::VectorXd& nu) const;  // dJcmm nu

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pact::reference
