# The real-time runtime (label: rt): rings, deadlines, configuration, the loop with operator
# requests, the operator socket, the log, and a full run of pactd's loop on the ODE plant.
function(pact_rt_test name)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN} pact_test_allocation_counter GTest::gtest_main
    pact_warnings)
  gtest_discover_tests(${name} TEST_PREFIX "${name}." PROPERTIES LABELS rt DISCOVERY_TIMEOUT 60)
endfunction()

pact_rt_test(spsc_ring_test pact_runtime)
pact_rt_test(tick_timer_test pact_runtime)
pact_rt_test(runtime_config_test pact_daemon)
pact_rt_test(fixed_rate_loop_test pact_runtime pact_hal_fake)
pact_rt_test(operator_socket_test pact_daemon pact_hal_fake)
pact_rt_test(log_reader_test pact_log_reader)
pact_rt_test(realtime_thread_test pact_hal_posix)
if(PACT_WITH_SIM)
  pact_rt_test(firmware_run_test pact_daemon pact_log_reader)
endif()
