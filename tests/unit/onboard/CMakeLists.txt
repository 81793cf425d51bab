# Unit tests of skyfed_onboard, the vehicle's onboard telemetry side (docs/telemetry.md
# "Onboard side"): period grid, priorities, store and playback, commands, echo.
if(TARGET skyfed_onboard)
  add_executable(test_onboard test_onboard.cpp)
  target_link_libraries(test_onboard PRIVATE skyfed_onboard GTest::gtest_main)
  gtest_discover_tests(test_onboard DISCOVERY_TIMEOUT 30)
endif()
