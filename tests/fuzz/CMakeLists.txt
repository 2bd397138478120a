# libFuzzer targets (clang; tools/pact fuzz): the CAN frame decoder, pactd's configuration, the
# CAN bus map and the joint calibration file. Seed corpora are in corpus/<target>/. Each target
# compiles only the parser it fuzzes, so the fuzz build does not build the model.
function(pact_fuzz_target name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -g -O1)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

pact_fuzz_target(fuzz_can_decode ${PROJECT_SOURCE_DIR}/hal/socketcan/src/messages.cpp)
target_include_directories(fuzz_can_decode PRIVATE ${PROJECT_SOURCE_DIR}/hal/socketcan/include)
pact_fuzz_target(fuzz_bus_map ${PROJECT_SOURCE_DIR}/hal/socketcan/src/bus_map.cpp)
target_include_directories(fuzz_bus_map PRIVATE ${PROJECT_SOURCE_DIR}/hal/socketcan/include)
pact_fuzz_target(fuzz_runtime_config ${PROJECT_SOURCE_DIR}/tools/pactd/runtime_config.cpp)
target_include_directories(fuzz_runtime_config PRIVATE ${PROJECT_SOURCE_DIR}/tools/pactd)
pact_fuzz_target(fuzz_calibration ${PROJECT_SOURCE_DIR}/hal/socketcan/src/calibration.cpp)
target_include_directories(fuzz_calibration PRIVATE ${PROJECT_SOURCE_DIR}/hal/socketcan/include)
