// The lockstep loop of one simulated run: read the HAL, let the partner's driver and the
// robot's controller write their commands, sleep until the next tick (which steps the plant).
#include "sit_to_stand_run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include <unistd.h>

#include "base_lean.hpp"
#include "control/sit_to_stand_controller.hpp"
#include "model_alternatives.hpp"
#include "pact/hal/posix/monotonic_clock.hpp"
#include "pact/sim/plant.hpp"
#include "pact/sim/sim_backend.hpp"
#include "pact_icub_algorithms.hpp"

namespace pact::demo {

namespace {

using Model = model::pact_icub::Model;
using Controller = firmware::SitToStandController<Model, Model>;
constexpr int kN = Model::kNumJoints;
using firmware::ControlMode;

// The log matches the controller's contacts (generated FrameId values) against the plant's
// sensor sites (indices into the scene model's frames). Both come from the same generated
// tables, so they agree; this checks it rather than assuming it.
bool sites_match_controller_frames(const sim::Scene& scene) {
  using FR = Model::FrameId;
  const struct {
    hal::WrenchSite site;
    FR frame;
    const char* name;
  } sites[4] = {{hal::WrenchSite::kLeftHand, FR::l_hand_contact, "l_hand_contact"},
                {hal::WrenchSite::kRightHand, FR::r_hand_contact, "r_hand_contact"},
                {hal::WrenchSite::kLeftFoot, FR::l_sole, "l_sole"},
                {hal::WrenchSite::kRightFoot, FR::r_sole, "r_sole"}};
  const auto& frames = scene.robot.sites.wrench_frame;
  for (const auto& s : sites) {
    const int i = frames[static_cast<int>(s.site)];
    if (i != static_cast<int>(s.frame) || i < 0 ||
        i >= static_cast<int>(scene.robot.model.frames.size()) ||
        scene.robot.model.frames[static_cast<std::size_t>(i)].name != s.name) {
      std::fprintf(stderr, "pact demo: the plant's %s sensor is not the controller's frame %d\n",
                   s.name, static_cast<int>(s.frame));
      return false;
    }
  }
  return true;
}

// Each hand's measured world-x force averaged over the window_s before record k.
std::array<double, 2> mean_hand_force_before(const std::vector<TickRecord>& rec, std::size_t k,
                                             double window_s) {
  std::array<double, 2> sum{};
  int n = 0;
  for (std::size_t i = k; i-- > 0 && rec[i].time_s > rec[k].time_s - window_s - 1e-9;) {
    sum[0] += rec[i].hand_force_x_N[0];
    sum[1] += rec[i].hand_force_x_N[1];
    ++n;
  }
  if (n > 0) {
    sum[0] /= n;
    sum[1] /= n;
  }
  return sum;
}

constexpr double kAtStop_rad = 0.02;  // a joint this close to a limit is resting on its stop
static_assert(kN <= 32, "RunSummary::final_joints_at_stop has a bit per joint");

void summarize(const sim::Plant& plant, RunSummary& r, const std::vector<TickRecord>& rec) {
  const double dt = 1e-3;
  int last_state = 0;
  std::array<double, 4> err2{};
  std::array<int, 4> count{};
  int ticks23 = 0, alpha_neg = 0, rate_n = 0;
  double rate_sum = 0.0;
  for (std::size_t k = 0; k < rec.size(); ++k) {
    const TickRecord& t = rec[k];
    if (t.state != last_state) {
      r.states.push_back({t.state, t.time_s});
      last_state = t.state;
      if (t.state == 2) r.pull_before_lean_N = mean_hand_force_before(rec, k, 0.05);
    }
    if (t.state >= 1 && t.state <= 4) {
      double e2 = 0.0;
      for (int i = 0; i < 3; ++i) e2 += std::pow(t.com_m[i] - t.com_desired_m[i], 2);
      err2[t.state - 1] += e2;
      ++count[t.state - 1];
    }
    double tau2 = 0.0;
    for (int j = 0; j < kN; ++j) {
      const double tau = t.robot_torque_Nm[j];
      tau2 += tau * tau;
      r.peak_torque_Nm = std::max(r.peak_torque_Nm, std::abs(tau));
      r.max_torque_over_limit_Nm =
          std::max(r.max_torque_over_limit_Nm, std::abs(tau) - Model::kJointLimits[j].effort_Nm);
    }
    r.torque_effort_Nm2s += tau2 * dt;
    if ((t.state == 2 || t.state == 3) && t.faults == 0) {  // under control, not the safe state
      ++ticks23;
      alpha_neg += t.alpha < 0.0 ? 1 : 0;
      if (k + 1 < rec.size() && t.V > 1e-9) {
        rate_sum += -(rec[k + 1].V - t.V) / (dt * t.V);
        ++rate_n;
      }
    }
    for (double f : t.hand_force_x_N)
      r.peak_hand_force_N = std::max(r.peak_hand_force_N, std::abs(f));
    r.max_base_tilt_rad = std::max(r.max_base_tilt_rad, t.base_tilt_rad);
  }
  for (int s = 0; s < 4; ++s) {
    r.rms_com_error_m[s] = count[s] > 0 ? std::sqrt(err2[s] / count[s]) : 0.0;
  }
  r.alpha_negative_fraction_23 = ticks23 > 0 ? static_cast<double>(alpha_neg) / ticks23 : 0.0;
  r.V_decay_rate_23_1_s = rate_n > 0 ? rate_sum / rate_n : 0.0;
  if (!rec.empty()) {
    const TickRecord& end = rec.back();
    r.final_com_height_m = end.com_m[2];
    r.final_com_height_ref_m = end.com_desired_m[2];
    r.final_base_tilt_rad = end.base_tilt_rad;
    r.final_base_pitch_rad = end.base_pitch_rad;
    using J = Model::Joint;
    r.final_torso_pitch_rad = end.robot_position_rad[static_cast<int>(J::torso_pitch)];
    for (J j : {J::torso_yaw, J::l_hip_yaw, J::r_hip_yaw}) {
      r.final_twist_rad =
          std::max(r.final_twist_rad, std::abs(end.robot_position_rad[static_cast<int>(j)]));
    }
    for (int j = 0; j < kN; ++j) {
      const auto& l = Model::kJointLimits[j];
      const double q = end.robot_position_rad[j];
      if (q < l.lower_rad + kAtStop_rad || q > l.upper_rad - kAtStop_rad)
        r.final_joints_at_stop |= 1u << j;
    }
    r.faults = end.faults;
    const sim::ContactSummary c = plant.contacts(sim::Agent::kRobot);
    r.final_ground_contacts = c.ground_contacts;
    r.final_ground_contacts_feet = c.ground_contacts_feet;
    r.final_chair_contacts = c.chair_contacts;
    r.final_chair_force_magnitude_N = c.chair_force_magnitude_N;
    r.final_chair_contacts_feet = c.chair_contacts_feet;
    r.final_chair_force_feet_N = c.chair_force_feet_N;
    r.final_feet_only = end.soles_only && end.chair_force_feet_N < kHeelTouchMax_N;
    // The verdicts hold over the final window, on every tick, not on the last sample.
    const auto lifted = [](const TickRecord& t) {
      return t.state == 4 && t.faults == 0 &&
             std::abs(t.com_m[2] - t.com_desired_m[2]) < kStandingComError_m;
    };
    const auto standing = [&](const TickRecord& t) {
      return lifted(t) && t.base_tilt_rad < kStandingTiltMax_rad && t.soles_only &&
             t.chair_force_feet_N < kHeelTouchMax_N;
    };
    const double window_start_s = end.time_s - kStandingWindow_s + 0.5 * dt;
    bool lifted_all = rec.front().time_s <= window_start_s;
    for (std::size_t k = rec.size(); k-- > 0 && rec[k].time_s >= window_start_s;) {
      const TickRecord& t = rec[k];
      lifted_all = lifted_all && lifted(t);
      ++r.window_ticks;
      r.window_misses[0] += t.state == 4 && t.faults == 0 ? 0 : 1;
      r.window_misses[1] += std::abs(t.com_m[2] - t.com_desired_m[2]) < kStandingComError_m ? 0 : 1;
      r.window_misses[2] += t.base_tilt_rad < kStandingTiltMax_rad ? 0 : 1;
      r.window_misses[3] += t.soles_only ? 0 : 1;
      r.window_misses[4] += t.chair_force_feet_N < kHeelTouchMax_N ? 0 : 1;
    }
    r.at_lift_height = lifted_all;
    std::size_t first = rec.size();
    while (first > 0 && standing(rec[first - 1])) --first;
    if (first < rec.size()) r.stood_from_s = rec[first].time_s;
    r.stood_up = r.stood_from_s >= 0.0 && r.stood_from_s <= window_start_s;
    double t4 = -1.0;
    for (const StateEntry& e : r.states) {
      if (e.state == 4) t4 = e.time_s;
    }
    if (t4 >= 0.0) {
      for (const TickRecord& t : rec) {
        if (t.time_s >= t4 && std::abs(t.com_m[2] - end.com_desired_m[2]) < 0.02) {
          r.time_to_stand_s = t.time_s;
          break;
        }
      }
    }
  }
}

}  // namespace

RunSummary run_sit_to_stand(const RunOptions& o) {
  const SimExperiment e = make_sim_experiment(o.experiment);
  const sim::Scene& scene = e.scene;
  const sim::PlantConfig& pc = e.plant;
  if (!sites_match_controller_frames(scene)) return {};
  sim::Plant plant(scene, pc);
  sim::SimBackend<kN, kN> backend(plant);
  if (backend.start() != hal::Status::kOk) {
    std::fprintf(stderr, "pact demo: the simulated backend refused to start\n");
    return {};
  }
  const firmware::ControllerConfig& cc = e.controller;
  auto controller = std::make_unique<Controller>(cc);
  partner::PartnerDriver<Model> driver(e.partner);

  auto sensors = std::make_unique<Controller::Sensors>();
  Controller::Commands robot_cmd{};
  hal::CommandFrame<kN> partner_cmd{};
  firmware::TickStatus status{};
  backend.read(*sensors);
  driver.start(sensors->partner);
  const bool ready = controller->init(*sensors);
  const hal::posix::MonotonicClock wall_clock;  // the plant's own clock stands still in a tick
  controller->time_solves_on(&wall_clock);
  auto alternatives = std::make_unique<ModelAlternatives<Model, Model>>();
  // The model check's alternatives (kModelCheckModelNames): every contact compliant with the
  // bench's material, the design note's rigid contacts on the thighs alone, and the
  // controller's model with the bar's loop.
  firmware::ContactModel compliant_scene = cc.contact_model;
  compliant_scene.point_stiffness_N_m = pc.contact.stiffness_N_m;
  compliant_scene.point_damping_N_s_m = pc.contact.damping_N_s_m;
  compliant_scene.design_note_on_feet = false;
  const firmware::ContactModel design_note = firmware::ContactModel::design_note();
  firmware::ContactModel with_loop = cc.contact_model;
  with_loop.rigid_bar_loop = true;
  const firmware::EndStopModel robot_stops_held{};
  // The partner's hand frames and their positions a tick ago and now, for the model check.
  const int kPartnerHands[2] = {static_cast<int>(Model::FrameId::l_hand_contact),
                                static_cast<int>(Model::FrameId::r_hand_contact)};
  std::array<std::array<Eigen::Vector3d, 2>, 2> partner_hand_m{};
  // Each agent's joint rates at the step's start (robot, partner), for the boards' friction.
  std::array<std::array<double, 32>, 2> dq_before{};
  // The partner's sensors with its boards' applied torques, for the check's eighth model.
  auto partner_applied = std::make_unique<hal::AgentSensors<kN>>();

  RunSummary summary;
  summary.hand_pull_threshold_N = cc.sit_to_stand.hand_pull_threshold_N;
  summary.force_filter_time_constant_s = cc.sit_to_stand.force_filter_time_constant_s;
  std::vector<TickRecord> records;
  const auto ticks = static_cast<std::int64_t>(std::llround(o.duration_s / pc.period_s));
  records.reserve(static_cast<std::size_t>(ticks));
  const std::int64_t period_ns = std::llround(pc.period_s * 1e9);
  const auto wall_start = std::chrono::steady_clock::now();
  const bool tty = isatty(fileno(stderr)) != 0;
  const int site_hands[2] = {static_cast<int>(hal::WrenchSite::kLeftHand),
                             static_cast<int>(hal::WrenchSite::kRightHand)};
  const int site_feet[2] = {static_cast<int>(hal::WrenchSite::kLeftFoot),
                            static_cast<int>(hal::WrenchSite::kRightFoot)};
  for (std::int64_t k = 0; k < ticks; ++k) {
    backend.read(*sensors);
    driver.command(sensors->partner, sensors->time_s, partner_cmd);
    backend.write_partner(partner_cmd);
    if (!ready) controller->raise_fault(firmware::kFaultNotInitialized);
    if (o.controller_inputs != nullptr) o.controller_inputs->push_back(*sensors);
    const auto tick_start = std::chrono::steady_clock::now();
    controller->tick(*sensors, robot_cmd, status);
    const double tick_us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - tick_start)
            .count();
    backend.write_robot(robot_cmd);
    // The controller's model's force at each wrench site, from the status's f*.
    const std::array<Eigen::Vector3d, hal::kNumWrenchSites> model_force_N =
        firmware::forces_at_sites<Model>(controller->contacts(), status.contact_count,
                                         status.contact_wrenches.data());
    ModelCheckTick check{};
    Eigen::Matrix<double, 6, 1> momentum_before = Eigen::Matrix<double, 6, 1>::Zero();
    if (o.model_check != nullptr) {
      check.time_s = sensors->time_s;
      check.state = status.faults == 0 ? static_cast<int>(status.state) : 0;  // 0: safe state
      check.model[0].force_N = model_force_N;
      for (int k = 0; k < 6; ++k) check.model[0].momentum_rate(k) = status.chi_rate_model[k];
      momentum_before = plant.centroidal_momentum(sim::Agent::kRobot);
      check.joints = std::min(kN, kModelCheckMaxJoints);
      for (int j = 0; j < check.joints; ++j)
        check.plant.joint_accel_rad_s2[j] = plant.joint_velocity_rad_s(sim::Agent::kRobot, j);
      for (int j = 0; j < kN; ++j) {
        dq_before[0][j] = plant.joint_velocity_rad_s(sim::Agent::kRobot, j);
        dq_before[1][j] = plant.joint_velocity_rad_s(sim::Agent::kPartner, j);
      }
      check.plant.base_angular_accel_rad_s2 =
          plant.base_velocity(sim::Agent::kRobot).tail<3>();  // a velocity until the step's end
      for (int hand = 0; hand < 2; ++hand) {
        partner_hand_m[hand][0] = partner_hand_m[hand][1];
        partner_hand_m[hand][1] =
            plant.frame_pose(sim::Agent::kPartner, kPartnerHands[hand]).translation();
      }
    }
    if (ReplayLog* log = o.replay_log) {
      log->joints = kN;
      if (k % log->snapshot_every_ticks == 0) log->snapshots.push_back(plant.save_state());
      log->robot.insert(log->robot.end(), robot_cmd.joints.begin(), robot_cmd.joints.end());
      log->partner.insert(log->partner.end(), partner_cmd.joints.begin(), partner_cmd.joints.end());
    }
    if (const int st = static_cast<int>(status.state); st >= 1 && st <= 4) {
      summary.tick_mean_us[st - 1] += tick_us;  // a sum until the end of the run
      summary.tick_max_us[st - 1] = std::max(summary.tick_max_us[st - 1], tick_us);
      ++summary.tick_count[st - 1];
    }
    if (status.faults == 0 && (status.state == firmware::SitToStandState::kTransferToFeet ||
                               status.state == firmware::SitToStandState::kLift)) {
      const double solve_us = 1e6 * status.qp_solve_time_s;
      summary.qp_solve_mean_us += solve_us;  // sums until the end of the run
      summary.qp_solve_max_us = std::max(summary.qp_solve_max_us, solve_us);
      summary.qp_iterations_mean += status.qp_iterations;
      summary.qp_active_mean += status.qp_active_constraints;
      summary.qp_iterations_max = std::max(summary.qp_iterations_max, status.qp_iterations);
      ++summary.qp_ticks;
    }

    if (status.faults != 0 && summary.first_fault_s < 0.0) summary.first_fault_s = sensors->time_s;
    TickRecord t{};
    t.time_s = sensors->time_s;
    t.state = static_cast<int>(status.state);
    t.faults = status.faults;
    const Eigen::Vector3d com = plant.center_of_mass_m(sim::Agent::kRobot);  // ground truth
    t.com_m = {com.x(), com.y(), com.z()};
    t.com_desired_m = status.com_desired_m;
    t.com_estimated_m = status.com_m;
    for (int i = 0; i < 6; ++i) {
      t.momentum[i] = status.chi[i];
      t.momentum_desired[i] = status.chi_desired[i];
      t.momentum_rate_model[i] = status.chi_rate_model[i];
    }
    t.alpha = status.alpha;
    t.V = status.V;
    for (int j = 0; j < kN; ++j) {
      t.robot_torque_Nm[j] = status.torque_command_Nm[j];
      t.partner_torque_Nm[j] = plant.applied_torque_Nm(sim::Agent::kPartner, j);
      t.robot_position_rad[j] = sensors->robot.joints[j].position_rad;
      t.partner_position_rad[j] = sensors->partner.joints[j].position_rad;
    }
    const auto& frames = scene.robot.sites.wrench_frame;
    for (int s = 0; s < 2; ++s) {
      const auto& w = sensors->robot.wrenches[site_hands[s]].wrench;
      const Eigen::Vector3d hand_force_N =
          plant.frame_pose(sim::Agent::kRobot, frames[site_hands[s]]).linear() *
          Eigen::Vector3d(w[0], w[1], w[2]);
      t.hand_force_x_N[s] = hand_force_N.x();
      t.hand_force_z_N[s] = hand_force_N.z();
      const auto& f = sensors->robot.wrenches[site_feet[s]].wrench;
      t.foot_force_z_N[s] = (plant.frame_pose(sim::Agent::kRobot, frames[site_feet[s]]).linear() *
                             Eigen::Vector3d(f[0], f[1], f[2]))
                                .z();
    }
    for (int s = 0; s < 2; ++s) t.hand_force_x_model_N[s] = model_force_N[site_hands[s]].x();
    const sim::ContactSummary c = plant.contacts(sim::Agent::kRobot);
    t.soles_only = c.ground_contacts > 0 && c.ground_contacts == c.ground_contacts_feet &&
                   c.chair_contacts == c.chair_contacts_feet;
    t.chair_force_feet_N = c.chair_force_feet_N;
    t.chair_force_N = c.chair_normal_force_N;
    t.chair_force_magnitude_N = c.chair_force_magnitude_N;
    const Eigen::Isometry3d base = plant.base_pose(sim::Agent::kRobot);
    t.base_tilt_rad = tilt_of(base);
    t.base_pitch_rad = pitch_of(base);
    t.sole_x_m =
        0.5 * (plant.frame_pose(sim::Agent::kRobot, frames[site_feet[0]]).translation().x() +
               plant.frame_pose(sim::Agent::kRobot, frames[site_feet[1]]).translation().x());
    const Eigen::Vector3d hands_m =
        0.5 * (plant.frame_pose(sim::Agent::kRobot, frames[site_hands[0]]).translation() +
               plant.frame_pose(sim::Agent::kRobot, frames[site_hands[1]]).translation());
    t.hand_m = {hands_m.x(), hands_m.y(), hands_m.z()};
    if (t.state >= 3) {
      summary.max_foot_slip_m_s = std::max(summary.max_foot_slip_m_s, c.max_slip_m_s);
    } else if (t.time_s > 0.5) {  // after the first settling on the seat
      summary.max_seat_slip_m_s = std::max(summary.max_seat_slip_m_s, c.max_chair_slip_m_s);
    }
    records.push_back(t);

    if (o.progress && k % 500 == 0) {
      // On a terminal one line rewritten in place; in a log file a line per update.
      std::fprintf(stderr, "%s  t = %5.1f s  state %d  CoM z %.3f m (ref %.3f)  alpha %+7.2f%s",
                   tty ? "\r" : "", t.time_s, t.state, t.com_m[2], t.com_desired_m[2], t.alpha,
                   tty ? "  " : "\n");
    }
    backend.clock().sleep_until_ns((k + 1) * period_ns);
    if (o.model_check != nullptr) {  // what the step did
      const auto& sites = scene.robot.sites.wrench_frame;
      for (int site = 0; site < hal::kNumWrenchSites; ++site) {
        const hal::WrenchSample w = plant.wrench_now(sim::Agent::kRobot, site);
        check.plant.force_N[site] = plant.frame_pose(sim::Agent::kRobot, sites[site]).linear() *
                                    Eigen::Vector3d(w.wrench[0], w.wrench[1], w.wrench[2]);
      }
      const double h = pc.period_s;
      for (int j = 0; j < check.joints; ++j) {
        check.plant.joint_accel_rad_s2[j] = (plant.joint_velocity_rad_s(sim::Agent::kRobot, j) -
                                             check.plant.joint_accel_rad_s2[j]) /
                                            h;
      }
      check.plant.base_angular_accel_rad_s2 = (plant.base_velocity(sim::Agent::kRobot).tail<3>() -
                                               check.plant.base_angular_accel_rad_s2) /
                                              h;
      // The hands' acceleration at the step's start: the second difference of their positions
      // before the last step, now and after this one (zero on the first tick).
      for (int hand = 0; hand < 2; ++hand) {
        const Eigen::Vector3d after =
            plant.frame_pose(sim::Agent::kPartner, kPartnerHands[hand]).translation();
        check.plant.partner_hand_accel_m_s2[hand] =
            k == 0
                ? Eigen::Vector3d::Zero()
                : Eigen::Vector3d(
                      (after - 2.0 * partner_hand_m[hand][1] + partner_hand_m[hand][0]) / (h * h));
      }
      if (check.state != 0) {
        // The controller's accelerations: its own contact model on its own tick, as the
        // status carries its wrenches and momentum rate but not its accelerations.
        const ModelPrediction own =
            alternatives->predict(*controller, cc.contact_model, sensors->robot, sensors->partner,
                                  status.torque_command_Nm, pc.period_s);
        check.model[0].joint_accel_rad_s2 = own.joint_accel_rad_s2;
        check.model[0].base_angular_accel_rad_s2 = own.base_angular_accel_rad_s2;
        check.model[0].partner_hand_accel_m_s2 = own.partner_hand_accel_m_s2;
        check.model[1] =
            alternatives->predict(*controller, compliant_scene, sensors->robot, sensors->partner,
                                  status.torque_command_Nm, pc.period_s);
        check.model[2] =
            alternatives->predict(*controller, design_note, sensors->robot, sensors->partner,
                                  status.torque_command_Nm, pc.period_s);
        check.model[3] =
            alternatives->predict(*controller, cc.contact_model, sensors->robot, sensors->partner,
                                  status.torque_command_Nm, pc.period_s, &robot_stops_held);
        check.model[4] =
            alternatives->predict(*controller, cc.contact_model, sensors->robot, sensors->partner,
                                  status.torque_command_Nm, pc.period_s, nullptr, BarShare::kNone);
        check.model[5] =
            alternatives->predict(*controller, with_loop, sensors->robot, sensors->partner,
                                  status.torque_command_Nm, pc.period_s);
        // What an agent's boards put on its links over the step: the torque loop's output and
        // the gearbox's friction at the step's start (JointBoard). The controller's model takes
        // the robot's to be its command and the partner's to be its one-tick-old reading.
        const sim::BoardConfig& b = pc.boards;
        auto applied_Nm = [&](sim::Agent a, int j) {
          const double dq = dq_before[a == sim::Agent::kRobot ? 0 : 1][j];
          const double coulomb =
              b.coulomb_velocity_rad_s > 0.0 ? std::tanh(dq / b.coulomb_velocity_rad_s) : 0.0;
          return plant.applied_torque_Nm(a, j) - b.viscous_friction_Nm_s_rad * dq -
                 b.coulomb_friction_Nm * coulomb;
        };
        std::array<double, 32> applied{};
        for (int j = 0; j < kN; ++j) applied[j] = applied_Nm(sim::Agent::kRobot, j);
        check.model[6] = alternatives->predict(*controller, cc.contact_model, sensors->robot,
                                               sensors->partner, applied, pc.period_s);
        *partner_applied = sensors->partner;
        for (int j = 0; j < kN; ++j)
          partner_applied->joints[j].torque_Nm = applied_Nm(sim::Agent::kPartner, j);
        check.model[7] =
            alternatives->predict(*controller, cc.contact_model, sensors->robot, *partner_applied,
                                  status.torque_command_Nm, pc.period_s);
        check.model[8] = alternatives->predict(*controller, cc.contact_model, sensors->robot,
                                               sensors->partner, status.torque_command_Nm,
                                               pc.period_s, nullptr, BarShare::kAlways);
      }
      check.plant.momentum_rate =
          (plant.centroidal_momentum(sim::Agent::kRobot) - momentum_before) / pc.period_s;
      o.model_check->ticks.push_back(check);
    }
  }
  if (o.progress && tty) std::fprintf(stderr, "\n");
  for (int st = 0; st < 4; ++st) {
    if (summary.tick_count[st] > 0) summary.tick_mean_us[st] /= summary.tick_count[st];
  }
  if (summary.qp_ticks > 0) {
    const double n = static_cast<double>(summary.qp_ticks);
    summary.qp_solve_mean_us /= n;
    summary.qp_iterations_mean /= n;
    summary.qp_active_mean /= n;
  }
  summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  summary.real_time_factor = summary.wall_time_s > 0.0 ? o.duration_s / summary.wall_time_s : 0.0;
  summary.qp_failures = controller->qp_failures();
  summary.plant_cost = plant.cost();
  summarize(plant, summary, records);
  if (o.keep_records) summary.records = std::move(records);
  return summary;
}

const char* to_string(ControlMode m) {
  switch (m) {
    case ControlMode::kPartnerAware:
      return "partner_aware";
    case ControlMode::kCancel:
      return "cancel";
    case ControlMode::kRobotOnly:
      return "robot_only";
  }
  return "?";
}

bool parse_control_mode(const std::string& s, ControlMode& out) {
  for (ControlMode m :
       {ControlMode::kPartnerAware, ControlMode::kCancel, ControlMode::kRobotOnly}) {
    if (s == to_string(m)) {
      out = m;
      return true;
    }
  }
  return false;
}

}  // namespace pact::demo
