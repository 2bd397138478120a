# pact_can_emulator: every joint board, F/T sensor and IMU of both robots on CAN buses, backed by
# the ODE plant (the hardware-in-the-loop rehearsal), with fault injection.
add_library(pact_can_emulator_lib STATIC board_emulator.cpp experiment_bus_map.cpp)
target_include_directories(pact_can_emulator_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pact_can_emulator_lib PUBLIC pact_socketcan pact_sim
  PRIVATE pact_model_pact_icub pact_warnings)

add_executable(pact_can_emulator main.cpp)
target_link_libraries(pact_can_emulator PRIVATE pact_can_emulator_lib pact_sit_to_stand_run
  pact_model_pact_icub pact_warnings)
