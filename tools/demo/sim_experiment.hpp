// The sit-to-stand experiment in simulation, as one description: the scene, the plant's
// settings, the controller's configuration (with each agent's start anchor from the scene) and
// the partner driver's. The demo's lockstep run and the firmware executable's sim backend
// both start from here, so they run the same experiment.
#pragma once

#include "control/controller_config.hpp"
#include "pact/sim/plant_config.hpp"
#include "pact/sim/scene.hpp"
#include "partner/partner_driver.hpp"

namespace pact::demo {

struct ExperimentOptions {
  firmware::ControlMode mode = firmware::ControlMode::kPartnerAware;
  partner::PartnerMode partner = partner::PartnerMode::kHelping;
  double robot_mass_error = 0.0;       // the plant's links differ from the controller's model
  unsigned robot_mass_error_seed = 7;  // which links are the heavier (sit_to_stand_scene.hpp)
  bool bar = true;
  // The controller's standing tasks (momentum observer and base orientation) after the lift.
  bool standing_tasks = true;
  // The bench: the plant's solver, contacts, joint boards, sensor noise and delay.
  sim::PlantConfig plant{};
  // The helping partner's pull at each hand (PartnerDriverConfig::pull_force_N), held by feel:
  // 25 N, two and a half times the state machine's 10 N threshold.
  double partner_pull_force_N = 25.0;
  // The state machine's force filter (s); < 0: the firmware's (50 ms).
  double force_filter_s = -1.0;
  // The controller's model of the contacts; its grip is set to the bench's.
  firmware::ContactModel contact_model{};

  // The bench the stand-up was first tuned on, whole: its plant
  // (sim::PlantConfig::unconverged_quickstep40()), a partner that only moves, and the state
  // machine on single force samples, and the design note's contact model (its sensors read
  // mostly solver error, nothing to start from). State 1 ended there on the plant's force
  // noise: kept only
  // for the stand-up tests made on it, until the controller is made for the converged bench.
  static ExperimentOptions unconverged_bench() {
    ExperimentOptions o;
    o.plant = sim::PlantConfig::unconverged_quickstep40();
    o.partner_pull_force_N = 0.0;
    o.force_filter_s = 0.0;
    o.contact_model = firmware::ContactModel::design_note();
    return o;
  }
};

struct SimExperiment {
  sim::Scene scene;
  sim::PlantConfig plant;
  firmware::ControllerConfig controller;
  partner::PartnerDriverConfig partner;
};

SimExperiment make_sim_experiment(const ExperimentOptions& options);
// The state machine's design-note values adapted to this model and the scene (called by
// make_sim_experiment). Throws std::invalid_argument, naming the joint, if the robot's model
// lacks a joint whose seated angle it takes.
void adapt_to_scene(SimExperiment& e, const ExperimentOptions& options = {});

}  // namespace pact::demo
