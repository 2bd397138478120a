# The CAN backend. pact_canopen is the protocol as pure code (frames, typed messages, the bus
# map and its load); no sockets, so it is fuzzed and tested anywhere.
add_library(pact_canopen STATIC src/messages.cpp src/bus_map.cpp src/calibration.cpp)
target_include_directories(pact_canopen PUBLIC include)
target_link_libraries(pact_canopen PRIVATE pact_warnings)

# The SocketCAN side (Linux only): one CAN_RAW socket per bus.
add_library(pact_socketcan STATIC src/socketcan_bus.cpp src/node_setup.cpp)
target_include_directories(pact_socketcan PUBLIC include)
target_link_libraries(pact_socketcan PUBLIC pact_canopen PRIVATE pact_warnings)

# The HAL backend over several buses (header-only template on the agents' joint counts).
add_library(pact_socketcan_backend INTERFACE)
target_link_libraries(pact_socketcan_backend INTERFACE pact_socketcan pact_hal pact_hal_posix)
