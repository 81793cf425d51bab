# skyfed-ground: the ground-station federate's process (docs/ground.md "The federate").
add_executable(skyfed-ground main.cpp)
target_link_libraries(skyfed-ground PRIVATE skyfed_ground_federate)
