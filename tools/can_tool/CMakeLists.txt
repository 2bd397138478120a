# pact_can_tool: bus scan, SDO read and write, one-joint enable, live load, and a decoder of
# candump -L recordings.
add_library(pact_candump STATIC candump_line.cpp)
target_include_directories(pact_candump PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pact_candump PUBLIC pact_canopen PRIVATE pact_warnings)

add_executable(pact_can_tool main.cpp)
target_link_libraries(pact_can_tool PRIVATE pact_candump pact_socketcan pact_warnings)
