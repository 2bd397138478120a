// The ODE world of the plant: bodies, hinges, welds, geoms, and the stepping loop. The joint
// boards are in joint_board.hpp, the sensors in plant_sensors.cpp.
#include "pact/sim/plant.hpp"

#include <stdexcept>

#include "joint_board.hpp"
#include "ode_convert.hpp"
#include "pact/sim/agent_kinematics.hpp"
#include "plant_impl.hpp"

namespace pact::sim {

using detail::to_ode;
using detail::vec;

namespace {

// ODE keeps global collision state; initialise it once per process.
struct OdeLibrary {
  OdeLibrary() { dInitODE2(0); }
  ~OdeLibrary() { dCloseODE(); }
};
void ensure_ode() {
  static OdeLibrary library;
}

void check_scene(const AgentSetup& a, const char* who) {
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument(std::string("simulated plant: ") + who + " (" + a.model.name +
                                "): " + what);
  };
  if (a.model.bodies.empty()) fail("no bodies");
  if (a.model.joints.size() + 1 != a.model.bodies.size()) fail("bodies and joints disagree");
  if (a.pose.joints_rad.size() != a.model.joints.size()) fail("initial pose has wrong size");
  for (int f : a.sites.wrench_frame) {
    if (f >= static_cast<int>(a.model.frames.size())) fail("wrench site frame out of range");
  }
  for (const BodySpec& b : a.model.bodies) {
    if (!(b.mass_kg > 0.0)) fail("a body without mass");
  }
}

}  // namespace

void Plant::Impl::build_agent(AgentSim& s, const AgentSetup& setup, int index) {
  s.setup = &setup;
  const AgentModel& m = setup.model;
  const std::vector<Eigen::Isometry3d> T = body_poses(m, setup.pose);
  const int nb = static_cast<int>(m.bodies.size());
  s.bodies.resize(nb);
  s.com_local.resize(nb);
  s.site_of_body.assign(nb, -1);
  for (int k = 0; k < nb; ++k) {
    const BodySpec& b = m.bodies[k];
    dBodyID id = dBodyCreate(world);
    const Eigen::Vector3d com = detail::to_vector(b.com_m);
    const Eigen::Vector3d p = T[k] * com;
    dBodySetPosition(id, p.x(), p.y(), p.z());
    dMatrix3 R;
    to_ode(T[k].linear(), R);
    dBodySetRotation(id, R);
    dMass mass;
    const auto& I = b.inertia_kgm2;
    dMassSetParameters(&mass, b.mass_kg, 0.0, 0.0, 0.0, I[0], I[3], I[5], I[1], I[2], I[4]);
    dBodySetMass(id, &mass);
    dBodySetGyroscopicMode(id, 1);
    s.bodies[k] = id;
    s.com_local[k] = com;
  }
  // Hinges: body 1 is the child, so a positive hinge torque turns the child positively about
  // its joint axis (the model's convention).
  const int nj = static_cast<int>(m.joints.size());
  s.hinges.resize(nj);
  s.boards.resize(nj);
  for (int j = 0; j < nj; ++j) {
    const int child = j + 1, parent = m.bodies[child].parent;
    dJointID h = dJointCreateHinge(world, nullptr);
    dJointAttach(h, s.bodies[child], s.bodies[parent]);
    const Eigen::Vector3d o = T[child].translation();
    const Eigen::Vector3d z = T[child].linear().col(2);
    dJointSetHingeAnchor(h, o.x(), o.y(), o.z());
    dJointSetHingeAxis(h, z.x(), z.y(), z.z());
    // Hardware end stops, relative to the start angle (ODE measures from there).
    const double q0 = setup.pose.joints_rad[j];
    dJointSetHingeParam(h, dParamLoStop, m.joints[j].lower_rad - q0);
    dJointSetHingeParam(h, dParamHiStop, m.joints[j].upper_rad - q0);
    s.hinges[j] = h;
    s.boards[j] = JointBoard::for_joint(m.joints[j], config.boards);
    s.parent_R_body0.push_back(detail::to_matrix(m.bodies[child].parent_R_body));
  }
  s.commands.assign(nj, hal::JointCommand{});
  s.applied_Nm.assign(nj, 0.0);
  s.joint_q.assign(nj, 0.0);
  s.joint_dq.assign(nj, 0.0);
  s.silent.assign(nj, 0);
  // Collision shapes, all in the agent's own space (agents collide with the environment only).
  s.space = dSimpleSpaceCreate(nullptr);
  s.geom_info.reserve(m.shapes.size());
  for (const ShapeSpec& sh : m.shapes) {
    dGeomID g = nullptr;
    switch (sh.kind) {
      case ShapeKind::kBox:
        g = dCreateBox(s.space, sh.size_m[0], sh.size_m[1], sh.size_m[2]);
        break;
      case ShapeKind::kCylinder:
        g = dCreateCylinder(s.space, sh.size_m[0], sh.size_m[1]);
        break;
      case ShapeKind::kSphere:
        g = dCreateSphere(s.space, sh.size_m[0]);
        break;
    }
    dGeomSetBody(g, s.bodies[sh.body]);
    const Eigen::Vector3d off = detail::to_vector(sh.body_p_shape_m) - s.com_local[sh.body];
    dGeomSetOffsetPosition(g, off.x(), off.y(), off.z());
    dMatrix3 R;
    to_ode(detail::to_matrix(sh.body_R_shape), R);
    dGeomSetOffsetRotation(g, R);
    s.geom_info.push_back({GeomInfo::kAgent, index, sh.body});
    dGeomSetData(g, &s.geom_info.back());
  }
  for (int site = 0; site < hal::kNumWrenchSites; ++site) {
    const int f = setup.sites.wrench_frame[site];
    if (f >= 0) s.site_of_body[m.frames[f].body] = site;
  }
  for (const hal::WrenchSite foot : {hal::WrenchSite::kLeftFoot, hal::WrenchSite::kRightFoot}) {
    const int f = setup.sites.wrench_frame[static_cast<int>(foot)];
    if (f >= 0) s.foot_bodies.push_back(m.frames[f].body);
  }
}

void Plant::Impl::build_environment() {
  dGeomID ground = dCreatePlane(env_space, 0.0, 0.0, 1.0, 0.0);
  env_info[0] = {GeomInfo::kGround, -1, -1};
  dGeomSetData(ground, &env_info[0]);
  if (scene.has_chair) {
    const Eigen::Vector3d& c = scene.chair_center_m;
    const Eigen::Vector3d& e = scene.chair_size_m;
    dGeomID chair = dCreateBox(env_space, e.x(), e.y(), e.z());
    dGeomSetPosition(chair, c.x(), c.y(), c.z());
    env_info[1] = {GeomInfo::kChair, -1, -1};
    dGeomSetData(chair, &env_info[1]);
  }
}

// The bar: a light rigid rod welded to every grasping hand where the hands are at start.
void Plant::Impl::build_bar() {
  if (!scene.has_bar || scene.grasps.empty()) return;
  const auto Tr = body_poses(scene.robot.model, scene.robot.pose);
  const auto Tp = body_poses(scene.partner.model, scene.partner.pose);
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double y_min = 1e9, y_max = -1e9;
  for (const Grasp& g : scene.grasps) {
    const Eigen::Vector3d pr = sim::frame_pose(scene.robot.model, Tr, g.robot_frame).translation();
    const Eigen::Vector3d pp =
        sim::frame_pose(scene.partner.model, Tp, g.partner_frame).translation();
    center += pr + pp;
    y_min = std::min({y_min, pr.y(), pp.y()});
    y_max = std::max({y_max, pr.y(), pp.y()});
  }
  center /= 2.0 * static_cast<double>(scene.grasps.size());
  bar = dBodyCreate(world);
  dBodySetPosition(bar, center.x(), center.y(), center.z());
  dMass mass;
  dMassSetCylinderTotal(&mass, scene.bar_mass_kg, 2, scene.bar_radius_m,
                        std::max(0.1, y_max - y_min + 0.1));
  dBodySetMass(bar, &mass);
  auto weld = [&](AgentSim& s, int frame) {
    const int body = s.setup->model.frames[frame].body;
    dJointID j = dJointCreateFixed(world, nullptr);
    dJointAttach(j, s.bodies[body], bar);
    dJointSetFixed(j);
    dJointSetFeedback(j, &s.weld_feedback[s.welds.size()]);
    s.welds.push_back({j, body});
  };
  for (const Grasp& g : scene.grasps) {
    weld(agents[1], g.robot_frame);
    weld(agents[0], g.partner_frame);
  }
}

Plant::Plant(const Scene& scene, const PlantConfig& config)
    : impl_(std::make_unique<Impl>(scene, config)) {}
Plant::~Plant() = default;

Plant::Impl::Impl(const Scene& s, const PlantConfig& c) : scene(s), config(c) {
  check_scene(scene.partner, "partner");
  check_scene(scene.robot, "robot");
  if (!(config.period_s > 0.0) || config.substeps < 1) {
    throw std::invalid_argument("simulated plant: period and substeps must be positive");
  }
  for (const Grasp& g : scene.grasps) {
    if (g.robot_frame < 0 || g.partner_frame < 0 ||
        g.robot_frame >= static_cast<int>(scene.robot.model.frames.size()) ||
        g.partner_frame >= static_cast<int>(scene.partner.model.frames.size())) {
      throw std::invalid_argument("simulated plant: a grasp names a frame that does not exist");
    }
  }
  ensure_ode();
  world = dWorldCreate();
  env_space = dSimpleSpaceCreate(nullptr);
  contact_group = dJointGroupCreate(0);
  dWorldSetGravity(world, 0.0, 0.0, -9.81);
  dWorldSetERP(world, config.joint_erp);
  dWorldSetCFM(world, config.joint_cfm);
  dWorldSetQuickStepNumIterations(world, config.solver_iterations);
  dWorldSetContactSurfaceLayer(world, 0.0005);
  dWorldSetContactMaxCorrectingVel(world, 0.5);
  dWorldSetAutoDisableFlag(world, 0);
  build_environment();
  build_agent(agents[0], scene.partner, 0);
  build_agent(agents[1], scene.robot, 1);
  build_bar();
  noise.seed(config.noise);
  for (AgentSim& a : agents) noise.draw_biases(a);
  for (AgentSim& a : agents) {
    update_joint_state(a);
    a.samples_now.joints.resize(a.hinges.size());
    a.samples_prev.joints.resize(a.hinges.size());
    sample_sensors(a);
    a.samples_prev = a.samples_now;
  }
}

Plant::Impl::~Impl() {
  dJointGroupDestroy(contact_group);
  for (AgentSim& a : agents) dSpaceDestroy(a.space);  // and every geom in it
  dSpaceDestroy(env_space);
  dWorldDestroy(world);
}

void Plant::Impl::update_joint_state(AgentSim& s) noexcept {
  const AgentModel& m = s.setup->model;
  for (int j = 0; j < static_cast<int>(s.hinges.size()); ++j) {
    const int child = j + 1, parent = m.bodies[child].parent;
    const Eigen::Matrix3d Rp = detail::rotation_of(s.bodies[parent]) * s.parent_R_body0[j];
    const Eigen::Matrix3d Rc = detail::rotation_of(s.bodies[child]);
    const Eigen::Matrix3d Rrel = Rp.transpose() * Rc;  // = Rz(q)
    s.joint_q[j] = std::atan2(Rrel(1, 0), Rrel(0, 0));
    const Eigen::Vector3d w =
        vec(dBodyGetAngularVel(s.bodies[child])) - vec(dBodyGetAngularVel(s.bodies[parent]));
    s.joint_dq[j] = w.dot(Rc.col(2));
  }
}

void Plant::Impl::apply_board_torques(AgentSim& s) noexcept {
  for (int j = 0; j < static_cast<int>(s.hinges.size()); ++j) {
    const hal::JointCommand cmd =
        s.silent[j] ? hal::JointCommand{hal::JointMode::kDamping, 0.0, 1.0} : s.commands[j];
    const double tau = s.boards[j].motor_torque_Nm(cmd, s.joint_q[j], s.joint_dq[j]);
    s.applied_Nm[j] = tau;
    dJointAddHingeTorque(s.hinges[j],
                         tau - config.boards.viscous_friction_Nm_s_rad * s.joint_dq[j]);
  }
}

void Plant::Impl::step() noexcept {
  // ODE's iterative solver shuffles constraints with one process-wide random state; each plant
  // keeps its own so that a run depends only on its inputs, however plants interleave.
  dRandSetSeed(solver_seed);
  const double h = config.period_s / config.substeps;
  for (AgentSim& a : agents) {
    a.clear_accumulators();
    a.samples_prev = a.samples_now;  // kept for the one-tick delay
  }
  for (int k = 0; k < config.substeps; ++k) {
    for (AgentSim& a : agents) {
      update_joint_state(a);
      apply_board_torques(a);
    }
    contacts.clear();
    for (AgentSim& a : agents) {
      dSpaceCollide2(reinterpret_cast<dGeomID>(a.space), reinterpret_cast<dGeomID>(env_space), this,
                     &Impl::near_callback);
    }
    dWorldQuickStep(world, h);
    accumulate_wrenches(k == config.substeps - 1);
    dJointGroupEmpty(contact_group);
  }
  solver_seed = dRandGetSeed();
  ++ticks;
  for (AgentSim& a : agents) {
    update_joint_state(a);
    sample_sensors(a);
  }
}

void Plant::set_commands(Agent a, const hal::JointCommand* commands, int count) noexcept {
  AgentSim& s = impl_->agents[static_cast<int>(a)];
  const int n = std::min(count, static_cast<int>(s.commands.size()));
  for (int j = 0; j < n; ++j) s.commands[j] = commands[j];
}
void Plant::step() noexcept {
  impl_->step();
}
double Plant::time_s() const noexcept {
  return static_cast<double>(impl_->ticks) * impl_->config.period_s;
}
std::int64_t Plant::time_ns() const noexcept {
  return impl_->ticks * static_cast<std::int64_t>(std::llround(impl_->config.period_s * 1e9));
}
int Plant::num_joints(Agent a) const noexcept {
  return static_cast<int>(impl_->agents[static_cast<int>(a)].hinges.size());
}
const Scene& Plant::scene() const noexcept {
  return impl_->scene;
}
double Plant::applied_torque_Nm(Agent a, int joint) const noexcept {
  const AgentSim& s = impl_->agents[static_cast<int>(a)];
  return joint < static_cast<int>(s.applied_Nm.size()) ? s.applied_Nm[joint] : 0.0;
}
void Plant::silence_joint(Agent a, int joint, bool silent) noexcept {
  AgentSim& s = impl_->agents[static_cast<int>(a)];
  if (joint >= 0 && joint < static_cast<int>(s.silent.size())) s.silent[joint] = silent ? 1 : 0;
}

Eigen::Isometry3d Plant::base_pose(Agent a) const noexcept {
  return impl_->body_frame_pose(impl_->agents[static_cast<int>(a)], 0);
}
Eigen::Isometry3d Plant::frame_pose(Agent a, int frame) const noexcept {
  const AgentSim& s = impl_->agents[static_cast<int>(a)];
  const FrameSpec& f = s.setup->model.frames[frame];
  return impl_->body_frame_pose(s, f.body) * table_pose(f.body_R_frame, f.body_p_frame_m);
}
Eigen::Vector3d Plant::center_of_mass_m(Agent a) const noexcept {
  const AgentSim& s = impl_->agents[static_cast<int>(a)];
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double mass = 0.0;
  for (std::size_t k = 0; k < s.bodies.size(); ++k) {
    const double mk = s.setup->model.bodies[k].mass_kg;
    sum += mk * vec(dBodyGetPosition(s.bodies[k]));
    mass += mk;
  }
  return sum / mass;
}
ContactSummary Plant::contacts(Agent a) const noexcept {
  return impl_->agents[static_cast<int>(a)].contact_summary;
}

Eigen::Isometry3d Plant::Impl::body_frame_pose(const AgentSim& s, int body) const noexcept {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = detail::rotation_of(s.bodies[body]);
  T.translation() = vec(dBodyGetPosition(s.bodies[body])) - T.linear() * s.com_local[body];
  return T;
}

}  // namespace pact::sim
