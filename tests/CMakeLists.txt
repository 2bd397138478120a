# Tests: GoogleTest, one ctest label per capability (codegen, controller, sim, rt, cross, can).
find_package(GTest REQUIRED)
include(GoogleTest)

# Counting operator new / malloc hooks, linked into the binaries that prove "no allocation".
add_library(pact_test_allocation_counter STATIC support/allocation_counter.cpp)
target_include_directories(pact_test_allocation_counter PUBLIC support)
target_link_libraries(pact_test_allocation_counter PRIVATE pact_warnings)

add_subdirectory(controller)
if(PACT_WITH_SIM)
  add_subdirectory(sim)
endif()
if(PACT_WITH_HOST_TOOLS)
  add_subdirectory(codegen)
endif()

if(PACT_WITH_BENCHMARKS AND PACT_WITH_HOST_TOOLS)
  add_subdirectory(bench)
endif()
