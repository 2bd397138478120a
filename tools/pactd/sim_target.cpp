// The firmware executable's simulated backend: the demo's experiment on the ODE plant, paced
// by the wall clock (or in lockstep), with the partner's driver as the loop's companion.
#include <cmath>
#include <memory>

#include "firmware_app.hpp"
#include "pact/sim/plant.hpp"
#include "pact/sim/sim_backend.hpp"
#include "partner_companion.hpp"
#include "sim_experiment.hpp"
#include "sit_to_stand_run.hpp"
#include "target.hpp"

namespace pact::daemon {

namespace {

class ForwardPhysics final : public sim::PhysicsObserver {
 public:
  explicit ForwardPhysics(LoopObserver* o) : observer_(o) {}
  void physics_begin() noexcept override { observer_->physics_begin(); }
  void physics_end() noexcept override { observer_->physics_end(); }

 private:
  LoopObserver* observer_;
};

class SimTarget final : public Target {
 public:
  SimTarget(const demo::SimExperiment& e, const daemon::RuntimeConfig& c, hal::Clock& wall,
            LoopObserver* observer)
      : experiment_(e),
        plant_(experiment_.scene, experiment_.plant),
        backend_(c.sim.lockstep ? std::make_unique<sim::SimBackend<kJoints, kJoints>>(plant_)
                                : std::make_unique<sim::SimBackend<kJoints, kJoints>>(
                                      plant_, wall, std::llround(c.period_s * 1e9))),
        partner_(experiment_.partner),
        physics_(observer) {
    if (observer) backend_->set_physics_observer(&physics_);
  }
  Backend& backend() override { return *backend_; }
  Companion* companion() override { return &partner_; }
  void prepare(const Backend::Sensors& first) override { partner_.start(first); }
  firmware::ControllerConfig controller_config() const override { return experiment_.controller; }

 private:
  demo::SimExperiment experiment_;
  sim::Plant plant_;
  std::unique_ptr<sim::SimBackend<kJoints, kJoints>> backend_;
  PartnerCompanion partner_;
  ForwardPhysics physics_;
};

}  // namespace

std::unique_ptr<Target> make_sim_target(const daemon::RuntimeConfig& c, hal::Clock& wall,
                                        LoopObserver* observer, std::string& error) {
  demo::ExperimentOptions o;
  if (!demo::parse_control_mode(c.controller_mode, o.mode) ||
      !partner::parse_partner_mode(c.sim.partner.c_str(), o.partner)) {
    error = "bad controller.mode or sim.partner";  // the config parser checks both already
    return nullptr;
  }
  o.robot_mass_error = c.sim.mass_error;
  o.plant.noise.enabled = c.sim.noise;
  o.plant.one_tick_delay = c.sim.one_tick_delay;
  if (c.sim.stepper == "quick") o.plant.solver.stepper = sim::Stepper::kQuick;
  if (c.sim.stepper == "exact") o.plant.solver.stepper = sim::Stepper::kExact;
  if (c.sim.substeps > 0) o.plant.solver.substeps = c.sim.substeps;
  if (c.sim.solver_iterations > 0) o.plant.solver.iterations = c.sim.solver_iterations;
  o.standing_tasks = c.standing_tasks;
  demo::SimExperiment e = demo::make_sim_experiment(o);
  if (c.force_filter_s >= 0.0)
    e.controller.sit_to_stand.force_filter_time_constant_s = c.force_filter_s;
  e.plant.period_s = c.period_s;
  e.controller.period_s = c.period_s;
  return std::make_unique<SimTarget>(e, c, wall, observer);
}

}  // namespace pact::daemon
