# Integration test of the ground federate (docs/ground.md "The federate"): real processes and
# in-process runs with the link federate and the telemetry_source stand-in, DDS domains 165-169.
find_package(nlohmann_json REQUIRED)
add_executable(test_ground_federate test_ground_federate.cpp)
target_link_libraries(test_ground_federate PRIVATE GTest::gtest_main SQLite::SQLite3
                                                   nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(test_ground_federate PRIVATE SKYFED_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
                                                        SKYFED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(test_ground_federate skyfed skyfed-recorder skyfed-link skyfed-testfed
                 skyfed-ground skyfed-guidance)
gtest_discover_tests(test_ground_federate DISCOVERY_TIMEOUT 30
                     PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
