# firmware/: depends on hal/ and the generated model code only (never ODE, SocketCAN, urdfdom,
# sim_hal/ or a backend). Compiled without exceptions or RTTI.

# A generated model: constant tables, the Data workspace and the specialized algorithms.
# pact_add_model(<target> <folder> <name>) compiles <folder>/<name>_*.cpp.
function(pact_add_model target folder name)
  add_library(${target} STATIC
    ${folder}/${name}_kinematics.cpp
    ${folder}/${name}_dynamics.cpp
    ${folder}/${name}_factorization.cpp
    ${folder}/${name}_centroidal.cpp)
  target_include_directories(${target} PUBLIC ${folder})
  target_link_libraries(${target} PUBLIC Eigen3::Eigen PRIVATE pact_firmware_flags)
  # The generated code is straight-line arithmetic; -O3 pays off even in Debug builds' tests.
  # Its debug information is of little use and makes sanitizer builds crawl (variable tracking
  # of thousand-line functions), so it has none. Instrumented by AddressSanitizer, -O3 on those
  # functions took the sanitizer build's factorization file 5.5 minutes to compile, -O1 2.4.
  if(PACT_SANITIZE)
    target_compile_options(${target} PRIVATE -O1 -g0)
  else()
    target_compile_options(${target} PRIVATE -O3 -g0)
  endif()
endfunction()

# Every folder under model/ is a generated model (tools/pact codegen writes them):
# target pact_model_<name>.
file(GLOB model_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/model/*)
foreach(dir ${model_dirs})
  if(IS_DIRECTORY ${dir})
    get_filename_component(name ${dir} NAME)
    pact_add_model(pact_model_${name} ${dir} ${name})
  endif()
endforeach()

# The firmware proper: estimation, coupled dynamics, controller, state machine. Mostly
# templates on the model types; the experiment's pair is instantiated here.
add_library(pact_firmware STATIC
  statemachine/sit_to_stand.cpp
  control/sit_to_stand_controller.cpp)
target_include_directories(pact_firmware PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pact_firmware
  PUBLIC pact_hal pact_model_pact_icub Eigen3::Eigen
  PRIVATE pact_firmware_flags)

# The runtime around the controller: the fixed-rate loop, its timing, and the lock-free rings
# to the logger and the operator (header-only). POSIX specifics (the clock, SCHED_FIFO,
# mlockall) are in hal/posix/; the executable's configuration is in tools/pactd/.
add_library(pact_runtime INTERFACE)
target_include_directories(pact_runtime INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pact_runtime INTERFACE pact_firmware pact_hal)
