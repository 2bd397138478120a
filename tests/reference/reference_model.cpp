#include "reference_model.hpp"

#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <utility>

namespace pact::reference {

namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Quaterniond quat(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  const double norm = quat.norm();
  if (!(norm > 1e-12)) throw std::runtime_error("invalid (zero) quaternion in URDF pose");
  quat.coeffs() /= norm;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = quat.toRotationMatrix();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

// Featherstone spatial algebra, motion vectors [angular; linear], force vectors [moment; force].
Matrix6d CrossMotion(const Vector6d& v) {
  Matrix6d x = Matrix6d::Zero();
  x.topLeftCorner<3, 3>() = Skew(v.head<3>());
  x.bottomLeftCorner<3, 3>() = Skew(v.tail<3>());
  x.bottomRightCorner<3, 3>() = Skew(v.head<3>());
  return x;
}

Matrix6d CrossForce(const Vector6d& v) {
  return -CrossMotion(v).transpose();
}

// Plücker transform for motion vectors from parent coordinates to child coordinates, given the
// pose of the child frame in the parent frame (parent_T_child).
Matrix6d MotionTransformParentToChild(const Eigen::Isometry3d& parent_T_child) {
  const Eigen::Matrix3d e = parent_T_child.linear().transpose();  // child_R_parent
  const Eigen::Vector3d r = parent_T_child.translation();         // child origin in parent
  Matrix6d x = Matrix6d::Zero();
  x.topLeftCorner<3, 3>() = e;
  x.bottomLeftCorner<3, 3>() = -e * Skew(r);
  x.bottomRightCorner<3, 3>() = e;
  return x;
}

}  // namespace

struct ReferenceModel::Impl {
  enum class Kind { kRoot, kFixed, kActuated };

  struct Body {
    std::string name;
    int parent = -1;
    Kind kind = Kind::kRoot;
    int joint_index = -1;  // index into s for actuated bodies
    std::string joint_name;
    // Actuated: parent_T_child = origin * Rot(axis, s). Fixed/locked: parent_T_child = origin.
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();  // unit axis in joint (= child) frame
    double mass = 0.0;
    Eigen::Vector3d com = Eigen::Vector3d::Zero();          // in link frame
    Eigen::Matrix3d inertia_com = Eigen::Matrix3d::Zero();  // about CoM, link axes
    Matrix6d spatial_inertia = Matrix6d::Zero();            // about link origin, link axes
  };

  // World-frame classical motion of a link: origin velocity/acceleration, angular velocity and
  // angular acceleration (the accelerations at dnu = 0).
  struct LinkMotion {
    Eigen::Vector3d omega = Eigen::Vector3d::Zero();
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    Eigen::Vector3d domega = Eigen::Vector3d::Zero();
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
  };

  std::string path;
  std::vector<Body> bodies;  // topological order, bodies[0] is the base
  std::map<std::string, int> body_index;
  int n = 0;
  double mass = 0.0;

  int nv() const { return n + 6; }

  int FindBody(const std::string& link) const {
    const auto it = body_index.find(link);
    if (it == body_index.end()) {
      throw std::runtime_error("ReferenceModel(" + path + "): unknown link '" + link + "'");
    }
    return it->second;
  }

  void CheckConfiguration(const Configuration& q) const {
    if (q.joint_positions_rad.size() != n) {
      throw std::runtime_error("ReferenceModel(" + path + "): joint_positions_rad has size " +
                               std::to_string(q.joint_positions_rad.size()) + ", expected " +
                               std::to_string(n));
    }
    if (!q.base_position_m.allFinite() || !q.base_rotation.allFinite() ||
        !q.joint_positions_rad.allFinite()) {
      throw std::runtime_error("ReferenceModel(" + path + "): configuration is not finite");
    }
  }

  void CheckVelocity(const Eigen::VectorXd& v, const char* what) const {
    if (v.size() != nv()) {
      throw std::runtime_error("ReferenceModel(" + path + "): " + what + " has size " +
                               std::to_string(v.size()) + ", expected " + std::to_string(nv()));
    }
  }

  Eigen::Isometry3d ParentToChild(const Body& b, const Configuration& q) const {
    if (b.kind != Kind::kActuated) return b.origin;
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    motion.linear() = Eigen::AngleAxisd(q.joint_positions_rad[b.joint_index], b.axis).matrix();
    return b.origin * motion;
  }

  // Forward kinematics: world_T_link for every link.
  std::vector<Eigen::Isometry3d> Poses(const Configuration& q) const {
    CheckConfiguration(q);
    std::vector<Eigen::Isometry3d> poses(bodies.size());
    poses[0] = Eigen::Isometry3d::Identity();
    poses[0].linear() = q.base_rotation;
    poses[0].translation() = q.base_position_m;
    for (size_t i = 1; i < bodies.size(); ++i) {
      poses[i] = poses[bodies[i].parent] * ParentToChild(bodies[i], q);
    }
    return poses;
  }

  // Geometric 6 x nv Jacobian of a point (world coordinates) rigidly attached to link i:
  // rows [linear velocity of the point; angular velocity of the link].
  Eigen::MatrixXd PointJacobian(const std::vector<Eigen::Isometry3d>& poses, int i,
                                const Eigen::Vector3d& point) const {
    Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(6, nv());
    jac.block<3, 3>(0, 0).setIdentity();
    jac.block<3, 3>(0, 3) = -Skew(point - poses[0].translation());
    jac.block<3, 3>(3, 3).setIdentity();
    for (int j = i; j > 0; j = bodies[j].parent) {
      const Body& b = bodies[j];
      if (b.kind != Kind::kActuated) continue;
      // Child frame origin lies on the joint axis (revolute joint, child = joint frame rotated).
      const Eigen::Vector3d axis = poses[j].linear() * b.axis;
      const Eigen::Vector3d origin = poses[j].translation();
      jac.block<3, 1>(0, 6 + b.joint_index) = axis.cross(point - origin);
      jac.block<3, 1>(3, 6 + b.joint_index) = axis;
    }
    return jac;
  }

  // Recursive world-frame classical velocities and accelerations (at dnu = 0) of link origins.
  std::vector<LinkMotion> Motions(const std::vector<Eigen::Isometry3d>& poses,
                                  const Eigen::VectorXd& nu) const {
    std::vector<LinkMotion> m(bodies.size());
    m[0].v = nu.segment<3>(0);
    m[0].omega = nu.segment<3>(3);
    for (size_t i = 1; i < bodies.size(); ++i) {
      const Body& b = bodies[i];
      const LinkMotion& p = m[b.parent];
      LinkMotion& c = m[i];
      const Eigen::Vector3d r = poses[i].translation() - poses[b.parent].translation();
      Eigen::Vector3d joint_omega = Eigen::Vector3d::Zero();
      if (b.kind == Kind::kActuated) {
        joint_omega = poses[i].linear() * b.axis * nu[6 + b.joint_index];
      }
      c.omega = p.omega + joint_omega;
      c.v = p.v + p.omega.cross(r);
      c.domega = p.domega + p.omega.cross(joint_omega);
      c.a = p.a + p.domega.cross(r) + p.omega.cross(p.omega.cross(r));
    }
    return m;
  }

  Eigen::Matrix3d WorldInertia(const std::vector<Eigen::Isometry3d>& poses, int i) const {
    const Eigen::Matrix3d& r = poses[i].linear();
    return r * bodies[i].inertia_com * r.transpose();
  }

  Eigen::MatrixXd MassMatrix(const Configuration& q) const {
    const auto poses = Poses(q);
    Eigen::MatrixXd mm = Eigen::MatrixXd::Zero(nv(), nv());
    for (size_t i = 0; i < bodies.size(); ++i) {
      const Body& b = bodies[i];
      if (b.mass == 0.0 && b.inertia_com.isZero(0.0)) continue;
      const Eigen::MatrixXd jac = PointJacobian(poses, static_cast<int>(i), poses[i] * b.com);
      const Eigen::MatrixXd jv = jac.topRows<3>();
      const Eigen::MatrixXd jw = jac.bottomRows<3>();
      mm += b.mass * jv.transpose() * jv + jw.transpose() * WorldInertia(poses, i) * jw;
    }
    return 0.5 * (mm + mm.transpose());
  }

  // Featherstone RNEA in body-local coordinates. The floating base is converted from the mixed
  // representation to the body-fixed spatial velocity/acceleration of the base and back.
  Eigen::VectorXd Rnea(const Configuration& q, const Eigen::VectorXd& nu,
                       const Eigen::VectorXd& dnu, bool with_gravity) const {
    CheckConfiguration(q);
    CheckVelocity(nu, "nu");
    CheckVelocity(dnu, "dnu");
    const Eigen::Matrix3d rb = q.base_rotation;
    const Eigen::Vector3d dp = nu.segment<3>(0);
    const Eigen::Vector3d omega = nu.segment<3>(3);
    const Eigen::Vector3d ddp = dnu.segment<3>(0);
    const Eigen::Vector3d domega = dnu.segment<3>(3);

    const size_t nb = bodies.size();
    std::vector<Vector6d> v(nb), a(nb), f(nb);
    std::vector<Matrix6d> x(nb);  // child_X_parent
    std::vector<Vector6d> s(nb, Vector6d::Zero());

    // Base: body-fixed spatial velocity and its time derivative, base coordinates.
    v[0] << rb.transpose() * omega, rb.transpose() * dp;
    a[0] << rb.transpose() * domega, rb.transpose() * (ddp - omega.cross(dp));
    if (with_gravity) a[0].tail<3>() -= rb.transpose() * kGravity;  // fictitious acceleration
    x[0].setIdentity();

    for (size_t i = 1; i < nb; ++i) {
      const Body& b = bodies[i];
      x[i] = MotionTransformParentToChild(ParentToChild(b, q));
      v[i] = x[i] * v[b.parent];
      a[i] = x[i] * a[b.parent];
      if (b.kind == Kind::kActuated) {
        s[i].head<3>() = b.axis;
        const double qd = nu[6 + b.joint_index];
        const double qdd = dnu[6 + b.joint_index];
        v[i] += s[i] * qd;
        a[i] += s[i] * qdd + CrossMotion(v[i]) * (s[i] * qd);
      }
    }
    for (size_t i = 0; i < nb; ++i) {
      const Matrix6d& inertia = bodies[i].spatial_inertia;
      f[i] = inertia * a[i] + CrossForce(v[i]) * (inertia * v[i]);
    }
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(nv());
    for (size_t i = nb - 1; i >= 1; --i) {
      const Body& b = bodies[i];
      if (b.kind == Kind::kActuated) tau[6 + b.joint_index] = s[i].dot(f[i]);
      f[b.parent] += x[i].transpose() * f[i];
    }
    // Base wrench in base coordinates [moment about base origin; force] -> mixed (world).
    tau.segment<3>(0) = rb * f[0].tail<3>();
    tau.segment<3>(3) = rb * f[0].head<3>();
    return tau;
  }

  Eigen::Vector3d Com(const std::vector<Eigen::Isometry3d>& poses) const {
    if (!(mass > 0.0)) {
      throw std::runtime_error("ReferenceModel(" + path + "): total mass is zero, CoM undefined");
    }
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < bodies.size(); ++i) c += bodies[i].mass * (poses[i] * bodies[i].com);
    return c / mass;
  }

  Eigen::MatrixXd Cmm(const Configuration& q) const {
    const auto poses = Poses(q);
    const Eigen::Vector3d c = Com(poses);
    Eigen::MatrixXd cmm = Eigen::MatrixXd::Zero(6, nv());
    for (size_t i = 0; i < bodies.size(); ++i) {
      const Body& b = bodies[i];
      if (b.mass == 0.0 && b.inertia_com.isZero(0.0)) continue;
      const Eigen::Vector3d ci = poses[i] * b.com;
      const Eigen::MatrixXd jac = PointJacobian(poses, static_cast<int>(i), ci);
      const Eigen::MatrixXd jv = jac.topRows<3>();
      cmm.topRows<3>() += b.mass * jv;
      cmm.bottomRows<3>() +=
          b.mass * Skew(ci - c) * jv + WorldInertia(poses, i) * jac.bottomRows<3>();
    }
    return cmm;
  }
};

ReferenceModel::ReferenceModel(const std::string& urdf_path, const std::string& base_link,
                               const std::vector<std::string>& actuated_joints,
                               const std::map<std::string, double>& locked_positions)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = urdf_path;
  const std::string where = "ReferenceModel(" + urdf_path + "): ";
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(urdf_path);
  if (!model) throw std::runtime_error(where + "failed to parse URDF file");
  const urdf::LinkConstSharedPtr base = model->getLink(base_link);
  if (!base) throw std::runtime_error(where + "base link '" + base_link + "' not found");

  // Validate joint names.
  std::map<std::string, int> actuated_index;
  for (size_t k = 0; k < actuated_joints.size(); ++k) {
    const std::string& name = actuated_joints[k];
    const urdf::JointConstSharedPtr joint = model->getJoint(name);
    if (!joint) throw std::runtime_error(where + "unknown actuated joint '" + name + "'");
    if (joint->type != urdf::Joint::REVOLUTE && joint->type != urdf::Joint::CONTINUOUS) {
      throw std::runtime_error(where + "actuated joint '" + name +
                               "' is not revolute or continuous");
    }
    if (!actuated_index.emplace(name, static_cast<int>(k)).second) {
      throw std::runtime_error(where + "actuated joint '" + name + "' listed twice");
    }
  }
  for (const auto& [name, value] : locked_positions) {
    const urdf::JointConstSharedPtr joint = model->getJoint(name);
    if (!joint) throw std::runtime_error(where + "unknown locked joint '" + name + "'");
    if (actuated_index.count(name)) {
      throw std::runtime_error(where + "joint '" + name + "' is both actuated and locked");
    }
    if (joint->type != urdf::Joint::REVOLUTE && joint->type != urdf::Joint::CONTINUOUS &&
        joint->type != urdf::Joint::PRISMATIC) {
      throw std::runtime_error(where + "locked joint '" + name +
                               "' is not revolute, continuous or prismatic");
    }
    if (!std::isfinite(value)) {
      throw std::runtime_error(where + "locked position of joint '" + name + "' is not finite");
    }
  }
  m.n = static_cast<int>(actuated_joints.size());

  // Motion of a joint held at a locked position (rad or m): parent_T_child = origin * motion.
  auto locked_motion = [&](const urdf::Joint& joint) {
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (joint.type == urdf::Joint::FIXED) return motion;
    const Eigen::Vector3d axis = Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z);
    if (!(axis.norm() > 1e-12)) {
      throw std::runtime_error(where + "joint '" + joint.name + "' has a zero axis");
    }
    const auto lock = locked_positions.find(joint.name);
    const double value = lock == locked_positions.end() ? 0.0 : lock->second;
    if (joint.type == urdf::Joint::PRISMATIC) {
      motion.translation() = axis.normalized() * value;
    } else if (joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS) {
      motion.linear() = Eigen::AngleAxisd(value, axis.normalized()).matrix();
    } else {
      throw std::runtime_error(where + "joint '" + joint.name +
                               "' has an unsupported type (floating/planar/unknown)");
    }
    return motion;
  };

  // Depth-first walk of the whole tree from the base, which need not be the URDF's root;
  // parents always precede children. A link reached from its URDF child (up towards the root)
  // hangs off that child through the inverse of the joint's transform; only joints that do not
  // move (fixed or locked) may be crossed that way.
  struct Pending {
    urdf::LinkConstSharedPtr link;
    int parent;
    urdf::JointConstSharedPtr upward;  // the joint crossed towards the root, or null
  };
  std::vector<Pending> stack{{base, -1, nullptr}};
  std::set<std::string> seen_actuated;
  while (!stack.empty()) {
    const auto [link, parent, upward] = stack.back();
    stack.pop_back();
    Impl::Body b;
    b.name = link->name;
    b.parent = parent;
    if (upward) {
      if (actuated_index.count(upward->name)) {
        throw std::runtime_error(where + "actuated joint '" + upward->name +
                                 "' lies between the base and the URDF root");
      }
      b.joint_name = upward->name;
      b.kind = Impl::Kind::kFixed;
      b.origin =
          (ToIsometry(upward->parent_to_joint_origin_transform) * locked_motion(*upward)).inverse();
    } else if (parent >= 0) {
      const urdf::JointConstSharedPtr joint = link->parent_joint;
      if (!joint) throw std::runtime_error(where + "link '" + link->name + "' has no parent joint");
      b.joint_name = joint->name;
      b.origin = ToIsometry(joint->parent_to_joint_origin_transform);
      const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
      const auto act = actuated_index.find(joint->name);
      switch (joint->type) {
        case urdf::Joint::FIXED:
          b.kind = Impl::Kind::kFixed;
          break;
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
        case urdf::Joint::PRISMATIC: {
          if (!(axis.norm() > 1e-12)) {
            throw std::runtime_error(where + "joint '" + joint->name + "' has a zero axis");
          }
          b.axis = axis.normalized();
          if (act != actuated_index.end()) {
            b.kind = Impl::Kind::kActuated;
            b.joint_index = act->second;
            seen_actuated.insert(joint->name);
          } else {
            b.kind = Impl::Kind::kFixed;
            const auto lock = locked_positions.find(joint->name);
            const double value = lock == locked_positions.end() ? 0.0 : lock->second;
            Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
            if (joint->type == urdf::Joint::PRISMATIC) {
              motion.translation() = b.axis * value;
            } else {
              motion.linear() = Eigen::AngleAxisd(value, b.axis).matrix();
            }
            b.origin = b.origin * motion;
          }
          break;
        }
        default:
          throw std::runtime_error(where + "joint '" + joint->name +
                                   "' has an unsupported type (floating/planar/unknown)");
      }
    }
    if (link->inertial) {
      const urdf::Inertial& in = *link->inertial;
      if (!(in.mass >= 0.0) || !std::isfinite(in.mass)) {
        throw std::runtime_error(where + "link '" + link->name + "' has an invalid mass");
      }
      const Eigen::Isometry3d frame = ToIsometry(in.origin);
      Eigen::Matrix3d inertia;
      inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      if (!inertia.allFinite()) {
        throw std::runtime_error(where + "link '" + link->name + "' has a non-finite inertia");
      }
      b.mass = in.mass;
      b.com = frame.translation();
      b.inertia_com = frame.linear() * inertia * frame.linear().transpose();
    }
    const Eigen::Matrix3d cx = Skew(b.com);
    b.spatial_inertia.topLeftCorner<3, 3>() = b.inertia_com + b.mass * cx * cx.transpose();
    b.spatial_inertia.topRightCorner<3, 3>() = b.mass * cx;
    b.spatial_inertia.bottomLeftCorner<3, 3>() = b.mass * cx.transpose();
    b.spatial_inertia.bottomRightCorner<3, 3>() = b.mass * Eigen::Matrix3d::Identity();
    m.mass += b.mass;

    const int index = static_cast<int>(m.bodies.size());
    if (!m.body_index.emplace(b.name, index).second) {
      throw std::runtime_error(where + "duplicate link '" + b.name + "'");
    }
    m.bodies.push_back(std::move(b));
    // Reached downward: its parent is already walked. Reached upward (or the base): walk its
    // parent too, and every child but the one it was reached from.
    const bool downward = parent >= 0 && !upward;
    if (!downward && link->parent_joint) {
      stack.push_back(
          {model->getLink(link->parent_joint->parent_link_name), index, link->parent_joint});
    }
    for (auto it = link->child_links.rbegin(); it != link->child_links.rend(); ++it) {
      if (upward && (*it)->parent_joint == upward) continue;
      stack.push_back({*it, index, nullptr});
    }
  }
  for (const std::string& name : actuated_joints) {
    if (!seen_actuated.count(name)) {
      throw std::runtime_error(where + "actuated joint '" + name +
                               "' is not part of the tree rooted at '" + base_link + "'");
    }
  }
}

ReferenceModel::~ReferenceModel() = default;

int ReferenceModel::dof() const {
  return impl_->n;
}

double ReferenceModel::total_mass() const {
  return impl_->mass;
}

Eigen::Isometry3d ReferenceModel::frame_pose(const Configuration& q,
                                             const std::string& link) const {
  const int i = impl_->FindBody(link);
  return impl_->Poses(q)[i];
}

Eigen::MatrixXd ReferenceModel::frame_jacobian(const Configuration& q,
                                               const std::string& link) const {
  const int i = impl_->FindBody(link);
  const auto poses = impl_->Poses(q);
  return impl_->PointJacobian(poses, i, poses[i].translation());
}

Eigen::Matrix<double, 6, 1> ReferenceModel::frame_bias(const Configuration& q,
                                                       const Eigen::VectorXd& nu,
                                                       const std::string& link) const {
  const int i = impl_->FindBody(link);
  impl_->CheckVelocity(nu, "nu");
  const auto poses = impl_->Poses(q);
  const auto motions = impl_->Motions(poses, nu);
  Vector6d bias;
  bias << motions[i].a, motions[i].domega;
  return bias;
}

Eigen::MatrixXd ReferenceModel::mass_matrix(const Configuration& q) const {
  return impl_->MassMatrix(q);
}

Eigen::VectorXd ReferenceModel::inverse_dynamics(const Configuration& q, const Eigen::VectorXd& nu,
                                                 const Eigen::VectorXd& dnu) const {
  return impl_->Rnea(q, nu, dnu, true);
}

Eigen::VectorXd ReferenceModel::bias_forces(const Configuration& q,
                                            const Eigen::VectorXd& nu) const {
  return impl_->Rnea(q, nu, Eigen::VectorXd::Zero(impl_->nv()), true);
}

Eigen::VectorXd ReferenceModel::gravity_forces(const Configuration& q) const {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(impl_->nv());
  return impl_->Rnea(q, zero, zero, true);
}

Eigen::Vector3d ReferenceModel::com_position(const Configuration& q) const {
  return impl_->Com(impl_->Poses(q));
}

Eigen::MatrixXd ReferenceModel::com_jacobian(const Configuration& q) const {
  const auto poses = impl_->Poses(q);
  impl_->Com(poses);  // validates the total mass
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(3, impl_->nv());
  for (size_t i = 0; i < impl_->bodies.size(); ++i) {
    const auto& b = impl_->bodies[i];
    if (b.mass == 0.0) continue;
    jac += b.mass * impl_->PointJacobian(poses, static_cast<int>(i), poses[i] * b.com).topRows<3>();
  }
  return jac / impl_->mass;
}

Eigen::MatrixXd ReferenceModel::centroidal_momentum_matrix(const Configuration& q) const {
  return impl_->Cmm(q);
}

Eigen::Matrix<double, 6, 1> ReferenceModel::centroidal_momentum(const Configuration& q,
                                                                const Eigen::VectorXd& nu) const {
  impl_->CheckVelocity(nu, "nu");
  return impl_->Cmm(q) * nu;
}

Eigen::Matrix<double, 6, 1> ReferenceModel::centroidal_bias(const Configuration& q,
                                                            const Eigen::VectorXd& nu) const {
  impl_->CheckVelocity(nu, "nu");
  const auto poses = impl_->Poses(q);
  const auto motions = impl_->Motions(poses, nu);
  const Eigen::Vector3d c = impl_->Com(poses);
  Vector6d bias = Vector6d::Zero();
  for (size_t i = 0; i < impl_->bodies.size(); ++i) {
    const auto& b = impl_->bodies[i];
    const auto& mo = motions[i];
    const Eigen::Vector3d r = poses[i].linear() * b.com;  // link origin -> CoM, world
    const Eigen::Vector3d ci = poses[i].translation() + r;
    const Eigen::Vector3d a_ci = mo.a + mo.domega.cross(r) + mo.omega.cross(mo.omega.cross(r));
    const Eigen::Matrix3d inertia = impl_->WorldInertia(poses, static_cast<int>(i));
    bias.head<3>() += b.mass * a_ci;
    bias.tail<3>() +=
        (ci - c).cross(b.mass * a_ci) + inertia * mo.domega + mo.omega.cross(inertia * mo.omega);
  }
  return bias;
}

}  // namespace pact::reference
