# SocketCAN over a kernel CAN stack (label: vcan). The binaries need vcan interfaces, which
# this project's CI machine lacks, so ctest runs them through run_vcan_tests.sh: natively on a
# host with vcan, otherwise inside a qemu VM with Debian's stock kernel (cached in vm-cache/).
add_executable(socketcan_bus_test socketcan_bus_test.cpp)
target_link_libraries(socketcan_bus_test PRIVATE pact_socketcan GTest::gtest_main pact_warnings)
set(pact_vcan_tests socketcan_bus_test)
# The hardware-in-the-loop run (emulator + firmware over vcan): Release builds only, as the
# VM emulates the CPU and a sanitizer build would take minutes.
if(PACT_WITH_SIM AND NOT PACT_SANITIZE)
  add_executable(hil_test hil_test.cpp)
  target_link_libraries(hil_test PRIVATE pact_daemon pact_can_emulator_lib pact_sit_to_stand_run
    pact_log_reader pact_model_pact_icub GTest::gtest_main pact_warnings)
  list(APPEND pact_vcan_tests hil_test)
  # The executables themselves as separate processes: pactd and the emulator (and the CAN
  # tool). The VM puts them next to the test; natively the test finds them in the build.
  add_executable(pactd_over_can_test pactd_over_can_test.cpp)
  target_link_libraries(pactd_over_can_test PRIVATE pact_daemon pact_can_emulator_lib
    pact_log_reader pact_model_pact_icub GTest::gtest_main pact_warnings)
  target_compile_definitions(pactd_over_can_test PRIVATE
    PACT_PACTD_EXE="$<TARGET_FILE:pactd>" PACT_EMULATOR_EXE="$<TARGET_FILE:pact_can_emulator>"
    PACT_CAN_TOOL_EXE="$<TARGET_FILE:pact_can_tool>")
  add_dependencies(pactd_over_can_test pactd pact_can_emulator pact_can_tool)
  list(APPEND pact_vcan_tests pactd_over_can_test)
  set(pact_vcan_helpers pactd pact_can_emulator pact_can_tool)
  # The whole sit-to-stand over vcan (label hil_long, not in tools/pact test: about 12 minutes
  # in the VM). Run it with `ctest --test-dir build -L hil_long -V`.
  add_executable(sit_to_stand_over_can_test sit_to_stand_over_can_test.cpp)
  target_link_libraries(sit_to_stand_over_can_test PRIVATE pact_can_emulator_lib pact_log_reader
    pact_model_pact_icub GTest::gtest_main pact_warnings)
  target_compile_definitions(sit_to_stand_over_can_test PRIVATE
    PACT_PACTD_EXE="$<TARGET_FILE:pactd>" PACT_EMULATOR_EXE="$<TARGET_FILE:pact_can_emulator>")
  add_dependencies(sit_to_stand_over_can_test pactd pact_can_emulator)
endif()
list(TRANSFORM pact_vcan_tests PREPEND "$<TARGET_FILE:" OUTPUT_VARIABLE files)
list(TRANSFORM files APPEND ">")
set(helpers "")
foreach(h IN LISTS pact_vcan_helpers)
  list(APPEND helpers --with "$<TARGET_FILE:${h}>")
endforeach()
# The VM's own deadline below ctest's, so that a slow VM says so: the whole set took 474-498 s
# on this 2-core machine with a core to itself; tools/pact test runs it beside a build.
add_test(NAME vcan.socketcan_in_vm_or_native
  COMMAND env PACT_VCAN_VM_TIMEOUT=1500 bash ${CMAKE_CURRENT_SOURCE_DIR}/run_vcan_tests.sh
          --cache ${CMAKE_BINARY_DIR}/vm-cache ${helpers} ${files})
set_tests_properties(vcan.socketcan_in_vm_or_native PROPERTIES LABELS vcan TIMEOUT 1600)
if(TARGET sit_to_stand_over_can_test)
  add_test(NAME hil.sit_to_stand_over_vcan
    COMMAND env PACT_VCAN_VM_TIMEOUT=3300 bash ${CMAKE_CURRENT_SOURCE_DIR}/run_vcan_tests.sh
            --cache ${CMAKE_BINARY_DIR}/vm-cache --with $<TARGET_FILE:pactd>
            --with $<TARGET_FILE:pact_can_emulator> $<TARGET_FILE:sit_to_stand_over_can_test>)
  set_tests_properties(hil.sit_to_stand_over_vcan PROPERTIES LABELS hil_long TIMEOUT 3600)
endif()
