// Contacts and sensors of the plant: contact joints with friction, the wrenches ODE's joint
// feedback gives at every sensor site, encoders, joint torques and the IMU, with optional
// noise and bias, as hardware would report them.
#include <cmath>

#include "ode_convert.hpp"
#include "pact/sim/agent_kinematics.hpp"
#include "plant_impl.hpp"

namespace pact::sim {

using detail::vec;

void Plant::Impl::near_callback(void* data, dGeomID a, dGeomID b) {
  auto* self = static_cast<Impl*>(data);
  if (dGeomIsSpace(a) || dGeomIsSpace(b)) {
    dSpaceCollide2(a, b, data, &Impl::near_callback);
    return;
  }
  self->collide(a, b);
}

void Plant::Impl::collide(dGeomID a, dGeomID b) noexcept {
  constexpr int kMaxPoints = 4;
  dContactGeom points[kMaxPoints];
  const int n = dCollide(a, b, kMaxPoints, points, sizeof(dContactGeom));
  for (int i = 0; i < n; ++i) {
    dContact c{};
    c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    c.surface.mu = scene.friction;
    c.surface.soft_erp = contact_erp;
    c.surface.soft_cfm = contact_cfm;
    c.geom = points[i];
    dJointID j = dJointCreateContact(world, contact_group, &c);
    dBodyID b1 = dGeomGetBody(points[i].g1), b2 = dGeomGetBody(points[i].g2);
    dJointAttach(j, b1, b2);
    const auto* i1 = static_cast<const GeomInfo*>(dGeomGetData(points[i].g1));
    const auto* i2 = static_cast<const GeomInfo*>(dGeomGetData(points[i].g2));
    const bool first_is_agent = i1 != nullptr && i1->kind == GeomInfo::kAgent;
    const GeomInfo* agent = first_is_agent ? i1 : i2;
    const GeomInfo* other = first_is_agent ? i2 : i1;
    if (agent == nullptr || agent->kind != GeomInfo::kAgent || other == nullptr) continue;
    if (contacts.count >= kMaxContacts) {
      ++contacts_dropped;
      continue;
    }
    ContactRecord& r = contact_pool[contacts.count++];
    r.agent = agent->agent;
    r.body = agent->body;
    r.agent_is_body1 = first_is_agent;
    r.other = other->kind;
    r.point_m = vec(points[i].pos);
    r.feedback = {};
    dJointSetFeedback(j, &r.feedback);
  }
}

// Adds this substep's constraint forces on the sensor-carrying bodies to their sites.
void Plant::Impl::accumulate_wrenches(bool last_substep) noexcept {
  auto add = [&](AgentSim& s, int body, const dReal* f, const dReal* t) {
    const int site = s.site_of_body[body];
    if (site < 0) return;
    const int frame = s.setup->sites.wrench_frame[site];
    const FrameSpec& fs = s.setup->model.frames[frame];
    const Eigen::Vector3d o =
        (body_frame_pose(s, fs.body) * table_pose(fs.body_R_frame, fs.body_p_frame_m))
            .translation();
    const Eigen::Vector3d force = vec(f);
    const Eigen::Vector3d com = vec(dBodyGetPosition(s.bodies[body]));
    s.site_force[site] += force;
    s.site_torque[site] += vec(t) + (com - o).cross(force);  // ODE's torque is about the CoM
  };
  if (last_substep) {
    for (AgentSim& s : agents) s.contact_summary = {};
  }
  Eigen::Vector3d chair_force[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  Eigen::Vector3d chair_force_feet[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  for (int i = 0; i < contacts.count; ++i) {
    const ContactRecord& r = contact_pool[i];
    AgentSim& s = agents[r.agent];
    const dReal* f = r.agent_is_body1 ? r.feedback.f1 : r.feedback.f2;
    const dReal* t = r.agent_is_body1 ? r.feedback.t1 : r.feedback.t2;
    add(s, r.body, f, t);
    if (!last_substep) continue;
    ContactSummary& c = s.contact_summary;
    if (r.other == GeomInfo::kGround) {
      ++c.ground_contacts;
      for (int fb : s.foot_bodies) c.ground_contacts_feet += fb == r.body ? 1 : 0;
      dVector3 v;
      dBodyGetPointVel(s.bodies[r.body], r.point_m.x(), r.point_m.y(), r.point_m.z(), v);
      c.max_slip_m_s = std::max(c.max_slip_m_s, std::hypot(v[0], v[1]));
    } else if (r.other == GeomInfo::kChair) {
      ++c.chair_contacts;
      c.chair_normal_force_N += f[2];
      chair_force[r.agent] += vec(f);
      for (int fb : s.foot_bodies) {
        if (fb != r.body) continue;
        ++c.chair_contacts_feet;
        chair_force_feet[r.agent] += vec(f);
      }
      dVector3 v;
      dBodyGetPointVel(s.bodies[r.body], r.point_m.x(), r.point_m.y(), r.point_m.z(), v);
      c.max_chair_slip_m_s = std::max(c.max_chair_slip_m_s, std::hypot(v[0], v[1]));
    }
  }
  if (last_substep) {
    for (std::size_t a = 0; a < agents.size(); ++a) {
      agents[a].contact_summary.chair_force_magnitude_N = chair_force[a].norm();
      agents[a].contact_summary.chair_force_feet_N = chair_force_feet[a].norm();
    }
  }
  for (AgentSim& s : agents) {
    for (std::size_t w = 0; w < s.welds.size(); ++w) {
      add(s, s.welds[w].body, s.weld_feedback[w].f1, s.weld_feedback[w].t1);
    }
    for (const GripSpring& g : s.grips) {
      const int site = s.site_of_body[g.body];
      if (site < 0) continue;
      const FrameSpec& fs = s.setup->model.frames[s.setup->sites.wrench_frame[site]];
      const Eigen::Vector3d o =
          (body_frame_pose(s, fs.body) * table_pose(fs.body_R_frame, fs.body_p_frame_m))
              .translation();
      s.site_force[site] += g.force_N;
      s.site_torque[site] += g.torque_Nm + (g.point_m - o).cross(g.force_N);
    }
  }
}

void Plant::Impl::sample_sensors(AgentSim& s) noexcept {
  const SensorNoise& n = noise.config();
  AgentSamples& out = s.samples_now;
  const bool delayed = config.one_tick_delay;
  const std::uint32_t age_us = delayed ? static_cast<std::uint32_t>(config.period_s * 1e6) : 0;
  for (std::size_t j = 0; j < s.hinges.size(); ++j) {
    hal::JointSample& x = out.joints[j];
    x.position_rad = s.joint_q[j] + s.position_bias[j] + noise.gauss(n.position_rad);
    x.velocity_rad_s = s.joint_dq[j] + noise.gauss(n.velocity_rad_s);
    x.torque_Nm = s.applied_Nm[j] + s.torque_bias[j] + noise.gauss(n.torque_Nm);
    x.age_us = age_us;
    x.valid = s.silent[j] == 0;
    x.fault_word = s.silent[j] ? hal::kDeviceLost : hal::kDeviceOk;
  }
  for (int site = 0; site < hal::kNumWrenchSites; ++site) {
    hal::WrenchSample& w = out.wrenches[site];
    const int frame = s.setup->sites.wrench_frame[site];
    if (frame < 0) {
      w = {};
      continue;
    }
    const FrameSpec& fs = s.setup->model.frames[frame];
    const Eigen::Matrix3d R =
        (body_frame_pose(s, fs.body) * table_pose(fs.body_R_frame, fs.body_p_frame_m)).linear();
    const Eigen::Vector3d f = R.transpose() * s.site_force[site];
    const Eigen::Vector3d t = R.transpose() * s.site_torque[site];
    for (int k = 0; k < 3; ++k) {
      w.wrench[k] = f(k) + s.force_bias[site][k] + noise.gauss(n.force_N);
      w.wrench[3 + k] = t(k) + noise.gauss(n.moment_Nm);
    }
    w.age_us = age_us;
    w.valid = true;
    w.fault_word = hal::kDeviceOk;
  }
  hal::ImuSample& imu = out.imu;
  if (s.setup->sites.imu_frame >= 0) {
    const FrameSpec& fs = s.setup->model.frames[s.setup->sites.imu_frame];
    const Eigen::Isometry3d T =
        body_frame_pose(s, fs.body) * table_pose(fs.body_R_frame, fs.body_p_frame_m);
    dBodyID b = s.bodies[fs.body];
    const Eigen::Vector3d w = vec(dBodyGetAngularVel(b));
    dVector3 v;
    dBodyGetPointVel(b, T.translation().x(), T.translation().y(), T.translation().z(), v);
    const Eigen::Vector3d vel = vec(v);
    const Eigen::Vector3d acc = s.imu_velocity_valid
                                    ? Eigen::Vector3d((vel - s.imu_velocity_prev) / config.period_s)
                                    : Eigen::Vector3d::Zero();
    s.imu_velocity_prev = vel;
    s.imu_velocity_valid = true;
    const Eigen::Vector3d proper = T.linear().transpose() * (acc + Eigen::Vector3d(0, 0, 9.81));
    const Eigen::Vector3d gyro = T.linear().transpose() * w;
    const Eigen::Quaterniond q(T.linear());
    imu.orientation_wxyz = {q.w(), q.x(), q.y(), q.z()};
    for (int k = 0; k < 3; ++k) {
      imu.angular_velocity_rad_s[k] = gyro(k) + noise.gauss(n.gyro_rad_s);
      imu.linear_acceleration_m_s2[k] = proper(k) + noise.gauss(n.accel_m_s2);
    }
    imu.age_us = age_us;
    imu.valid = true;
    imu.fault_word = hal::kDeviceOk;
  }
}

void Plant::read(Agent a, hal::JointSample* joints, int count, hal::WrenchSample* wrenches,
                 hal::ImuSample& imu) const noexcept {
  const AgentSim& s = impl_->agents[static_cast<int>(a)];
  const AgentSamples& src = impl_->config.one_tick_delay ? s.samples_prev : s.samples_now;
  const int n = std::min(count, static_cast<int>(src.joints.size()));
  for (int j = 0; j < n; ++j) joints[j] = src.joints[j];
  for (int k = 0; k < hal::kNumWrenchSites; ++k) wrenches[k] = src.wrenches[k];
  imu = src.imu;
}

}  // namespace pact::sim
