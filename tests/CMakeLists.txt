# Tests: GoogleTest, one ctest label per capability (codegen, controller, sim, rt, cross, can),
# and the benchmark tables' script (bench, Python).
if(CMAKE_CROSSCOMPILING)
  # GoogleTest for the target, built from Debian's sources (googletest package) with the cross
  # compiler (it defines GTest::gtest_main itself); every test of a cross build also carries the label `cross`.
  set(PACT_GTEST_SOURCE /usr/src/googletest CACHE PATH "GoogleTest sources for cross builds")
  if(NOT EXISTS ${PACT_GTEST_SOURCE}/CMakeLists.txt)
    message(FATAL_ERROR "cross build: no GoogleTest sources in ${PACT_GTEST_SOURCE} "
                        "(apt-get install googletest, or set PACT_GTEST_SOURCE)")
  endif()
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  add_subdirectory(${PACT_GTEST_SOURCE} ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
  set_property(DIRECTORY APPEND PROPERTY LABELS cross)
  add_subdirectory(cross)
else()
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

# Counting operator new / malloc hooks, linked into the binaries that prove "no allocation".
add_library(pact_test_allocation_counter STATIC support/allocation_counter.cpp)
target_include_directories(pact_test_allocation_counter PUBLIC support)
target_link_libraries(pact_test_allocation_counter PRIVATE pact_warnings)

add_subdirectory(controller)
add_subdirectory(rt)
add_subdirectory(can)
if(NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(vcan)
endif()
if(PACT_WITH_SIM)
  add_subdirectory(sim)
endif()
if(PACT_WITH_HOST_TOOLS)
  add_subdirectory(codegen)
endif()

if(PACT_WITH_BENCHMARKS AND PACT_WITH_HOST_TOOLS)
  add_subdirectory(bench)
endif()
