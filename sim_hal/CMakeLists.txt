# sim_hal/: the ODE-simulated plant behind the HAL interface. Knows the HAL's data and the
# generated model tables (through sim::describe_agent), nothing of the controller.
find_library(ODE_LIBRARY NAMES ode REQUIRED)
find_path(ODE_INCLUDE_DIR ode/ode.h REQUIRED)

add_library(pact_sim STATIC
  src/plant.cpp
  src/plant_sensors.cpp
  src/sit_to_stand_scene.cpp)
target_include_directories(pact_sim PUBLIC include PRIVATE src ${ODE_INCLUDE_DIR})
# Debian's libode is double precision; the define makes its headers agree.
target_compile_definitions(pact_sim PRIVATE dDOUBLE)
target_link_libraries(pact_sim PUBLIC pact_hal Eigen3::Eigen PRIVATE ${ODE_LIBRARY} pact_warnings)
