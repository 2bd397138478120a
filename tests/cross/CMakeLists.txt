# Cross builds only (label: cross): the robot PC's firmware executable is an arm64 ELF and
# links no host-only library (ODE, urdfdom, console_bridge).
add_test(NAME cross.pactd_is_a_target_binary_without_host_libraries
  COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:pactd> -DREADELF=${CMAKE_READELF}
          -DMACHINE=${PACT_CROSS_MACHINE} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_target_binary.cmake)
set_tests_properties(cross.pactd_is_a_target_binary_without_host_libraries PROPERTIES LABELS cross)
