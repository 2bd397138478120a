# hal/: interfaces and plain data only. Depends on nothing in the project.
add_library(pact_hal INTERFACE)
target_include_directories(pact_hal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
