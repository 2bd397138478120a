// Work another program would do on the same bus each tick, run inside the loop before the
// controller: in simulation, the partner robot's own driver. A real robot has none.
#pragma once

#include "pact/hal/backend.hpp"

namespace pact::firmware {

template <int kPartnerJoints, int kRobotJoints>
class LoopCompanion {
 public:
  using Backend = hal::Backend<kPartnerJoints, kRobotJoints>;
  virtual ~LoopCompanion() = default;
  virtual void before_control(const typename Backend::Sensors& sensors,
                              Backend& backend) noexcept = 0;
};

}  // namespace pact::firmware
