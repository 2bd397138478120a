#include "reduced_tree.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

namespace pact::codegen {
namespace {

// urdfdom reports why a file does not parse through console_bridge; keep the last error so the
// generator's one message can say it.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) last_error = text;
  }
  std::string last_error;
};

// Round-off in URDF figures (2.2e-16 for 0, 0.99999999999999978 for 1) hides zeros and unit
// entries that the generated code skips; snap them.
double snap(double x) {
  constexpr double kTol = 1e-12;
  if (std::abs(x) < kTol) return 0.0;
  if (std::abs(x - 1.0) < kTol) return 1.0;
  if (std::abs(x + 1.0) < kTol) return -1.0;
  return x;
}

RigidTransform snapped(RigidTransform t) {
  t.R = t.R.unaryExpr(&snap);
  t.p = t.p.unaryExpr(&snap);
  return t;
}

RigidTransform from_pose(const urdf::Pose& pose) {
  RigidTransform t;
  const Eigen::Quaterniond q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  t.R = q.normalized().toRotationMatrix();
  t.p = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

Eigen::Vector3d vec(const urdf::Vector3& v) {
  return Eigen::Vector3d(v.x, v.y, v.z);
}

// A rotation whose z axis is the given unit axis: the joint-aligned frame.
Eigen::Matrix3d align_z_with(const Eigen::Vector3d& a) {
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  if ((a - z).norm() < 1e-12) return Eigen::Matrix3d::Identity();
  if ((a + z).norm() < 1e-12) return Eigen::Vector3d(1, -1, -1).asDiagonal();
  const Eigen::Vector3d k = z.cross(a).normalized();
  const double angle = std::acos(std::clamp(a.z(), -1.0, 1.0));
  return Eigen::AngleAxisd(angle, k).toRotationMatrix().unaryExpr(&snap);
}

class Reducer {
 public:
  Reducer(const Description& d, const urdf::ModelInterface& m) : d_(d), model_(m) {}

  ReducedTree run() {
    check_single_parents();
    for (std::size_t j = 0; j < d_.joints.size(); ++j) {
      const auto joint = model_.getJoint(d_.joints[j]);
      if (!joint) fail_desc("joint '" + d_.joints[j] + "' is not in the URDF");
      if (joint->type != urdf::Joint::REVOLUTE && joint->type != urdf::Joint::CONTINUOUS) {
        fail_urdf("joint '" + d_.joints[j] + "' is actuated but neither revolute nor continuous");
      }
      actuated_[d_.joints[j]] = static_cast<int>(j);
    }
    for (const auto& [name, value] : d_.locked_position) {
      (void)value;
      if (!model_.getJoint(name)) fail_desc("locked joint '" + name + "' is not in the URDF");
      if (actuated_.count(name)) fail_desc("joint '" + name + "' is both actuated and locked");
    }
    for (const auto& f : d_.frames) {
      if (!model_.getLink(f)) fail_desc("frame '" + f + "' is not a link of the URDF");
    }
    for (const auto& c : d_.collide) {
      if (!model_.getLink(c)) fail_desc("collide link '" + c + "' is not a link of the URDF");
    }
    const auto root = model_.getRoot();
    if (!root) fail_urdf("no root link");
    if (root->name != d_.base_link) {
      fail_desc("base '" + d_.base_link + "' is not the URDF's root link ('" + root->name +
                "'); the floating base must be the root");
    }
    tree_.urdf_name = model_.getName();
    tree_.bodies.resize(d_.joints.size() + 1);
    tree_.bodies[0].link = root->name;
    mass_.assign(tree_.bodies.size(), MassSum{});
    frame_found_.assign(d_.frames.size(), false);
    tree_.frames.resize(d_.frames.size());
    tree_.topological.push_back(0);
    visit(*root, 0, RigidTransform{});
    finish();
    return tree_;
  }

 private:
  struct MassSum {
    double m = 0;
    Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
    Eigen::Matrix3d inertia_about_origin = Eigen::Matrix3d::Zero();
  };

  [[noreturn]] void fail_urdf(const std::string& what) const {
    throw std::runtime_error(d_.urdf_path + ": " + what);
  }
  [[noreturn]] void fail_desc(const std::string& what) const {
    throw std::runtime_error(d_.path + ": " + what);
  }

  // urdfdom accepts a link that is the child of two joints (a closed loop) and then builds a
  // cyclic tree; refuse it before walking the tree.
  void check_single_parents() const {
    std::map<std::string, std::string> parent_joint;
    for (const auto& [name, joint] : model_.joints_) {
      const auto [it, fresh] = parent_joint.emplace(joint->child_link_name, name);
      if (!fresh) {
        fail_urdf("kinematic loop: link '" + joint->child_link_name +
                  "' is the child of two joints ('" + it->second + "' and '" + name + "')");
      }
    }
  }

  // body_X_link: the link's URDF frame in the joint-aligned frame of the body it is merged into.
  void visit(const urdf::Link& link, int body, const RigidTransform& body_X_link) {
    tree_.bodies[body].links.push_back(link.name);
    add_inertial(link, body, body_X_link);
    add_collisions(link, body, body_X_link);
    for (std::size_t f = 0; f < d_.frames.size(); ++f) {
      if (d_.frames[f] == link.name) {
        tree_.frames[f] = Frame{link.name, body, snapped(body_X_link)};
        frame_found_[f] = true;
      }
    }
    for (const auto& joint : link.child_joints) {
      const auto child = model_.getLink(joint->child_link_name);
      const RigidTransform body_X_joint =
          body_X_link * from_pose(joint->parent_to_joint_origin_transform);
      const auto act = actuated_.find(joint->name);
      if (act != actuated_.end()) {
        const int k = act->second + 1;
        Eigen::Vector3d axis = vec(joint->axis).unaryExpr(&snap);
        if (axis.norm() < 1e-9) fail_urdf("joint '" + joint->name + "' has a zero axis");
        axis = axis.normalized().unaryExpr(&snap);
        const Eigen::Matrix3d align = align_z_with(axis);
        Body& b = tree_.bodies[k];
        b.link = child->name;
        b.joint = joint->name;
        b.parent = body;
        b.parent_X_body = snapped(body_X_joint * RigidTransform{align, Eigen::Vector3d::Zero()});
        if (joint->type == urdf::Joint::CONTINUOUS || !joint->limits) {
          b.lower_rad = -std::numeric_limits<double>::infinity();
          b.upper_rad = std::numeric_limits<double>::infinity();
        } else {
          b.lower_rad = joint->limits->lower;
          b.upper_rad = joint->limits->upper;
        }
        if (joint->limits) {
          b.effort_Nm = joint->limits->effort;
          b.velocity_rad_s = joint->limits->velocity;
        }
        tree_.topological.push_back(k);
        visit(*child, k, RigidTransform{align.transpose(), Eigen::Vector3d::Zero()});
      } else {
        visit(*child, body, body_X_joint * locked_displacement(*joint));
      }
    }
  }

  RigidTransform locked_displacement(const urdf::Joint& joint) const {
    const auto it = d_.locked_position.find(joint.name);
    const double value = it == d_.locked_position.end() ? 0.0 : it->second;
    RigidTransform t;
    switch (joint.type) {
      case urdf::Joint::FIXED:
        break;
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
        t.R = Eigen::AngleAxisd(value, vec(joint.axis).normalized()).toRotationMatrix();
        break;
      case urdf::Joint::PRISMATIC:
        t.p = value * vec(joint.axis).normalized();
        break;
      default:
        fail_urdf("joint '" + joint.name + "' is floating or planar, which pact cannot lock");
    }
    return t;
  }

  void add_inertial(const urdf::Link& link, int body, const RigidTransform& body_X_link) {
    if (!link.inertial) return;
    const auto& in = *link.inertial;
    if (!(in.mass >= 0.0) || !std::isfinite(in.mass)) {
      fail_urdf("link '" + link.name + "': <mass> must be a finite non-negative number");
    }
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    if (in.mass > 0.0) {
      const Eigen::Vector3d eig = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
      if (!(eig.minCoeff() > 0.0)) {
        fail_urdf("link '" + link.name + "': <inertia> is not positive definite (eigenvalues " +
                  std::to_string(eig(0)) + ", " + std::to_string(eig(1)) + ", " +
                  std::to_string(eig(2)) + ")");
      }
    }
    const RigidTransform body_X_com = body_X_link * from_pose(in.origin);
    const Eigen::Matrix3d I_body = body_X_com.R * I * body_X_com.R.transpose();
    const Eigen::Vector3d c = body_X_com.p;
    MassSum& s = mass_[body];
    s.m += in.mass;
    s.first_moment += in.mass * c;
    s.inertia_about_origin +=
        I_body + in.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  }

  void add_collisions(const urdf::Link& link, int body, const RigidTransform& body_X_link) {
    const bool wanted =
        std::find(d_.collide.begin(), d_.collide.end(), link.name) != d_.collide.end();
    if (!wanted) return;
    if (link.collision_array.empty()) {
      fail_urdf("link '" + link.name + "' is asked to collide but has no <collision>");
    }
    int primitives = 0;
    for (const auto& col : link.collision_array) {
      if (!col->geometry) continue;
      Collision c;
      c.link = link.name;
      c.body = body;
      c.body_X_shape = snapped(body_X_link * from_pose(col->origin));
      switch (col->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& box = static_cast<const urdf::Box&>(*col->geometry);
          c.shape = Shape::kBox;
          c.size_m = vec(box.dim);
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& cyl = static_cast<const urdf::Cylinder&>(*col->geometry);
          c.shape = Shape::kCylinder;
          c.size_m = Eigen::Vector3d(cyl.radius, cyl.length, 0.0);
          break;
        }
        case urdf::Geometry::SPHERE: {
          const auto& sph = static_cast<const urdf::Sphere&>(*col->geometry);
          c.shape = Shape::kSphere;
          c.size_m = Eigen::Vector3d(sph.radius, 0.0, 0.0);
          break;
        }
        default:
          continue;  // meshes are not simulated; at least one primitive is required below
      }
      if (!(c.size_m.minCoeff() >= 0.0) || !(c.size_m.maxCoeff() > 0.0)) {
        fail_urdf("link '" + link.name + "': collision shape has a non-positive size");
      }
      tree_.collisions.push_back(c);
      ++primitives;
    }
    if (primitives == 0) {
      fail_urdf("link '" + link.name +
                "' is asked to collide but its only collision geometry is a mesh; give it a box, "
                "cylinder or sphere");
    }
  }

  void finish() {
    for (std::size_t f = 0; f < d_.frames.size(); ++f) {
      if (!frame_found_[f]) fail_desc("frame '" + d_.frames[f] + "' is not below the base");
    }
    for (std::size_t b = 0; b < tree_.bodies.size(); ++b) {
      Body& body = tree_.bodies[b];
      if (b > 0 && body.joint.empty()) {
        fail_desc("joint '" + d_.joints[b - 1] + "' is not below the base link");
      }
      const MassSum& s = mass_[b];
      if (!(s.m > 0.0)) {
        std::string links;
        for (const auto& l : body.links) links += (links.empty() ? "" : ", ") + l;
        fail_urdf((b == 0 ? "the base" : "joint '" + body.joint + "'") + std::string(" moves ") +
                  "links of zero total mass (" + links + ")");
      }
      body.mass_kg = s.m;
      body.com_m = s.first_moment / s.m;
      const Eigen::Vector3d c = body.com_m;
      body.inertia_kgm2 = s.inertia_about_origin -
                          s.m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
      body.inertia_kgm2 = 0.5 * (body.inertia_kgm2 + body.inertia_kgm2.transpose()).eval();
      tree_.total_mass_kg += s.m;
    }
  }

  const Description& d_;
  const urdf::ModelInterface& model_;
  ReducedTree tree_;
  std::map<std::string, int> actuated_;
  std::vector<MassSum> mass_;
  std::vector<bool> frame_found_;
};

}  // namespace

ReducedTree reduce(const Description& d) {
  if (d.urdf_path.empty()) throw std::runtime_error(d.path + ": no 'urdf FILE' line");
  CapturedLog log;
  console_bridge::useOutputHandler(&log);
  const auto model = urdf::parseURDFFile(d.urdf_path);
  console_bridge::restorePreviousOutputHandler();
  if (!model) {
    throw std::runtime_error(d.urdf_path + ": cannot parse the URDF" +
                             (log.last_error.empty() ? "" : ": " + log.last_error));
  }
  return Reducer(d, *model).run();
}

}  // namespace pact::codegen
