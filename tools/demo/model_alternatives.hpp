// The scene's contacts modelled other ways than the controller's model does, evaluated on the
// controller's own tick (its estimate of both agents, the torque it sent): how the model check
// (`tools/pact validate`) tells one model of the scene from another on one logged run, without
// a closed-loop run per model.
#pragma once

#include <memory>

#include "control/controller_config.hpp"
#include "control/coupled_dynamics.hpp"
#include "control/end_stops.hpp"
#include "control/scene_contacts.hpp"
#include "model_check.hpp"
#include "pact/hal/sensor_frame.hpp"

namespace pact::demo {

// Whether the partner's hands carry the bar's share of their load (bar_share_on_partner):
// where the controller's model does (seated, from the sensors), never (the hand pairs alone),
// or on the feet too.
enum class BarShare { kAsTheController, kNone, kAlways };

template <typename ModelH, typename ModelR>
class ModelAlternatives {
 public:
  static constexpr int kNR = ModelR::kNumJoints;
  static constexpr int kNH = ModelH::kNumJoints;

  // The scene's contacts in the controller's current state (Controller::scene_contacts),
  // with the compliances and the seated feet of m.
  // With robot_stops, the robot's joints on their stops are held as it says (end_stops.hpp),
  // on the mass matrix made again from the controller's Data. bar_share says where the
  // partner's hands carry the bar's share (BarShare::kNone: they take minus the robot's).
  template <typename Controller>
  ModelPrediction predict(const Controller& c, const firmware::ContactModel& m,
                          const hal::AgentSensors<kNR>& robot,
                          const hal::AgentSensors<kNH>& partner,
                          const std::array<double, 32>& torque_sent_Nm, double period_s,
                          const firmware::EndStopModel* robot_stops = nullptr,
                          BarShare bar_share = BarShare::kAsTheController) {
    const typename ModelR::Data* dR = &c.robot_data();
    const typename ModelH::Data* dH = &c.partner_data();
    if (robot_stops != nullptr) {
      *dR_ = c.robot_data();
      ModelR::mass_matrix(*dR_);  // again from the spatial inertias, with the holds
      firmware::hold_joints_on_stops<ModelR>(
          firmware::joints_on_stops<ModelR>(robot.joints, *robot_stops), *robot_stops, *dR_);
      ModelR::factorize_mass_matrix(*dR_);
      dR = dR_.get();
    }
    const firmware::ContactSet set = c.scene_contacts(m);
    firmware::ContactReadings readings;
    firmware::read_contacts<ModelR>(set, robot, *dR, period_s, readings);
    // As the controller: from the sensors, the bar's share of the partner's hand forces too.
    const bool read = c.contact_model_now(m).from_sensors;  // on the feet, as m.on_feet()
    const bool share =
        bar_share == BarShare::kAlways || (bar_share == BarShare::kAsTheController && read);
    Eigen::Matrix<double, ModelH::kNumDofs, 1> share_force;
    if (share) share_force = firmware::bar_share_on_partner<ModelH>(set, partner, *dH, readings);
    coupled_->update(set, *dH, *dR, nullptr, read ? &readings : nullptr,
                     share ? &share_force : nullptr);
    Eigen::Matrix<double, kNH, 1> tau_H;
    for (int j = 0; j < kNH; ++j) tau_H(j) = partner.joints[j].torque_Nm;
    Eigen::Matrix<double, kNR, 1> tau_R;
    for (int j = 0; j < kNR; ++j) tau_R(j) = torque_sent_Nm[j];
    coupled_->set_partner_torques(tau_H);
    typename Coupled::RowsVector f;
    coupled_->contact_wrenches(tau_R, f);
    Eigen::Matrix<double, 6, kNR> A;
    Eigen::Matrix<double, 6, 1> b_H, c_rest;
    coupled_->robot_momentum_task(A, b_H, c_rest);

    ModelPrediction p;
    p.momentum_rate = A * tau_R + b_H + c_rest;
    p.force_N = firmware::forces_at_sites<ModelR>(set, set.count(), f.data());
    typename Coupled::DofsR dnu;
    coupled_->robot_accelerations(tau_R, dnu);
    p.base_angular_accel_rad_s2 = dnu.template segment<3>(3);
    for (int j = 0; j < kNR && j < kModelCheckMaxJoints; ++j) p.joint_accel_rad_s2[j] = dnu(6 + j);
    // A hand's acceleration is J dnu + dJ nu, the Jacobian's and the bias's linear rows.
    Eigen::Matrix<double, ModelH::kNumDofs, 1> dnu_H;
    coupled_->partner_accelerations(tau_H, tau_R, dnu_H);
    using FH = typename ModelH::FrameId;
    const FH hands[2] = {FH::l_hand_contact, FH::r_hand_contact};
    for (int h = 0; h < 2; ++h) {
      const auto slot = static_cast<std::size_t>(hands[h]);
      p.partner_hand_accel_m_s2[h] = dH->frame_jacobian[slot].template topRows<3>() * dnu_H +
                                     dH->frame_bias[slot].template head<3>();
    }
    return p;
  }

 private:
  using Coupled = firmware::CoupledDynamics<ModelH, ModelR>;
  std::unique_ptr<Coupled> coupled_ = std::make_unique<Coupled>();
  std::unique_ptr<typename ModelR::Data> dR_ = std::make_unique<typename ModelR::Data>();
};

}  // namespace pact::demo
