# pact_log2csv: pactd's binary log to the demo's CSV columns (plot_demo.py plots either).
add_library(pact_log_reader STATIC log_reader.cpp)
target_include_directories(pact_log_reader PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pact_log_reader PUBLIC pact_runtime PRIVATE pact_model_pact_icub pact_warnings)

add_executable(pact_log2csv main.cpp)
target_link_libraries(pact_log2csv PRIVATE pact_log_reader pact_warnings)
