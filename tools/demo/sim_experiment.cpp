#include "sim_experiment.hpp"

#include <stdexcept>
#include <string>

#include "pact/sim/agent_model.hpp"
#include "pact/sim/sit_to_stand_scene.hpp"
#include "pact_icub_algorithms.hpp"

namespace pact::demo {

SimExperiment make_sim_experiment(const ExperimentOptions& o) {
  using Model = model::pact_icub::Model;
  sim::SceneOptions so;
  so.robot_mass_error = o.robot_mass_error;
  so.robot_mass_error_seed = o.robot_mass_error_seed;
  so.bar = o.bar;
  SimExperiment e{
      sim::make_sit_to_stand_scene(sim::describe_agent<Model>(), sim::describe_agent<Model>(), so),
      o.plant,
      {},
      {}};
  e.controller.mode = o.mode;
  e.controller.bar_held = o.bar;
  e.controller.momentum_observer.enabled = o.standing_tasks;
  e.controller.base_orientation.enabled = o.standing_tasks;
  e.controller.standing_posture.enabled = o.standing_tasks;
  e.controller.period_s = e.plant.period_s;
  // The controller's grip on the bar is the bench's (ContactModel says why the soles and
  // thighs are rigid).
  firmware::ContactModel& cm = e.controller.contact_model;
  cm = o.contact_model;
  const bool compliant_grip = e.plant.grip.stiffness_N_m > 0.0 && cm.from_sensors;
  cm.grip_stiffness_N_m = compliant_grip ? e.plant.grip.stiffness_N_m : 0.0;
  cm.grip_damping_N_s_m = compliant_grip ? e.plant.grip.damping_N_s_m : 0.0;
  cm.grip_stiffness_Nm_rad = compliant_grip ? e.plant.grip.rotational_stiffness_Nm_rad : 0.0;
  cm.grip_damping_Nm_s_rad = compliant_grip ? e.plant.grip.rotational_damping_Nm_s_rad : 0.0;
  const Eigen::Isometry3d ra = sim::start_pose(e.scene, sim::Agent::kRobot, "l_upper_leg_contact");
  const Eigen::Isometry3d pa = sim::start_pose(e.scene, sim::Agent::kPartner, "l_sole");
  e.controller.robot_anchor_R = ra.linear();
  e.controller.robot_anchor_p_m = ra.translation();
  e.controller.partner_anchor_R = pa.linear();
  e.controller.partner_anchor_p_m = pa.translation();
  e.partner.mode = o.partner;
  // The helper's arms hold their own weight while they yield (the driver needs its boards' arm
  // stiffness to turn the arms' gravity torques into reference offsets).
  e.partner.arm_position_kp_Nm_rad = e.plant.boards.arm_position_kp_Nm_rad;
  e.partner.position_kp_Nm_rad = e.plant.boards.position_kp_Nm_rad;
  e.partner.pull_force_N = o.partner_pull_force_N;
  adapt_to_scene(e, o);
  return e;
}

void adapt_to_scene(SimExperiment& e, const ExperimentOptions& o) {
  // The seated states hold the posture the scene seats the robot in (its feet drawn back, its
  // arms off their stops): the design note's, pulled back toward it by the postural PD, would
  // push the feet forward and the arms into their stops.
  firmware::SitToStandConfig& st = e.controller.sit_to_stand;
  const sim::AgentSetup& robot = e.scene.robot;
  auto seated = [&](const char* joint) {
    for (std::size_t j = 0; j < robot.model.joints.size(); ++j) {
      if (robot.model.joints[j].name == joint) return robot.pose.joints_rad[j];
    }
    // A model without the joint would silently get a 0 rad posture: refuse it instead.
    throw std::invalid_argument(std::string("sim experiment: the robot model has no joint '") +
                                joint + "' to take the seated posture from");
  };
  for (int s = 0; s < 2; ++s) {
    firmware::PostureReference& p = st.states[s].posture_rad;
    p.knee = seated("l_knee");
    p.ankle_pitch = seated("l_ankle_pitch");
    p.shoulder_pitch = seated("l_shoulder_pitch");
    p.elbow = seated("l_elbow");
  }
  // The design note's CoM moves are the authors' robot's; this one's geometry needs others
  // (docs/simulation.md has the measurements):
  // - state 2: +5 cm puts the CoM over the soles, 5 cm ahead of it seated (the note's 11.7 cm
  //   lies beyond what leaning reaches with the hands on the bar);
  // - state 2 -> 3 at 80 N on the feet: the seated law does not press them (they are not its
  //   contacts), so they carry only what the lean puts there, 80-110 N, never the note's 150;
  // - state 4: +16 cm up; +22 cm would put the CoM 4 cm above where this model's straight legs
  //   can hold it (0.546 m over the soles), and the knees ran into their stops reaching for it.
  st.states[1].com_delta_m.x() = 0.05;
  st.feet_loaded_threshold_N = 80.0;
  st.states[3].com_delta_m.z() = 0.16;
  if (o.force_filter_s >= 0.0) st.force_filter_time_constant_s = o.force_filter_s;
  // The QP's friction pyramid at half the plant's 1/3, a value found on the earlier bench and not
  // derived; docs/simulation.md has what the controller's 0.3 gives on this bench.
  e.controller.qp.friction_coefficient = 0.15;
}

}  // namespace pact::demo
