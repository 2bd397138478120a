// The active contacts of the two-agent system: a fixed-capacity set chosen per controller state.
// Each contact is a 6-D constraint (design note, section 2), rigid or compliant over a tick.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

namespace pact::firmware {

enum class ContactKind : std::uint8_t {
  kPartnerEnvironment = 0,  // a frame of the partner H fixed in the world
  kRobotEnvironment = 1,    // a frame of the robot R fixed in the world
  kMutual = 2,              // a frame of H held rigidly to a frame of R (the bar)
  kRobotLoop = 3,           // two frames of R held rigidly to each other (the bar's loop)
};

// How a contact gives over one tick, on the six axes of its wrench in the robot's contact frame
// (force x, y, z; moment x, y, z about the frame's origin): an axis is rigid, or it has a
// stiffness and a damping (6 x 6, symmetric, over the axes that are not rigid). A sole on the
// floor or a hand's grip on a bar is stiff, but over a 1 ms tick its damping alone, C h, is
// kilograms of give against the effective mass behind the contact, so the force follows the
// torque only in part; and redundant contacts (thighs and feet seated) share their load by
// their compliance, which a rigid model leaves undetermined (docs/controller.md, "Compliant
// contacts").
struct ContactCompliance {
  using Matrix6 = Eigen::Matrix<double, 6, 6>;
  std::array<bool, 6> rigid_axis{true, true, true, true, true, true};
  Matrix6 stiffness = Matrix6::Zero();  // N/m, N/rad; N m/m, N m/rad
  Matrix6 damping = Matrix6::Zero();    // the same per m/s, rad/s

  bool rigid() const noexcept {
    for (bool r : rigid_axis) {
      if (!r) return false;
    }
    return true;
  }
  // A grip: a spring and a damper on every axis, the same on the three force axes and on the
  // three moment axes.
  static ContactCompliance isotropic(double k_N_m, double c_N_s_m, double k_Nm_rad,
                                     double c_Nm_s_rad) noexcept {
    ContactCompliance c;
    if (!(k_N_m > 0.0 || c_N_s_m > 0.0)) return c;  // no material: rigid
    c.rigid_axis.fill(false);
    c.stiffness.diagonal() << k_N_m, k_N_m, k_N_m, k_Nm_rad, k_Nm_rad, k_Nm_rad;
    c.damping.diagonal() << c_N_s_m, c_N_s_m, c_N_s_m, c_Nm_s_rad, c_Nm_s_rad, c_Nm_s_rad;
    return c;
  }
  // A body resting on an edge along the frame's x axis (a thigh on the seat's front edge):
  // rigid, but free to roll about the line, which no moment resists.
  static ContactCompliance line_along_x() noexcept {
    ContactCompliance c;
    c.rigid_axis[3] = false;  // no stiffness, no damping: free
    return c;
  }
  // A body resting on a surface through points (in the contact frame, the surface's normal
  // along its z), each a spring and a damper along the normal; along the surface and about the
  // normal friction holds it (rigid axes). A point at r displaced by the frame's (dp, dtheta)
  // moves dp_z + dtheta_x r_y - dtheta_y r_x along the normal, so each adds k J^T J with
  // J = [0, 0, 1, r_y, -r_x, 0]. The axes the points leave free (the roll of a line contact)
  // have no stiffness: their force stays at what is measured (CoupledDynamics).
  static ContactCompliance resting_on_points(const Eigen::Vector3d* points_m, int count,
                                             double k_N_m, double c_N_s_m) noexcept {
    ContactCompliance c;
    if (!(k_N_m > 0.0 || c_N_s_m > 0.0)) return c;  // no material: rigid
    c.rigid_axis = {true, true, false, false, false, true};
    for (int i = 0; i < count; ++i) {
      Eigen::Matrix<double, 6, 1> J;
      J << 0.0, 0.0, 1.0, points_m[i].y(), -points_m[i].x(), 0.0;
      c.stiffness.noalias() += k_N_m * J * J.transpose();
      c.damping.noalias() += c_N_s_m * J * J.transpose();
    }
    return c;
  }
};

struct Contact {
  ContactKind kind = ContactKind::kRobotEnvironment;
  int partner_frame = -1;  // H's frame index (environment or mutual contacts)
  int robot_frame = -1;    // R's frame index (environment or mutual contacts)
  // Mutual contacts: the point of H's hand that coincides with R's contact-frame origin,
  // in H's frame coordinates; fixed when the grasp is made, so both sides share an origin
  // and move with equal velocities (X = I holds exactly, design note section 2).
  Eigen::Vector3d partner_offset_m = Eigen::Vector3d::Zero();
  ContactCompliance compliance{};  // rigid unless set
  // The robot's wrench sensor at this contact (a hal::WrenchSite), -1: none. A compliant
  // contact's force over the tick starts from what it measures; without one it is rigid.
  int robot_wrench_site = -1;
  // Loop contacts: R's second frame, and its point that coincides with robot_frame's origin,
  // in that frame's coordinates (fixed when the grasp is made, as partner_offset_m). The
  // contact's wrench f acts on robot_frame and -f on loop_frame, both at the shared point.
  int loop_frame = -1;
  Eigen::Vector3d loop_offset_m = Eigen::Vector3d::Zero();

  bool involves_partner() const noexcept {
    return kind == ContactKind::kPartnerEnvironment || kind == ContactKind::kMutual;
  }
  bool involves_robot() const noexcept { return kind != ContactKind::kPartnerEnvironment; }
};

// A robot frame a contact's wrench f acts on, and the sign it acts with there.
struct RobotSide {
  int frame = -1;
  double sign = 0.0;
};

// The robot frames of contact c, at most two (count returned): +f on an environment contact's
// frame and on a loop's robot_frame, -f on a loop's loop_frame and on a mutual contact's robot
// frame (a mutual wrench is the one R applies on H). What a hand's sensor reads in the model is
// the sum over the contacts at its frame.
inline int robot_sides(const Contact& c, std::array<RobotSide, 2>& out) noexcept {
  switch (c.kind) {
    case ContactKind::kPartnerEnvironment:
      return 0;
    case ContactKind::kRobotEnvironment:
      out[0] = {c.robot_frame, 1.0};
      return 1;
    case ContactKind::kMutual:
      out[0] = {c.robot_frame, -1.0};
      return 1;
    case ContactKind::kRobotLoop:
      out[0] = {c.robot_frame, 1.0};
      out[1] = {c.loop_frame, -1.0};
      return 2;
  }
  return 0;
}

inline constexpr int kMaxContacts = 8;
inline constexpr int kMaxConstraintRows = 6 * kMaxContacts;

class ContactSet {
 public:
  bool add(const Contact& c) noexcept {
    if (count_ >= kMaxContacts) return false;
    contacts_[count_++] = c;
    return true;
  }
  bool add_partner_environment(int frame) noexcept {
    Contact c;
    c.kind = ContactKind::kPartnerEnvironment;
    c.partner_frame = frame;
    return add(c);
  }
  bool add_robot_environment(int frame, const ContactCompliance& compliance = {},
                             int wrench_site = -1) noexcept {
    Contact c;
    c.kind = ContactKind::kRobotEnvironment;
    c.robot_frame = frame;
    c.compliance = compliance;
    c.robot_wrench_site = wrench_site;
    return add(c);
  }
  // The grasp is made now: H's contact point is placed at R's frame origin, expressed in H's
  // frame (world_R_partner_frame, world positions of both frames' origins).
  bool add_mutual(int partner_frame, int robot_frame, const Eigen::Matrix3d& world_R_partner,
                  const Eigen::Vector3d& world_p_partner, const Eigen::Vector3d& world_p_robot,
                  const ContactCompliance& compliance = {}, int wrench_site = -1) noexcept {
    Contact c;
    c.kind = ContactKind::kMutual;
    c.partner_frame = partner_frame;
    c.robot_frame = robot_frame;
    c.partner_offset_m = world_R_partner.transpose() * (world_p_robot - world_p_partner);
    c.compliance = compliance;
    c.robot_wrench_site = wrench_site;
    return add(c);
  }
  // Two of R's frames held to each other from now on (world rotation of the second, world
  // positions of both frames' origins): the second's point at the first's origin is fixed in it.
  bool add_robot_loop(int robot_frame, int loop_frame, const Eigen::Matrix3d& world_R_loop,
                      const Eigen::Vector3d& world_p_loop,
                      const Eigen::Vector3d& world_p_robot) noexcept {
    Contact c;
    c.kind = ContactKind::kRobotLoop;
    c.robot_frame = robot_frame;
    c.loop_frame = loop_frame;
    c.loop_offset_m = world_R_loop.transpose() * (world_p_robot - world_p_loop);
    return add(c);
  }
  void clear() noexcept { count_ = 0; }
  int count() const noexcept { return count_; }
  int rows() const noexcept { return 6 * count_; }
  const Contact& operator[](int i) const noexcept { return contacts_[i]; }

 private:
  std::array<Contact, kMaxContacts> contacts_{};
  int count_ = 0;
};

}  // namespace pact::firmware
