# The partner's driver: a user program of the HAL, kept apart from the robot's controller.
add_library(pact_partner_driver INTERFACE)
target_include_directories(pact_partner_driver INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(pact_partner_driver INTERFACE pact_hal pact_firmware)
