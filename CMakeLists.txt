cmake_minimum_required(VERSION 3.20)
project(pact VERSION 0.1.0 LANGUAGES CXX)

# Layers and the way they lean (docs/architecture.md):
#   hal/ (interfaces, plain data)  <-  firmware/ (+ generated model)  <-  backends, tools
# Every layer is its own target; links are PRIVATE unless a public header needs the dependency,
# so a wrong include is a compile error, not a review comment.

# A cross build (tools/cross/) is the robot PC's firmware and its tests: no ODE, no urdfdom,
# no benchmarks unless asked for.
if(CMAKE_CROSSCOMPILING)
  set(pact_host_default OFF)
else()
  set(pact_host_default ON)
endif()
option(PACT_WITH_SIM "Build the ODE-simulated plant (sim_hal/) and the demo" ${pact_host_default})
option(PACT_WITH_HOST_TOOLS "Build host tools that need urdfdom (codegen/)" ${pact_host_default})
option(PACT_WITH_TESTS "Build the tests" ON)
option(PACT_WITH_BENCHMARKS "Build the Google Benchmark programs" ${pact_host_default})
option(PACT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PACT_FUZZ "Build only the libFuzzer targets (clang)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

if(PACT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings are errors for all project code (generated code included).
add_library(pact_warnings INTERFACE)
target_compile_options(pact_warnings INTERFACE -Wall -Wextra -Werror -Wdouble-promotion)

# Firmware code: no exceptions, no RTTI. Generated model code follows the same rules.
add_library(pact_firmware_flags INTERFACE)
target_compile_options(pact_firmware_flags INTERFACE -fno-exceptions -fno-rtti)
target_link_libraries(pact_firmware_flags INTERFACE pact_warnings)

if(PACT_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(hal)
add_subdirectory(firmware)
if(PACT_WITH_SIM)
  add_subdirectory(sim_hal)
endif()
if(PACT_WITH_HOST_TOOLS)
  add_subdirectory(codegen)
endif()
add_subdirectory(tools)
if(PACT_WITH_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
