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
  bool sensor_noise = false;
  bool one_tick_delay = false;
  bool bar = true;
  // The controller's standing tasks (momentum observer and base orientation) after the lift.
  bool standing_tasks = true;
  // The plant's QuickStep iterations per substep (0: PlantConfig's default). More iterations
  // solve the contact and weld forces more exactly: the run should not depend on it.
  int plant_solver_iterations = 0;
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
void adapt_to_scene(SimExperiment& e);

}  // namespace pact::demo
