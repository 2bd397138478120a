// What a HAL backend brings to the firmware executable: the backend itself, the controller's
// configuration for the robot it drives, and optionally a companion (the simulated partner's
// driver). The executable picks one at start from the config's `backend` key.
#pragma once

#include <memory>
#include <string>

#include "control/sit_to_stand_controller.hpp"
#include "pact/hal/backend.hpp"
#include "pact_icub_algorithms.hpp"
#include "runtime/loop_companion.hpp"
#include "runtime_config.hpp"

namespace pact::daemon {

class LoopObserver;
struct RunReport;

using Model = model::pact_icub::Model;
inline constexpr int kJoints = Model::kNumJoints;
using Controller = firmware::SitToStandController<Model, Model>;
using Backend = hal::Backend<kJoints, kJoints>;
using Companion = firmware::LoopCompanion<kJoints, kJoints>;

class Target {
 public:
  virtual ~Target() = default;
  virtual Backend& backend() = 0;
  virtual Companion* companion() = 0;  // nullptr when there is none
  // Called once with the first sensor frame, before the loop starts.
  virtual void prepare(const Backend::Sensors& first) = 0;
  virtual firmware::ControllerConfig controller_config() const = 0;
  // Why start() failed, if the backend says (which bus, which step).
  virtual std::string start_error() const { return {}; }
  // The backend's own counters, after the loop (buses, devices that faulted).
  virtual void report(RunReport&) const {}
};

// The in-process ODE plant (nullptr with `error` set if this build has no simulation).
// `wall` paces the plant unless config.sim.lockstep.
// `observer` (optional) is told when the plant's physics runs.
std::unique_ptr<Target> make_sim_target(const daemon::RuntimeConfig& config, hal::Clock& wall,
                                        LoopObserver* observer, std::string& error);

// Joint boards and sensors on SocketCAN buses, as `can.map` places them (nullptr with `error`
// naming the file and the problem: a bad map, or a bus over its load limit).
std::unique_ptr<Target> make_socketcan_target(const daemon::RuntimeConfig& config,
                                              std::string& error);

}  // namespace pact::daemon
