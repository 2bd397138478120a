// The robot's contacts as the coupled model takes them: which wrench sensor sits at each contact
// frame, which compliance of the ContactModel each contact has, and the readings that its
// compliant rows start from (CoupledDynamics::update).
#pragma once

#include <Eigen/Core>
#include <array>
#include <utility>

#include "control/contact_set.hpp"
#include "control/controller_config.hpp"
#include "control/coupled_dynamics.hpp"
#include "pact/hal/sensor_frame.hpp"

namespace pact::firmware {

// The wrench site (hal::WrenchSite) at a robot contact frame, -1: none.
template <typename ModelR>
int wrench_site_of(int robot_frame) noexcept {
  using FR = typename ModelR::FrameId;
  const std::pair<FR, hal::WrenchSite> sites[hal::kNumWrenchSites] = {
      {FR::l_hand_contact, hal::WrenchSite::kLeftHand},
      {FR::r_hand_contact, hal::WrenchSite::kRightHand},
      {FR::l_sole, hal::WrenchSite::kLeftFoot},
      {FR::r_sole, hal::WrenchSite::kRightFoot},
      {FR::l_upper_leg_contact, hal::WrenchSite::kLeftUpperLeg},
      {FR::r_upper_leg_contact, hal::WrenchSite::kRightUpperLeg}};
  for (const auto& [frame, site] : sites) {
    if (static_cast<int>(frame) == robot_frame) return static_cast<int>(site);
  }
  return -1;
}

// A robot contact with its sensor and its compliance under m: a grip for the bar, a sole or a
// thigh for the environment; the bar's loop stays rigid. The partner's own contacts stay rigid (no
// sensor of the robot's measures them).
template <typename ModelR>
Contact with_contact_model(Contact c, const ContactModel& m) noexcept {
  using FR = typename ModelR::FrameId;
  // The bar's loop between R's hands is rigid and has no sensor of its own: each hand's
  // sensor reads the sum of the contacts at its frame.
  if (!c.involves_robot() || c.kind == ContactKind::kRobotLoop) return c;
  c.robot_wrench_site = wrench_site_of<ModelR>(c.robot_frame);
  if (c.kind == ContactKind::kMutual) {
    c.compliance = m.grip();
  } else if (c.robot_frame == static_cast<int>(FR::l_sole) ||
             c.robot_frame == static_cast<int>(FR::r_sole)) {
    c.compliance = m.sole();
  } else {
    c.compliance = m.thigh();
  }
  return c;
}

// Each contact's sensor reading in world axes (force, and moment about the contact frame's
// origin, where the sample gives it), and its age; a contact without a valid sensor has none.
template <typename ModelR, int kJoints>
void read_contacts(const ContactSet& set, const hal::AgentSensors<kJoints>& robot,
                   const typename ModelR::Data& dR, double period_s, ContactReadings& r) noexcept {
  r.period_s = period_s;
  for (int i = 0; i < set.count(); ++i) {
    const int site = set[i].robot_wrench_site;
    r.valid[i] = site >= 0 && robot.wrenches[site].valid;
    if (!r.valid[i]) continue;
    const hal::WrenchSample& w = robot.wrenches[site];
    const Eigen::Matrix3d& R = dR.frame_rotation[set[i].robot_frame];
    r.wrench_on_robot[i].template head<3>() =
        R * Eigen::Vector3d(w.wrench[0], w.wrench[1], w.wrench[2]);
    r.wrench_on_robot[i].template tail<3>() =
        R * Eigen::Vector3d(w.wrench[3], w.wrench[4], w.wrench[5]);
    r.age_s[i] = 1e-6 * static_cast<double>(w.age_us);
  }
}

// The model's force on the robot at each wrench site (world axes): the sum of the forces of the
// first `count` contacts of `set` at the site's frame, each with its sign there (robot_sides).
// `wrenches` holds six values per contact in the set's order, as f* does.
template <typename ModelR>
std::array<Eigen::Vector3d, hal::kNumWrenchSites> forces_at_sites(const ContactSet& set, int count,
                                                                  const double* wrenches) noexcept {
  std::array<Eigen::Vector3d, hal::kNumWrenchSites> force;
  for (Eigen::Vector3d& f : force) f.setZero();
  for (int i = 0; i < count && i < set.count(); ++i) {
    std::array<RobotSide, 2> sides;
    const int n = robot_sides(set[i], sides);
    for (int k = 0; k < n; ++k) {
      const int site = wrench_site_of<ModelR>(sides[k].frame);
      if (site >= 0) force[site] += sides[k].sign * Eigen::Vector3d::Map(wrenches + 6 * i);
    }
  }
  return force;
}

// The bar's share of the partner's hand forces, as a known generalized force on the partner.
// The model pairs each partner hand with a robot hand (a mutual contact, one wrench f: what R
// applies on H), which routes the bar's load from one hand to the other as if nothing were
// between them; in the scene one bar holds all four hands and carries a share of each, so the
// force on a partner hand is not minus its paired robot hand's. Their readings' sum, w_H + w_R
// (both on the agent, world axes, moments about the shared contact origin), is what the pair
// misses; J_H^T (w_H + w_R) over the mutual contacts with both readings valid. `readings` are
// read_contacts' of `set` (the robot's side).
template <typename ModelH, int kJoints>
Eigen::Matrix<double, ModelH::kNumDofs, 1> bar_share_on_partner(
    const ContactSet& set, const hal::AgentSensors<kJoints>& partner,
    const typename ModelH::Data& dH, const ContactReadings& readings) noexcept {
  Eigen::Matrix<double, ModelH::kNumDofs, 1> f = Eigen::Matrix<double, ModelH::kNumDofs, 1>::Zero();
  for (int i = 0; i < set.count(); ++i) {
    if (set[i].kind != ContactKind::kMutual || !readings.valid[i]) continue;
    const int site = wrench_site_of<ModelH>(set[i].partner_frame);
    if (site < 0 || !partner.wrenches[site].valid) continue;
    const hal::WrenchSample& w = partner.wrenches[site];
    const Eigen::Matrix3d& R = dH.frame_rotation[set[i].partner_frame];
    Eigen::Matrix<double, 6, 1> missed = readings.wrench_on_robot[i];
    missed.template head<3>() += R * Eigen::Vector3d(w.wrench[0], w.wrench[1], w.wrench[2]);
    missed.template tail<3>() += R * Eigen::Vector3d(w.wrench[3], w.wrench[4], w.wrench[5]);
    f.noalias() += dH.frame_jacobian[set[i].partner_frame].transpose() * missed;
  }
  return f;
}

}  // namespace pact::firmware
