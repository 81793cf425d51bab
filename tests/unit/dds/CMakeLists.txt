# The federate harness's own logic: completeness counting, the thread-safe key hash of the DDS
# types, the thread-id cache (no DDS traffic).
add_executable(test_dds_harness test_harness.cpp)
target_link_libraries(test_dds_harness PRIVATE skyfed_dds GTest::gtest_main)
gtest_discover_tests(test_dds_harness DISCOVERY_TIMEOUT 30)
