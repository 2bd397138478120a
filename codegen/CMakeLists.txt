# pact_codegen: a host tool (urdfdom, exceptions). The firmware compiles its output, never its code.
find_package(urdfdom REQUIRED)

add_executable(pact_codegen
  src/main.cpp
  src/description.cpp
  src/reduced_tree.cpp
  src/code_writer.cpp
  src/emit_headers.cpp
  src/emit_kinematics.cpp
  src/emit_dynamics.cpp
  src/emit_factorization.cpp
  src/emit_centroidal.cpp)
target_include_directories(pact_codegen PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(pact_codegen PRIVATE ${urdfdom_LIBRARIES} Eigen3::Eigen pact_warnings)
