# The simulated plant and the sit-to-stand in simulation (label: sim).
function(pact_sim_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main pact_warnings)
  gtest_discover_tests(${name} TEST_PREFIX "${name}." PROPERTIES LABELS sim DISCOVERY_TIMEOUT 60)
endfunction()

pact_sim_test(plant_test pact_sim pact_model_pact_icub)
pact_sim_test(sit_to_stand_sim_test pact_sit_to_stand_run)
pact_sim_test(base_lean_test pact_sit_to_stand_run)
pact_sim_test(partner_driver_test pact_partner_driver pact_model_pact_icub)
pact_sim_test(plant_convergence_test pact_sit_to_stand_run)
pact_sim_test(converged_bench_test pact_sit_to_stand_run)
pact_sim_test(model_check_test pact_sit_to_stand_run)
