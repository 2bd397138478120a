# Oracle tests of generated models (label: codegen). Needs urdfdom for the run-time reference.
find_package(urdfdom REQUIRED)

add_library(pact_reference STATIC ../reference/reference_model.cpp)
target_include_directories(pact_reference PUBLIC ../reference PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(pact_reference PUBLIC Eigen3::Eigen PRIVATE ${urdfdom_LIBRARIES} pact_warnings)
target_compile_options(pact_reference PRIVATE -O2)

# pact_model_test(<test> <model target> <namespace> <header> <urdf>)
function(pact_model_test test model_target ns header urdf)
  add_executable(${test} generated_model_test.cpp)
  target_compile_definitions(${test} PRIVATE
    PACT_TEST_MODEL_HEADER="${header}" PACT_TEST_MODEL_NS=${ns} PACT_TEST_URDF="${urdf}")
  target_link_libraries(${test} PRIVATE ${model_target} pact_reference
    pact_test_allocation_counter GTest::gtest_main pact_warnings)
  gtest_discover_tests(${test} TEST_PREFIX "${test}." PROPERTIES LABELS codegen DISCOVERY_TIMEOUT 60)
endfunction()

# pact's own model: the committed generated sources.
pact_model_test(test_model_pact_icub pact_model_pact_icub pact::model::pact_icub
  pact_icub_algorithms.hpp ${PROJECT_SOURCE_DIR}/codegen/robots/pact_icub/pact_icub.urdf)

# pact_generated_model(<name> <description> <urdf>): runs pact_codegen at build time into
# <build>/tests/codegen/<name>/ and makes the library pact_model_<name> of its output. Test
# robots are generated, not committed: only the firmware's models live under firmware/model/.
function(pact_generated_model name description urdf)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set(names model.hpp data.hpp algorithms.hpp kinematics.cpp dynamics.cpp factorization.cpp
      centroidal.cpp)
  list(TRANSFORM names PREPEND ${out}/${name}_ OUTPUT_VARIABLE generated)
  add_custom_command(OUTPUT ${generated}
    COMMAND pact_codegen --description ${description} --urdf ${urdf} --output ${out}
    DEPENDS pact_codegen ${description} ${urdf}
    COMMENT "Generating the ${name} model")
  pact_add_model(pact_model_${name} ${out} ${name})
  target_sources(pact_model_${name} PRIVATE ${generated})
endfunction()

# Generated code of large models compiles for minutes under the sanitizers (-O1 with
# AddressSanitizer: 2.4 minutes for pact_icub's factorization alone); tools/pact test builds
# them in the Release build and leaves them out of the sanitizer build
# (PACT_TEST_LARGE_MODELS=OFF).
option(PACT_TEST_LARGE_MODELS "Generate, build and test humanoid32 and iCubGenova04" ON)

# Test robots of pact's own making (robots/), each generated and checked like pact_icub:
#   walker      the floating base below the URDF root and the torso's joint on the root,
#               point masses on fixed links, a left hand of point masses only, locks away
#               from 0 (revolute and prismatic), continuous joints, mesh-only links not asked
#               to collide;
#   humanoid32  32 actuated joints (iCub has 23 here), a world root, locks, continuous joints;
#               a large model.
set(test_robots walker)
if(PACT_TEST_LARGE_MODELS)
  list(APPEND test_robots humanoid32)
endif()
foreach(robot ${test_robots})
  set(dir ${CMAKE_CURRENT_SOURCE_DIR}/robots)
  pact_generated_model(${robot} ${dir}/${robot}.model ${dir}/${robot}.urdf)
  pact_model_test(test_model_${robot} pact_model_${robot} pact::model::${robot}
    ${robot}_algorithms.hpp ${dir}/${robot}.urdf)
endforeach()

# The real iCub (213 links, 180 fixed joints, sensors, absent meshes), generated at build time.
# It lives in ../shared beside the checkout; a user's clone has none, and the test then skips.
set(PACT_ICUB_URDF "${PROJECT_SOURCE_DIR}/../shared/models/icub/iCubGenova04.urdf"
    CACHE FILEPATH "The iCubGenova04 URDF the generator is tested on")
if(PACT_TEST_LARGE_MODELS AND EXISTS "${PACT_ICUB_URDF}")
  pact_generated_model(icub_genova04 ${CMAKE_CURRENT_SOURCE_DIR}/icub_genova04.model
    ${PACT_ICUB_URDF})
  pact_model_test(test_model_icub_genova04 pact_model_icub_genova04 pact::model::icub_genova04
    icub_genova04_algorithms.hpp ${PACT_ICUB_URDF})
else()
  add_executable(test_model_icub_genova04 skipped_icub_test.cpp)
  target_link_libraries(test_model_icub_genova04 PRIVATE GTest::gtest_main pact_warnings)
  if(PACT_TEST_LARGE_MODELS)
    set(reason "iCubGenova04 URDF not found at ${PACT_ICUB_URDF} (it comes with ../shared, or set -DPACT_ICUB_URDF=... to point at a copy)")
  else()
    set(reason "large models are tested in the Release build only (PACT_TEST_LARGE_MODELS=OFF)")
  endif()
  target_compile_definitions(test_model_icub_genova04 PRIVATE PACT_ICUB_SKIP_REASON="${reason}")
  gtest_discover_tests(test_model_icub_genova04 TEST_PREFIX "test_model_icub_genova04." PROPERTIES LABELS codegen)
endif()

# pact_codegen on malformed input.
add_executable(test_codegen_errors codegen_errors_test.cpp)
target_compile_definitions(test_codegen_errors PRIVATE PACT_CODEGEN="$<TARGET_FILE:pact_codegen>")
target_link_libraries(test_codegen_errors PRIVATE GTest::gtest_main pact_warnings)
add_dependencies(test_codegen_errors pact_codegen)
gtest_discover_tests(test_codegen_errors TEST_PREFIX "test_codegen_errors." PROPERTIES LABELS codegen)
