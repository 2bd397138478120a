# Controller core (label: controller): coupled dynamics against a dense KKT solve, the law
# against its Lyapunov equality, trajectories, state machine, estimator, the tick.
function(pact_controller_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE pact_firmware pact_hal_fake pact_test_allocation_counter
    GTest::gtest_main pact_warnings)
  gtest_discover_tests(${name} TEST_PREFIX "${name}." PROPERTIES LABELS controller)
endfunction()

pact_controller_test(coupled_dynamics_test)
pact_controller_test(min_jerk_test)
pact_controller_test(sit_to_stand_test)
pact_controller_test(base_estimator_test)
pact_controller_test(controller_tick_test)
pact_controller_test(allocation_counter_test)
pact_controller_test(control_tick_test)
pact_controller_test(saturation_test)
pact_controller_test(dual_active_set_qp_test)
pact_controller_test(mass_matrix_inverse_test)
pact_controller_test(constraint_factor_test)
pact_controller_test(momentum_observer_test)
pact_controller_test(joint_range_bounds_test)
pact_controller_test(standing_ramp_test)
