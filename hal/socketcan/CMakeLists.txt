# The CAN backend. pact_canopen is the protocol as pure code (frames, typed messages, the bus
# map and its load); no sockets, so it is fuzzed and tested anywhere.
add_library(pact_canopen STATIC src/messages.cpp src/bus_map.cpp)
target_include_directories(pact_canopen PUBLIC include)
target_link_libraries(pact_canopen PRIVATE pact_warnings)

# The SocketCAN side (Linux only): one CAN_RAW socket per bus.
add_library(pact_socketcan STATIC src/socketcan_bus.cpp)
target_include_directories(pact_socketcan PUBLIC include)
target_link_libraries(pact_socketcan PUBLIC pact_canopen PRIVATE pact_warnings)
