// The active contacts of the two-agent system: a fixed-capacity set chosen per controller state.
// Each contact is a rigid 6-D constraint (design note, section 2).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

namespace pact::firmware {

enum class ContactKind : std::uint8_t {
  kPartnerEnvironment = 0,  // a frame of the partner H fixed in the world
  kRobotEnvironment = 1,    // a frame of the robot R fixed in the world
  kMutual = 2,              // a frame of H held rigidly to a frame of R (the bar)
};

struct Contact {
  ContactKind kind = ContactKind::kRobotEnvironment;
  int partner_frame = -1;  // H's frame index (environment or mutual contacts)
  int robot_frame = -1;    // R's frame index (environment or mutual contacts)
  // Mutual contacts: the point of H's hand that coincides with R's contact-frame origin,
  // in H's frame coordinates; fixed when the grasp is made, so both sides share an origin
  // and move with equal velocities (X = I holds exactly, design note section 2).
  Eigen::Vector3d partner_offset_m = Eigen::Vector3d::Zero();

  bool involves_partner() const noexcept { return kind != ContactKind::kRobotEnvironment; }
  bool involves_robot() const noexcept { return kind != ContactKind::kPartnerEnvironment; }
};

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
    return add(Contact{ContactKind::kPartnerEnvironment, frame, -1, Eigen::Vector3d::Zero()});
  }
  bool add_robot_environment(int frame) noexcept {
    return add(Contact{ContactKind::kRobotEnvironment, -1, frame, Eigen::Vector3d::Zero()});
  }
  // The grasp is made now: H's contact point is placed at R's frame origin, expressed in H's
  // frame (world_R_partner_frame, world positions of both frames' origins).
  bool add_mutual(int partner_frame, int robot_frame, const Eigen::Matrix3d& world_R_partner,
                  const Eigen::Vector3d& world_p_partner,
                  const Eigen::Vector3d& world_p_robot) noexcept {
    return add(Contact{ContactKind::kMutual, partner_frame, robot_frame,
                       world_R_partner.transpose() * (world_p_robot - world_p_partner)});
  }
  void clear() noexcept { count_ = 0; }
  // Drops every robot environment contact (the state machine swaps chair for feet).
  void remove_robot_environment() noexcept {
    int kept = 0;
    for (int i = 0; i < count_; ++i) {
      if (contacts_[i].kind != ContactKind::kRobotEnvironment) contacts_[kept++] = contacts_[i];
    }
    count_ = kept;
  }
  int count() const noexcept { return count_; }
  int rows() const noexcept { return 6 * count_; }
  const Contact& operator[](int i) const noexcept { return contacts_[i]; }

 private:
  std::array<Contact, kMaxContacts> contacts_{};
  int count_ = 0;
};

}  // namespace pact::firmware
