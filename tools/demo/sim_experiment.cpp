#include "sim_experiment.hpp"

#include "pact/sim/agent_model.hpp"
#include "pact/sim/sit_to_stand_scene.hpp"
#include "pact_icub_algorithms.hpp"

namespace pact::demo {

SimExperiment make_sim_experiment(const ExperimentOptions& o) {
  using Model = model::pact_icub::Model;
  sim::SceneOptions so;
  so.robot_mass_error = o.robot_mass_error;
  so.bar = o.bar;
  SimExperiment e{
      sim::make_sit_to_stand_scene(sim::describe_agent<Model>(), sim::describe_agent<Model>(), so),
      {},
      {},
      {}};
  e.plant.noise.enabled = o.sensor_noise;
  e.plant.one_tick_delay = o.one_tick_delay;
  e.controller.mode = o.mode;
  e.controller.bar_held = o.bar;
  e.controller.period_s = e.plant.period_s;
  const Eigen::Isometry3d ra = sim::start_pose(e.scene, sim::Agent::kRobot, "l_upper_leg_contact");
  const Eigen::Isometry3d pa = sim::start_pose(e.scene, sim::Agent::kPartner, "l_sole");
  e.controller.robot_anchor_R = ra.linear();
  e.controller.robot_anchor_p_m = ra.translation();
  e.controller.partner_anchor_R = pa.linear();
  e.controller.partner_anchor_p_m = pa.translation();
  e.partner.mode = o.partner;
  return e;
}

}  // namespace pact::demo
