// The controller compiled once for the experiment's pair (both agents pact_icub), so the
// firmware library proves it builds under the firmware flags (no exceptions, no RTTI).
#include "control/sit_to_stand_controller.hpp"

#include "pact_icub_algorithms.hpp"

namespace pact::firmware {

template class SitToStandController<model::pact_icub::Model, model::pact_icub::Model>;

}  // namespace pact::firmware
