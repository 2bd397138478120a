// The bus map of the two-robot experiment for a given tick rate: every joint, wrench site and
// IMU of both agents, packed bus after bus up to the load limit, on interfaces <prefix>0,
// <prefix>1, ... As text, in the bus-map format (docs/can-protocol.md), for pactd and the
// board emulator to read.
#pragma once

#include <string>

namespace pact::emulator {

// Returns the map's text; `buses` is set to how many buses it needs.
std::string experiment_bus_map(double period_s, double max_load, const std::string& prefix,
                               int& buses);

}  // namespace pact::emulator
