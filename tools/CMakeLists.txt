# tools/: executables that wire a backend to the firmware, and host utilities.
add_executable(pact_model_info model_info.cpp)
target_link_libraries(pact_model_info PRIVATE pact_model_pact_icub pact_warnings)

add_subdirectory(partner)
if(PACT_WITH_SIM)
  add_subdirectory(demo)
  add_subdirectory(can_emulator)
endif()
add_subdirectory(pactd)
add_subdirectory(log2csv)
add_subdirectory(can_tool)
