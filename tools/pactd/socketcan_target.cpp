// The firmware executable's CAN backend: the bus map from `can.map`, its load checked at the
// tick rate, every bus opened through SocketCAN. The partner's driver runs as in simulation
// (the emulator plays the partner's boards too). In builds with the simulation, the agents'
// start anchors come from the experiment's scene, as the board emulator builds it.
#include <algorithm>
#include <cmath>
#include <string>

#include "firmware_app.hpp"
#include "pact/socketcan/calibration.hpp"
#include "pact/socketcan/socketcan_backend.hpp"
#include "partner_companion.hpp"
#include "target.hpp"
#ifdef PACT_HAVE_SIM
#include "sim_experiment.hpp"
#endif

namespace pact::daemon {

namespace {

class CanTarget final : public Target {
 public:
  CanTarget(const socketcan::BusMap& map, const socketcan::CanBackendSettings& s,
            const firmware::ControllerConfig& cc, const partner::PartnerDriverConfig& pc)
      : backend_(map, s), controller_(cc), partner_(pc) {}
  Backend& backend() override { return backend_; }
  Companion* companion() override { return &partner_; }
  void prepare(const Backend::Sensors& first) override { partner_.start(first); }
  firmware::ControllerConfig controller_config() const override { return controller_; }
  std::string start_error() const override { return backend_.last_error(); }
  void report(RunReport& r) const override {
    const socketcan::BusMap& map = backend_.map();
    for (int b = 0; b < map.bus_count; ++b) {
      const socketcan::BusCounters& c = backend_.bus(b).counters();
      r.buses.push_back(
          {map.buses[b].name, c.received, c.malformed, c.dropped, c.late, c.bus_off, c.restarted});
    }
    for (int i = 0; i < map.device_count; ++i) {
      const socketcan::DeviceStatus& d = backend_.device(i);
      if (d.faults_seen == 0) continue;
      r.device_faults.push_back(
          {socketcan::describe_node(map, d.spec), d.spec.bus, d.spec.node, d.faults_seen});
    }
  }

 private:
  socketcan::SocketCanBackend<kJoints, kJoints> backend_;
  firmware::ControllerConfig controller_;
  PartnerCompanion partner_;
};

}  // namespace

std::unique_ptr<Target> make_socketcan_target(const daemon::RuntimeConfig& c, std::string& error) {
  socketcan::BusMap map;
  const socketcan::DeviceNames names{model::pact_icub::kJointNames.data(),
                                     model::pact_icub::kNumJoints};
  if (!socketcan::load_bus_map(c.can.map_path, names, map, error)) {
    error = "can.map: " + error;
    return nullptr;
  }
  socketcan::JointCalibration calibration;  // nothing listed: no offset written
  if (!c.can.calibration_path.empty() &&
      !socketcan::load_calibration(c.can.calibration_path, names, calibration, error)) {
    error = "can.calibration: " + error;
    return nullptr;
  }
  if (!socketcan::check_bus_load(map, c.period_s, c.can.max_load, error)) {
    error = c.can.map_path + ": " + error;
    return nullptr;
  }
  socketcan::CanBackendSettings s;
  s.period_s = c.period_s;
  s.lost_after_ticks = static_cast<int>(c.can.lost_after_ticks);
  s.lockstep = c.can.lockstep;
  firmware::ControllerConfig cc;
  partner::PartnerDriverConfig pc;
#ifdef PACT_HAVE_SIM
  demo::ExperimentOptions o;
  demo::SimExperiment ex = demo::make_sim_experiment(o);
  cc = ex.controller;
  pc = ex.partner;
#endif
  cc.period_s = c.period_s;
  cc.momentum_observer.enabled = c.standing_tasks;
  cc.base_orientation.enabled = c.standing_tasks;
  cc.standing_posture.enabled = c.standing_tasks;
  if (c.force_filter_s >= 0.0) cc.sit_to_stand.force_filter_time_constant_s = c.force_filter_s;
  // What every joint board is told at start: the model's position limits and the torque
  // limit the controller saturates at (the board's own limit is then a second line); the
  // partner's boards, which run its position loops, also their gains (the experiment's).
  s.nodes.enabled = c.can.sdo_setup;
  for (int j = 0; j < kJoints && j < socketcan::kMaxAgentJoints; ++j) {
    const auto& l = model::pact_icub::kJointLimits[j];
    socketcan::JointBoardLimits b;
    b.torque_limit_Nm = std::min(cc.torque_limit_Nm, l.effort_Nm);
    b.position_min_rad = l.lower_rad;
    b.position_max_rad = l.upper_rad;
    auto calibrate = [&](socketcan::AgentId agent) {
      b.write_calibration = calibration.of(agent, j).listed;
      b.calibration_offset_rad = calibration.of(agent, j).offset_rad;
    };
    calibrate(socketcan::AgentId::kRobot);
    s.nodes.robot_joints[j] = b;
    calibrate(socketcan::AgentId::kPartner);
    b.torque_limit_Nm = l.effort_Nm;  // the partner is position-controlled by its own driver
#ifdef PACT_HAVE_SIM
    // The plant's boards' rule (sim_hal/src/joint_board.hpp): shoulders and elbows are arms.
    const std::string name = model::pact_icub::kJointNames[j];
    const bool arm =
        name.find("shoulder") != std::string::npos || name.find("elbow") != std::string::npos;
    b.position_kp_Nm_rad =
        arm ? ex.plant.boards.arm_position_kp_Nm_rad : ex.plant.boards.position_kp_Nm_rad;
    b.position_kd_Nm_s_rad =
        arm ? ex.plant.boards.arm_position_kd_Nm_s_rad : ex.plant.boards.position_kd_Nm_s_rad;
#endif
    s.nodes.partner_joints[j] = b;
  }
  if (!partner::parse_partner_mode(c.sim.partner.c_str(), pc.mode))
    pc.mode = partner::PartnerMode::kPassive;
  return std::make_unique<CanTarget>(map, s, cc, pc);
}

}  // namespace pact::daemon
