#include "reduced_tree.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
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

// "%g": the short form that keeps small figures legible (1e-09, not 0.000000).
std::string fmt(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

const char* type_name(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "of unknown type";
  }
}

RigidTransform inverse(const RigidTransform& t) {
  return {t.R.transpose(), -(t.R.transpose() * t.p)};
}

// urdfdom keeps no line numbers. To point at an element as description errors do, find the
// line of its opening tag, <tag ... name="NAME" ...>, in the URDF's text (0: not found).
int line_of(const std::string& text, const std::string& tag, const std::string& name) {
  for (const char quote : {'"', '\''}) {
    const std::string needle = std::string("name=") + quote + name + quote;
    for (auto pos = text.find(needle); pos != std::string::npos; pos = text.find(needle, pos + 1)) {
      const auto open = text.rfind('<', pos);
      if (open == std::string::npos || text.find('>', open) < pos) continue;
      if (text.compare(open + 1, tag.size(), tag) != 0) continue;
      const char after = text[open + 1 + tag.size()];
      if (!std::isspace(static_cast<unsigned char>(after))) continue;
      return 1 + static_cast<int>(std::count(text.begin(), text.begin() + open, '\n'));
    }
  }
  return 0;
}

class Reducer {
 public:
  Reducer(const Description& d, const urdf::ModelInterface& m, const std::string& urdf_text)
      : d_(d), model_(m), urdf_text_(urdf_text) {}

  ReducedTree run() {
    check_single_parents();
    check_description();
    const auto base = model_.getLink(d_.base.name);
    tree_.urdf_name = model_.getName();
    tree_.bodies.resize(d_.joints.size() + 1);
    tree_.bodies[0].link = base->name;
    mass_.assign(tree_.bodies.size(), MassSum{});
    frame_found_.assign(d_.frames.size(), false);
    tree_.frames.resize(d_.frames.size());
    tree_.topological.push_back(0);
    visit(*base, 0, RigidTransform{}, nullptr);
    finish();
    return tree_;
  }

 private:
  struct MassSum {
    double m = 0;
    Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
    Eigen::Matrix3d inertia_about_origin = Eigen::Matrix3d::Zero();
  };

  // "<urdf>:<line>: " at the element's opening tag, or "<urdf>: " when it cannot be found.
  std::string urdf_where(const std::string& tag, const std::string& name) const {
    const int line = line_of(urdf_text_, tag, name);
    return d_.urdf_path + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": ";
  }
  [[noreturn]] void fail_urdf(const std::string& tag, const std::string& name,
                              const std::string& what) const {
    throw std::runtime_error(urdf_where(tag, name) + what);
  }
  [[noreturn]] void fail_desc(int line, const std::string& what) const {
    throw std::runtime_error(d_.where(line) + what);
  }

  // urdfdom accepts a link that is the child of two joints (a closed loop) and then builds a
  // cyclic tree; refuse it before walking the tree.
  void check_single_parents() const {
    std::map<std::string, std::string> parent_joint;
    for (const auto& [name, joint] : model_.joints_) {
      const auto [it, fresh] = parent_joint.emplace(joint->child_link_name, name);
      if (!fresh) {
        fail_urdf("joint", name,
                  "kinematic loop: link '" + joint->child_link_name +
                      "' is the child of two joints ('" + it->second + "' and '" + name + "')");
      }
    }
  }

  // Every name of the description against the URDF, blamed on the description's line.
  void check_description() {
    const std::string in_urdf = " in " + d_.urdf_path;
    for (std::size_t j = 0; j < d_.joints.size(); ++j) {
      const Named& named = d_.joints[j];
      const auto joint = model_.getJoint(named.name);
      if (!joint) fail_desc(named.line, "joint '" + named.name + "': no such joint" + in_urdf);
      if (joint->type != urdf::Joint::REVOLUTE && joint->type != urdf::Joint::CONTINUOUS) {
        fail_desc(named.line, "joint '" + named.name + "' is " + type_name(joint->type) + in_urdf +
                                  "; an actuated joint must be revolute or continuous");
      }
      actuated_[named.name] = static_cast<int>(j);
    }
    for (const auto& [name, lock] : d_.locks) {
      const auto joint = model_.getJoint(name);
      if (!joint) fail_desc(lock.line, "lock '" + name + "': no such joint" + in_urdf);
      const auto act = actuated_.find(name);
      if (act != actuated_.end()) {
        fail_desc(lock.line, "joint '" + name + "' is both locked and actuated (line " +
                                 std::to_string(d_.joints[act->second].line) + ")");
      }
      if (joint->type != urdf::Joint::REVOLUTE && joint->type != urdf::Joint::CONTINUOUS &&
          joint->type != urdf::Joint::PRISMATIC) {
        fail_desc(lock.line, "joint '" + name + "' is " + type_name(joint->type) + in_urdf +
                                 "; only revolute, continuous and prismatic joints can be locked");
      }
      if (joint->type != urdf::Joint::CONTINUOUS && joint->limits &&
          (lock.value < joint->limits->lower || lock.value > joint->limits->upper)) {
        fail_desc(lock.line, "lock value " + fmt(lock.value) + " of joint '" + name +
                                 "' is outside its limits [" + fmt(joint->limits->lower) + ", " +
                                 fmt(joint->limits->upper) + "]");
      }
    }
    auto check_links = [&](const std::vector<Named>& names, const std::string& key) {
      for (const Named& n : names) {
        if (!model_.getLink(n.name)) {
          fail_desc(n.line, key + " '" + n.name + "': no such link" + in_urdf);
        }
      }
    };
    check_links(d_.frames, "frame");
    check_links(d_.collide, "collide");
    check_links(d_.allow_inconsistent_inertia, "allow_inconsistent_inertia");
    if (!model_.getLink(d_.base.name)) {
      fail_desc(d_.base.line, "base '" + d_.base.name + "': no such link" + in_urdf);
    }
  }

  // body_X_link: the link's URDF frame in the joint-aligned frame of the body it is merged into.
  // The walk starts at the base and crosses each joint once, away from `came_through`: down to
  // the children and, when the base is not the URDF's root, up to the parent.
  void visit(const urdf::Link& link, int body, const RigidTransform& body_X_link,
             const urdf::Joint* came_through) {
    tree_.bodies[body].links.push_back(link.name);
    add_inertial(link, body, body_X_link);
    add_collisions(link, body, body_X_link);
    for (std::size_t f = 0; f < d_.frames.size(); ++f) {
      if (d_.frames[f].name == link.name) {
        tree_.frames[f] = Frame{link.name, body, snapped(body_X_link)};
        frame_found_[f] = true;
      }
    }
    for (const auto& joint : link.child_joints) {
      if (joint.get() == came_through) continue;
      const auto child = model_.getLink(joint->child_link_name);
      const RigidTransform body_X_joint =
          body_X_link * from_pose(joint->parent_to_joint_origin_transform);
      const auto act = actuated_.find(joint->name);
      if (act != actuated_.end()) {
        const int k = act->second + 1;
        Eigen::Vector3d axis = vec(joint->axis).unaryExpr(&snap);
        if (axis.norm() < 1e-9)
          fail_urdf("joint", joint->name, "joint '" + joint->name + "' has a zero axis");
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
        visit(*child, k, RigidTransform{align.transpose(), Eigen::Vector3d::Zero()}, joint.get());
      } else {
        visit(*child, body, body_X_joint * locked_displacement(*joint), joint.get());
      }
    }
    // A floating base below the URDF's root (a base_link, base_footprint or world root with
    // fixed joints down to the pelvis): the links above it are rigidly attached to it, so they
    // merge into the base body through the inverted joint transforms. An actuated joint there
    // would need its motion reversed; refusing it keeps every body's joint below its parent.
    if (link.parent_joint && link.parent_joint.get() != came_through) {
      const urdf::Joint& joint = *link.parent_joint;
      const auto act = actuated_.find(joint.name);
      if (act != actuated_.end()) {
        fail_desc(d_.joints[act->second].line,
                  "joint '" + joint.name + "' is above the base '" + d_.base.name +
                      "' (between it and the URDF's root '" + model_.getRoot()->name +
                      "'); every actuated joint must be below the floating base");
      }
      const RigidTransform parent_X_link =
          from_pose(joint.parent_to_joint_origin_transform) * locked_displacement(joint);
      visit(*model_.getLink(joint.parent_link_name), body, body_X_link * inverse(parent_X_link),
            &joint);
    }
  }

  // The constant motion of a joint that is not actuated, recorded for kLockedJoints when the
  // joint is movable. One left implicit is held at 0; if 0 is outside its limits that is most
  // likely an oversight (an elbow that cannot straighten), so it is warned about.
  RigidTransform locked_displacement(const urdf::Joint& joint) {
    if (joint.type == urdf::Joint::FIXED) return RigidTransform{};
    if (joint.type != urdf::Joint::REVOLUTE && joint.type != urdf::Joint::CONTINUOUS &&
        joint.type != urdf::Joint::PRISMATIC) {
      fail_urdf("joint", joint.name,
                "joint '" + joint.name + "' is " + type_name(joint.type) +
                    ", which pact can neither actuate nor lock");
    }
    if (vec(joint.axis).norm() < 1e-9) {
      fail_urdf("joint", joint.name, "joint '" + joint.name + "' has a zero axis");
    }
    const auto it = d_.locks.find(joint.name);
    const bool explicit_lock = it != d_.locks.end();
    const double value = explicit_lock ? it->second.value : 0.0;
    if (!explicit_lock && joint.type != urdf::Joint::CONTINUOUS && joint.limits &&
        (0.0 < joint.limits->lower || 0.0 > joint.limits->upper)) {
      tree_.warnings.push_back(urdf_where("joint", joint.name) + "joint '" + joint.name +
                               "' is neither actuated nor locked, so it is held at 0, outside its "
                               "limits [" +
                               fmt(joint.limits->lower) + ", " + fmt(joint.limits->upper) +
                               "]; add 'lock " + joint.name + " VALUE' to " + d_.path);
    }
    locked_[joint.name] = LockedJoint{joint.name, value, explicit_lock};
    RigidTransform t;
    if (joint.type == urdf::Joint::PRISMATIC) {
      t.p = value * vec(joint.axis).normalized();
    } else {
      t.R = Eigen::AngleAxisd(value, vec(joint.axis).normalized()).toRotationMatrix();
    }
    return t;
  }

  // Each link on its own may be a point mass (mass > 0, zero tensor: sensor frames, IMU
  // boards, pads); only the merged body must be a valid rigid body (see finish()). A negative
  // principal moment, though, is no mass distribution at all.
  void add_inertial(const urdf::Link& link, int body, const RigidTransform& body_X_link) {
    if (!link.inertial) return;
    const auto& in = *link.inertial;
    if (!(in.mass >= 0.0) || !std::isfinite(in.mass)) {
      fail_urdf("link", link.name,
                "link '" + link.name + "': <mass> must be a finite non-negative number");
    }
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    if (!I.allFinite()) {
      fail_urdf("link", link.name, "link '" + link.name + "': <inertia> is not finite");
    }
    const Eigen::Vector3d eig = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
    // Relative to the largest moment: URDF figures are rounded, so a zero moment may print as
    // -1e-12 of the others.
    if (eig(0) < -kRelativeRounding * eig.cwiseAbs().maxCoeff()) {
      fail_urdf("link", link.name,
                "link '" + link.name + "': <inertia> has a negative principal moment (" +
                    fmt(eig(0)) + ", " + fmt(eig(1)) + ", " + fmt(eig(2)) +
                    " kg m^2); a link's inertia must be positive semi-definite");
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
    const bool wanted = std::any_of(d_.collide.begin(), d_.collide.end(),
                                    [&](const Named& n) { return n.name == link.name; });
    if (!wanted) return;
    if (link.collision_array.empty()) {
      fail_urdf("link", link.name,
                "link '" + link.name + "' is asked to collide but has no <collision>");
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
        fail_urdf("link", link.name,
                  "link '" + link.name + "': collision shape has a non-positive size");
      }
      tree_.collisions.push_back(c);
      ++primitives;
    }
    if (primitives == 0) {
      fail_urdf(
          "link", link.name,
          "link '" + link.name +
              "' is asked to collide but its only collision geometry is a mesh; give it a box, "
              "cylinder or sphere");
    }
  }

  std::string body_name(std::size_t b) const {
    const Body& body = tree_.bodies[b];
    std::string links;
    for (const auto& l : body.links) links += (links.empty() ? "" : ", ") + l;
    return (b == 0 ? "the base body" : "the body of joint '" + body.joint + "'") +
           std::string(" (") + (body.links.size() == 1 ? "link " : "links ") + links + ")";
  }

  void finish() {
    for (std::size_t f = 0; f < d_.frames.size(); ++f) {
      if (!frame_found_[f]) {
        fail_desc(d_.frames[f].line,
                  "frame '" + d_.frames[f].name + "' is not connected to the base");
      }
    }
    std::vector<bool> allow_used(d_.allow_inconsistent_inertia.size(), false);
    for (std::size_t b = 0; b < tree_.bodies.size(); ++b) {
      Body& body = tree_.bodies[b];
      if (b > 0 && body.joint.empty()) {
        fail_desc(d_.joints[b - 1].line,
                  "joint '" + d_.joints[b - 1].name + "' is not connected to the base link");
      }
      const MassSum& s = mass_[b];
      if (!(s.m > 0.0)) {
        fail_urdf("link", body.link, body_name(b) + " has zero total mass");
      }
      body.mass_kg = s.m;
      body.com_m = s.first_moment / s.m;
      const Eigen::Vector3d c = body.com_m;
      body.inertia_kgm2 = s.inertia_about_origin -
                          s.m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
      body.inertia_kgm2 = 0.5 * (body.inertia_kgm2 + body.inertia_kgm2.transpose()).eval();
      tree_.total_mass_kg += s.m;
      check_body_inertia(b, s, allow_used);
    }
    for (std::size_t a = 0; a < allow_used.size(); ++a) {
      if (!allow_used[a]) {
        tree_.warnings.push_back(d_.where(d_.allow_inconsistent_inertia[a].line) +
                                 "the body of link '" + d_.allow_inconsistent_inertia[a].name +
                                 "' satisfies the triangle inequality; the line is not needed");
      }
    }
    for (const auto& [name, lock] : locked_) tree_.locked.push_back(lock);
  }

  // The merged body's rotational inertia about its CoM: positive definite (the mass matrix
  // needs it), and with principal moments that obey the triangle inequality I1 + I2 >= I3,
  // which holds for every real mass distribution; a URDF that breaks it has a typo or a CAD
  // export error. Known offenders can be let through with 'allow_inconsistent_inertia'.
  void check_body_inertia(std::size_t b, const MassSum& s, std::vector<bool>& allow_used) {
    const Body& body = tree_.bodies[b];
    const Eigen::Vector3d eig =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(body.inertia_kgm2).eigenvalues();
    // Shifting to the CoM cancels the parallel-axis terms; what is left below round-off of
    // their size is zero (a lone point mass, point masses on one line).
    const double round_off = 1e-12 * s.inertia_about_origin.norm();
    if (!(eig(0) > round_off)) {
      fail_urdf("link", body.link,
                body_name(b) + ": its combined inertia about its CoM is not positive definite " +
                    "(principal moments " + fmt(eig(0)) + ", " + fmt(eig(1)) + ", " + fmt(eig(2)) +
                    " kg m^2); give one of its links an inertia tensor, or spread its point "
                    "masses off one line");
    }
    if (eig(0) + eig(1) >= eig(2) - kRelativeRounding * eig.sum()) return;
    bool allowed = false;
    for (std::size_t a = 0; a < d_.allow_inconsistent_inertia.size(); ++a) {
      const std::string& l = d_.allow_inconsistent_inertia[a].name;
      if (std::find(body.links.begin(), body.links.end(), l) != body.links.end()) {
        allow_used[a] = true;
        allowed = true;
      }
    }
    if (allowed) return;
    fail_urdf("link", body.link,
              body_name(b) + ": its principal moments of inertia about its CoM, " + fmt(eig(0)) +
                  ", " + fmt(eig(1)) + ", " + fmt(eig(2)) +
                  " kg m^2, break the triangle inequality (" + fmt(eig(0)) + " + " + fmt(eig(1)) +
                  " < " + fmt(eig(2)) +
                  "), which no real body does; correct the URDF's <inertia>, or, if the URDF is "
                  "known to be so, add 'allow_inconsistent_inertia " +
                  body.link + "' to " + d_.path);
  }

  // URDF figures are printed to a few significant digits; consistency checks allow for that.
  static constexpr double kRelativeRounding = 1e-6;

  const Description& d_;
  const urdf::ModelInterface& model_;
  const std::string& urdf_text_;
  ReducedTree tree_;
  std::map<std::string, int> actuated_;
  std::map<std::string, LockedJoint> locked_;
  std::vector<MassSum> mass_;
  std::vector<bool> frame_found_;
};

}  // namespace

ReducedTree reduce(const Description& d) {
  if (d.urdf_path.empty()) throw std::runtime_error(d.path + ": no 'urdf FILE' line");
  std::ifstream in(d.urdf_path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  CapturedLog log;
  console_bridge::useOutputHandler(&log);
  const auto model = urdf::parseURDFFile(d.urdf_path);
  console_bridge::restorePreviousOutputHandler();
  if (!model) {
    throw std::runtime_error(d.urdf_path + ": cannot parse the URDF" +
                             (log.last_error.empty() ? "" : ": " + log.last_error));
  }
  // urdfdom links hold their children by shared_ptr, so a URDF with a kinematic loop becomes a
  // cycle that is never freed; cut the links' pointers once the tree is reduced or refused.
  struct CutCycles {
    urdf::ModelInterface& model;
    ~CutCycles() {
      for (auto& [name, link] : model.links_) {
        link->child_links.clear();
        link->child_joints.clear();
        link->parent_joint.reset();
      }
    }
  } cut{*model};
  const std::string urdf_text = text.str();
  return Reducer(d, *model, urdf_text).run();
}

}  // namespace pact::codegen
