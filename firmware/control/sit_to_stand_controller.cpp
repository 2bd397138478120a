// The controller compiled once for the experiment's pair (both agents pact_icub): under the
// firmware flags (no exceptions, no RTTI), and for every user of that pair, which compiles only
// the class's declaration.
#include "control/sit_to_stand_controller_impl.hpp"

#include "pact_icub_algorithms.hpp"

namespace pact::firmware {

template class SitToStandController<model::pact_icub::Model, model::pact_icub::Model>;

}  // namespace pact::firmware
