# hal/: interfaces and plain data only. Depends on nothing in the project.
add_library(pact_hal INTERFACE)
target_include_directories(pact_hal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

# A scripted backend for unit tests (header-only).
add_library(pact_hal_fake INTERFACE)
target_include_directories(pact_hal_fake INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/fake/include)
target_link_libraries(pact_hal_fake INTERFACE pact_hal)

# The POSIX platform under a real backend: CLOCK_MONOTONIC sleeps, SCHED_FIFO, affinity,
# mlockall. Any Linux target (the host, the arm64 robot PC).
find_package(Threads REQUIRED)
add_library(pact_hal_posix STATIC posix/src/monotonic_clock.cpp posix/src/realtime_thread.cpp)
target_include_directories(pact_hal_posix PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/posix/include)
target_link_libraries(pact_hal_posix PUBLIC pact_hal Threads::Threads PRIVATE pact_warnings)
add_subdirectory(socketcan)
