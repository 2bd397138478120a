// The ODE world of the plant: bodies, hinges, welds, geoms, and the stepping loop. The joint
// boards are in joint_board.hpp, the sensors in plant_sensors.cpp.
#include "pact/sim/plant.hpp"

#include <algorithm>
#include <chrono>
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
  const bool compliant = config.grip.stiffness_N_m > 0.0;
  auto spring = [&](AgentSim& s, int frame) {
    const FrameSpec& f = s.setup->model.frames[frame];
    const int body = f.body;
    const Eigen::Isometry3d Tb = body_frame_pose(s, body);
    const Eigen::Vector3d p = Tb * table_pose(f.body_R_frame, f.body_p_frame_m).translation();
    GripSpring g;
    g.body = body;
    const Eigen::Matrix3d Rb = detail::rotation_of(s.bodies[body]);
    const Eigen::Matrix3d Ra = detail::rotation_of(bar);
    g.body_point_m = Rb.transpose() * (p - vec(dBodyGetPosition(s.bodies[body])));
    g.bar_point_m = Ra.transpose() * (p - vec(dBodyGetPosition(bar)));
    g.bar_R_body = Ra.transpose() * Rb;
    s.grips.push_back(g);
  };
  auto weld = [&](AgentSim& s, int frame) {
    const int body = s.setup->model.frames[frame].body;
    dJointID j = dJointCreateFixed(world, nullptr);
    dJointAttach(j, s.bodies[body], bar);
    dJointSetFixed(j);
    if (compliant) {
      const double h = step_s(), k = config.grip.stiffness_N_m, c = config.grip.damping_N_s_m;
      dJointSetFixedParam(j, dParamERP, h * k / (h * k + c));
      dJointSetFixedParam(j, dParamCFM, 1.0 / (h * k + c));
    }
    dJointSetFeedback(j, &s.weld_feedback[s.welds.size()]);
    s.welds.push_back({j, body});
  };
  for (const Grasp& g : scene.grasps) {
    if (compliant) {
      spring(agents[1], g.robot_frame);
    } else {
      weld(agents[1], g.robot_frame);
    }
    weld(agents[0], g.partner_frame);
  }
}

Plant::Plant(const Scene& scene, const PlantConfig& config)
    : impl_(std::make_unique<Impl>(scene, config)) {}
Plant::~Plant() = default;

Plant::Impl::Impl(const Scene& s, const PlantConfig& c) : scene(s), config(c) {
  check_scene(scene.partner, "partner");
  check_scene(scene.robot, "robot");
  if (!(config.period_s > 0.0) || config.solver.substeps < 1) {
    throw std::invalid_argument("simulated plant: period and substeps must be positive");
  }
  if (config.solver.iterations < 1 || config.solver.threads < 1 ||
      !(config.solver.sor_w > 0.0 && config.solver.sor_w < 2.0)) {
    throw std::invalid_argument(
        "simulated plant: solver iterations must be positive and the SOR factor in (0, 2)");
  }
  if (!(config.contact.stiffness_N_m > 0.0) || !(config.contact.damping_N_s_m >= 0.0) ||
      !(config.grip.damping_N_s_m >= 0.0) || !(config.boards.coulomb_friction_Nm >= 0.0) ||
      !(config.joints.drift_time_constant_s > 0.0) || !(config.joints.cfm >= 0.0)) {
    throw std::invalid_argument(
        "simulated plant: contact stiffness, drift time constant must be positive, damping and "
        "CFM not negative");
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
  const double h = step_s();
  // ERP from the drift time constant, so that a joint's drift is corrected at the same rate
  // whatever the step.
  dWorldSetERP(world, std::min(1.0, h / config.joints.drift_time_constant_s));
  dWorldSetCFM(world, config.joints.cfm);
  dWorldSetQuickStepNumIterations(world, config.solver.iterations);
  dWorldSetQuickStepW(world, config.solver.sor_w);
  const ContactMaterial& m = config.contact;
  contact_erp = h * m.stiffness_N_m / (h * m.stiffness_N_m + m.damping_N_s_m);
  contact_cfm = 1.0 / (h * m.stiffness_N_m + m.damping_N_s_m);
  dWorldSetContactSurfaceLayer(world, 0.0005);
  dWorldSetContactMaxCorrectingVel(world, 0.5);
  dWorldSetAutoDisableFlag(world, 0);
  if (config.solver.threads > 1) {  // islands in parallel: the two agents, once apart
    threading = dThreadingAllocateMultiThreadedImplementation();
    thread_pool = dThreadingAllocateThreadPool(static_cast<unsigned>(config.solver.threads), 0,
                                               dAllocateFlagBasicData, nullptr);
    if (threading == nullptr || thread_pool == nullptr) {
      throw std::runtime_error("simulated plant: ODE's thread pool could not be made");
    }
    dThreadingThreadPoolServeMultiThreadedImplementation(thread_pool, threading);
    dWorldSetStepThreadingImplementation(world, dThreadingImplementationGetFunctions(threading),
                                         threading);
    dWorldSetStepIslandsProcessingMaxThreadCount(world,
                                                 static_cast<unsigned>(config.solver.threads));
  }
  build_environment();
  build_agent(agents[0], scene.partner, 0);
  build_agent(agents[1], scene.robot, 1);
  build_bar();
  for (const AgentSim& a : agents) {
    rows_without_contacts +=
        5L * static_cast<long>(a.hinges.size()) + 6L * static_cast<long>(a.welds.size());
  }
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
  if (threading != nullptr) {
    dThreadingImplementationShutdownProcessing(threading);
    if (thread_pool != nullptr) dThreadingFreeThreadPool(thread_pool);
    dWorldSetStepThreadingImplementation(world, nullptr, nullptr);
    dThreadingFreeImplementation(threading);
  }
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
    s.joint_dq[j] = joint_rate_rad_s(s, j, Rc);
  }
}

double Plant::Impl::joint_rate_rad_s(const AgentSim& s, int j,
                                     const Eigen::Matrix3d& world_R_child) noexcept {
  const int child = j + 1, parent = s.setup->model.bodies[child].parent;
  const Eigen::Vector3d w =
      vec(dBodyGetAngularVel(s.bodies[child])) - vec(dBodyGetAngularVel(s.bodies[parent]));
  return w.dot(world_R_child.col(2));
}

void Plant::Impl::apply_board_torques(AgentSim& s) noexcept {
  const double h = step_s();
  for (int j = 0; j < static_cast<int>(s.hinges.size()); ++j) {
    const hal::JointCommand cmd =
        s.silent[j] ? hal::JointCommand{hal::JointMode::kDamping, 0.0, 1.0} : s.commands[j];
    JointBoard& b = s.boards[j];
    const double tau = b.step_torque_Nm(cmd, s.joint_q[j], s.joint_dq[j], h);
    s.applied_Nm[j] = tau;
    dJointAddHingeTorque(s.hinges[j], tau + b.friction_Nm(s.joint_dq[j]));
  }
}

// The robot's compliant grips: a spring and a damper between each grasp point on the hand and
// on the bar, linear and rotational, equal and opposite on the two bodies.
void Plant::Impl::apply_grip_forces(AgentSim& s) noexcept {
  const GripCompliance& c = config.grip;
  for (GripSpring& g : s.grips) {
    const dBodyID b = s.bodies[g.body];
    dVector3 pb, vb, pa, va;
    dBodyGetRelPointPos(b, g.body_point_m.x(), g.body_point_m.y(), g.body_point_m.z(), pb);
    dBodyGetRelPointVel(b, g.body_point_m.x(), g.body_point_m.y(), g.body_point_m.z(), vb);
    dBodyGetRelPointPos(bar, g.bar_point_m.x(), g.bar_point_m.y(), g.bar_point_m.z(), pa);
    dBodyGetRelPointVel(bar, g.bar_point_m.x(), g.bar_point_m.y(), g.bar_point_m.z(), va);
    const Eigen::Vector3d f =
        c.stiffness_N_m * (vec(pa) - vec(pb)) + c.damping_N_s_m * (vec(va) - vec(vb));
    // The rotation that takes the hand to where the bar holds it, as a rotation vector.
    const Eigen::Matrix3d R_target = detail::rotation_of(bar) * g.bar_R_body;
    const Eigen::AngleAxisd e(R_target * detail::rotation_of(b).transpose());
    const Eigen::Vector3d w_rel = vec(dBodyGetAngularVel(bar)) - vec(dBodyGetAngularVel(b));
    const Eigen::Vector3d t = c.rotational_stiffness_Nm_rad * e.angle() * e.axis() +
                              c.rotational_damping_Nm_s_rad * w_rel;
    dBodyAddForceAtPos(b, f.x(), f.y(), f.z(), pb[0], pb[1], pb[2]);
    dBodyAddTorque(b, t.x(), t.y(), t.z());
    dBodyAddForceAtPos(bar, -f.x(), -f.y(), -f.z(), pb[0], pb[1], pb[2]);
    dBodyAddTorque(bar, -t.x(), -t.y(), -t.z());
    g.force_N = f;
    g.torque_Nm = t;
    g.point_m = vec(pb);
  }
}

void Plant::Impl::step() noexcept {
  // ODE's iterative solver shuffles constraints with one process-wide random state; each plant
  // keeps its own so that a run depends only on its inputs, however plants interleave.
  dRandSetSeed(solver_seed);
  const double h = step_s();
  for (AgentSim& a : agents) a.samples_prev = a.samples_now;  // kept for the one-tick delay
  const int substeps = config.solver.substeps;
  for (int k = 0; k < substeps; ++k) {
    // The sensors sample the last substep's forces, at the tick, as a sampling sensor does.
    for (AgentSim& a : agents) a.clear_accumulators();
    for (AgentSim& a : agents) {
      update_joint_state(a);
      apply_board_torques(a);
      apply_grip_forces(a);
    }
    contacts.clear();
    const auto t0 = Clock::now();
    for (AgentSim& a : agents) {
      dSpaceCollide2(reinterpret_cast<dGeomID>(a.space), reinterpret_cast<dGeomID>(env_space), this,
                     &Impl::near_callback);
    }
    const auto t1 = Clock::now();
    if (config.solver.stepper == Stepper::kExact) {
      dWorldStep(world, h);
    } else {
      dWorldQuickStep(world, h);
    }
    const auto t2 = Clock::now();
    cost.collide_s += std::chrono::duration<double>(t1 - t0).count();
    cost.solve_s += std::chrono::duration<double>(t2 - t1).count();
    ++cost.steps;
    cost.contact_points += contacts.count;
    cost.constraint_rows += rows_without_contacts + 3L * contacts.count;
    accumulate_wrenches(k == substeps - 1);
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
double Plant::joint_velocity_rad_s(Agent a, int joint) const noexcept {
  const AgentSim& s = impl_->agents[static_cast<int>(a)];
  if (joint < 0 || joint >= static_cast<int>(s.hinges.size())) return 0.0;
  return Impl::joint_rate_rad_s(s, joint, detail::rotation_of(s.bodies[joint + 1]));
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
Eigen::Matrix<double, 6, 1> Plant::base_velocity(Agent a) const noexcept {
  const dBodyID b = impl_->agents[static_cast<int>(a)].bodies[0];
  Eigen::Matrix<double, 6, 1> v;
  v << vec(dBodyGetLinearVel(b)), vec(dBodyGetAngularVel(b));
  return v;
}
Eigen::Matrix<double, 6, 1> Plant::centroidal_momentum(Agent a) const noexcept {
  const AgentSim& s = impl_->agents[static_cast<int>(a)];
  const Eigen::Vector3d c = center_of_mass_m(a);
  Eigen::Vector3d l = Eigen::Vector3d::Zero(), k = Eigen::Vector3d::Zero();
  for (dBodyID b : s.bodies) {
    dMass m;
    dBodyGetMass(b, &m);
    Eigen::Matrix3d I;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) I(i, j) = m.I[4 * i + j];
    }
    const Eigen::Matrix3d R = detail::rotation_of(b);
    const Eigen::Vector3d v = vec(dBodyGetLinearVel(b));
    l += m.mass * v;
    k += R * I * R.transpose() * vec(dBodyGetAngularVel(b)) +
         (vec(dBodyGetPosition(b)) - c).cross(m.mass * v);
  }
  Eigen::Matrix<double, 6, 1> h;
  h << l, k;
  return h;
}
hal::WrenchSample Plant::wrench_now(Agent a, int site) const noexcept {
  return impl_->agents[static_cast<int>(a)].samples_now.wrenches[site];
}
PlantCost Plant::cost() const noexcept {
  return impl_->cost;
}

PlantState Plant::save_state() const {
  PlantState st;
  st.ticks = impl_->ticks;
  auto save_body = [&](dBodyID b) {
    std::array<double, 13> x{};
    const dReal* p = dBodyGetPosition(b);
    const dReal* q = dBodyGetQuaternion(b);
    const dReal* v = dBodyGetLinearVel(b);
    const dReal* w = dBodyGetAngularVel(b);
    for (int i = 0; i < 3; ++i) {
      x[i] = p[i];
      x[7 + i] = v[i];
      x[10 + i] = w[i];
    }
    for (int i = 0; i < 4; ++i) x[3 + i] = q[i];
    st.bodies.push_back(x);
  };
  for (const AgentSim& a : impl_->agents) {
    for (dBodyID b : a.bodies) save_body(b);
    for (const JointBoard& j : a.boards) st.board_torque_Nm.push_back(j.torque_Nm());
  }
  if (impl_->bar != nullptr) save_body(impl_->bar);
  return st;
}

void Plant::restore_state(const PlantState& st) {
  std::size_t nb = impl_->bar != nullptr ? 1 : 0, nj = 0;
  for (const AgentSim& a : impl_->agents) {
    nb += a.bodies.size();
    nj += a.boards.size();
  }
  if (st.bodies.size() != nb || st.board_torque_Nm.size() != nj) {
    throw std::invalid_argument("simulated plant: a saved state of another scene");
  }
  std::size_t k = 0, j = 0;
  auto restore_body = [&](dBodyID b) {
    const std::array<double, 13>& x = st.bodies[k++];
    dBodySetPosition(b, x[0], x[1], x[2]);
    const dQuaternion q = {x[3], x[4], x[5], x[6]};
    dBodySetQuaternion(b, q);
    dBodySetLinearVel(b, x[7], x[8], x[9]);
    dBodySetAngularVel(b, x[10], x[11], x[12]);
  };
  for (AgentSim& a : impl_->agents) {
    for (dBodyID b : a.bodies) restore_body(b);
    for (JointBoard& b : a.boards) b.set_torque_Nm(st.board_torque_Nm[j++]);
  }
  if (impl_->bar != nullptr) restore_body(impl_->bar);
  impl_->ticks = st.ticks;
  for (AgentSim& a : impl_->agents) {
    impl_->update_joint_state(a);
    a.imu_velocity_valid = false;
  }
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
