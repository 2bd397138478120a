# hal/: interfaces and plain data only. Depends on nothing in the project.
add_library(pact_hal INTERFACE)
target_include_directories(pact_hal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

# A scripted backend for unit tests (header-only).
add_library(pact_hal_fake INTERFACE)
target_include_directories(pact_hal_fake INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/fake/include)
target_link_libraries(pact_hal_fake INTERFACE pact_hal)
