# The CAN protocol as pure code (label: can): message round trips, malformed frames, the bus
# map and its load, the calibration file.
function(pact_can_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE pact_canopen GTest::gtest_main pact_warnings)
  gtest_discover_tests(${name} TEST_PREFIX "${name}." PROPERTIES LABELS can)
endfunction()

pact_can_test(messages_test)
pact_can_test(bus_map_test)
pact_can_test(sdo_value_test)
pact_can_test(calibration_test)

add_executable(candump_line_test candump_line_test.cpp)
target_link_libraries(candump_line_test PRIVATE pact_candump GTest::gtest_main pact_warnings)
gtest_discover_tests(candump_line_test TEST_PREFIX "candump_line_test." PROPERTIES LABELS can)
