# pactd, the firmware executable: the fixed-rate loop on a HAL backend chosen by configuration,
# with the logger thread and the operator socket. pact_daemon is that program as a library for
# the `rt` tests; backends are linked in as the build has them (no ODE on the robot PC).
add_library(pact_daemon STATIC firmware_app.cpp operator_server.cpp log_writer.cpp
  runtime_config.cpp socketcan_target.cpp)
target_include_directories(pact_daemon PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pact_daemon PUBLIC pact_runtime pact_hal_posix
  PRIVATE pact_socketcan_backend pact_partner_driver pact_warnings)
if(PACT_WITH_SIM)
  target_compile_definitions(pact_daemon PRIVATE PACT_HAVE_SIM)
  target_sources(pact_daemon PRIVATE sim_target.cpp)
  target_link_libraries(pact_daemon PRIVATE pact_sim pact_sit_to_stand_run pact_partner_driver)
else()
  target_sources(pact_daemon PRIVATE no_sim_target.cpp)
endif()

add_executable(pactd main.cpp)
target_link_libraries(pactd PRIVATE pact_daemon pact_warnings)
