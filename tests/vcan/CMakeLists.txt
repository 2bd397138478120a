# SocketCAN over a kernel CAN stack (label: vcan). The binaries need vcan interfaces, which
# this project's CI machine lacks, so ctest runs them through run_vcan_tests.sh: natively on a
# host with vcan, otherwise inside a qemu VM with Debian's stock kernel (cached in vm-cache/).
set(pact_vcan_tests socketcan_bus_test)
foreach(name ${pact_vcan_tests})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE pact_socketcan GTest::gtest_main pact_warnings)
endforeach()
list(TRANSFORM pact_vcan_tests PREPEND "$<TARGET_FILE:" OUTPUT_VARIABLE files)
list(TRANSFORM files APPEND ">")
add_test(NAME vcan.socketcan_in_vm_or_native
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_vcan_tests.sh --cache ${CMAKE_BINARY_DIR}/vm-cache
          ${files})
set_tests_properties(vcan.socketcan_in_vm_or_native PROPERTIES LABELS vcan TIMEOUT 900)
