# Integration tests: real processes, each test on its own DDS domain (ids 100-199).
find_package(nlohmann_json REQUIRED)
add_executable(test_federation test_federation.cpp)
target_link_libraries(test_federation PRIVATE GTest::gtest_main SQLite::SQLite3
                                              nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(test_federation PRIVATE SKYFED_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
add_dependencies(test_federation skyfed skyfed-testfed skyfed-recorder)
gtest_discover_tests(test_federation DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
add_executable(test_network test_network.cpp)
target_link_libraries(test_network PRIVATE GTest::gtest_main SQLite::SQLite3
                                           nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(test_network PRIVATE SKYFED_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
add_dependencies(test_network skyfed skyfed-testfed skyfed-recorder)
gtest_discover_tests(test_network DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
add_subdirectory(environment)
add_subdirectory(vehicle)
add_subdirectory(link)
add_subdirectory(guidance)
add_subdirectory(ground)
