# skyfed_onboard: the vehicle's onboard telemetry side (sampling on the period grid, radio queue,
# store-and-forward recorder and playback, vehicle telecommands); docs/telemetry.md
# "Onboard side". Pure C++ (no DDS); the vehicle federate links it.
add_library(skyfed_onboard STATIC onboard.cpp)
target_link_libraries(skyfed_onboard PUBLIC skyfed_telemetry skyfed_dynamics skyfed_core)
set_target_properties(skyfed_onboard PROPERTIES POSITION_INDEPENDENT_CODE ON)
