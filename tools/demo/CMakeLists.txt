# The simulated sit-to-stand: one run as a library (the demo and the sim tests share it) and
# the pact_demo executable.
add_library(pact_sit_to_stand_run STATIC sit_to_stand_run.cpp demo_output.cpp
  robustness_table.cpp sim_experiment.cpp plant_study.cpp model_check.cpp)
target_include_directories(pact_sit_to_stand_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pact_sit_to_stand_run PUBLIC pact_firmware pact_partner_driver pact_sim
  PRIVATE pact_hal_posix pact_warnings)

add_executable(pact_demo main.cpp)
target_link_libraries(pact_demo PRIVATE pact_sit_to_stand_run pact_warnings)
