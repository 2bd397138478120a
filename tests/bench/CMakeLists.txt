# Google Benchmark programs (Release; `tools/pact bench`). Timing never decides a test.
find_package(benchmark REQUIRED)
add_executable(bench_model model_bench.cpp)
target_compile_definitions(bench_model PRIVATE
  PACT_BENCH_URDF="${PROJECT_SOURCE_DIR}/codegen/robots/pact_icub/pact_icub.urdf")
target_link_libraries(bench_model PRIVATE pact_model_pact_icub pact_reference benchmark::benchmark
  pact_warnings)

find_package(Threads REQUIRED)
add_executable(bench_tick tick_bench.cpp)
target_include_directories(bench_tick PRIVATE ../support)
target_link_libraries(bench_tick PRIVATE pact_firmware benchmark::benchmark Threads::Threads
  pact_warnings)
# The standing tick at the closed loop's operating point needs the simulated plant.
if(TARGET pact_sit_to_stand_run)
  target_link_libraries(bench_tick PRIVATE pact_sit_to_stand_run)
  target_compile_definitions(bench_tick PRIVATE PACT_BENCH_CLOSED_LOOP)
endif()

# The script that writes docs/benchmarks.md's tables from the programs' JSON, on fixed inputs.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME bench.tables_from_json
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/bench_tables_test.py)
set_tests_properties(bench.tables_from_json PROPERTIES LABELS bench)
