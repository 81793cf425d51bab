# Unit tests of skyfed_ground_core (issue 8 item 6): sequence gaps, events, commanding, archive
# (with crash children), HTTP/SSE server, UDP bridge. Also adds the browser test in tests/e2e.
add_executable(test_ground test_sequence.cpp test_events.cpp test_commanding.cpp test_archive.cpp
  test_web.cpp test_udp_bridge.cpp test_telemetry_adapter.cpp
  test_ground_config.cpp)
target_link_libraries(test_ground PRIVATE skyfed_ground_core GTest::gtest_main)
target_compile_definitions(test_ground PRIVATE
  SKYFED_TEST_WEB_DIR="${SKYFED_SOURCE_DIR}/federates/ground/web"
  SKYFED_TEST_UPLOT_DIR="")
gtest_discover_tests(test_ground DISCOVERY_TIMEOUT 30)

add_subdirectory(${SKYFED_SOURCE_DIR}/tests/e2e ${CMAKE_CURRENT_BINARY_DIR}/e2e)

# Browser test of the ground federate in a realtime federation run (docs/ground.md "The
# federate"); SKYFED_GROUND_E2E_VEHICLE = real (the SPRITE vehicle's onboard telemetry) or standin.
if(TARGET skyfed-ground)
  if(TARGET skyfed-vehicle)
    set(skyfed_ground_e2e_default real)
  else()
    set(skyfed_ground_e2e_default standin)
  endif()
  set(SKYFED_GROUND_E2E_VEHICLE ${skyfed_ground_e2e_default} CACHE STRING
      "onboard side of e2e.ground_federation: real (SPRITE vehicle) or standin")
  add_test(NAME e2e.ground_federation
    COMMAND bash ${SKYFED_SOURCE_DIR}/tests/e2e/ground_federation.sh $<TARGET_FILE:skyfed>
            ${SKYFED_GROUND_E2E_VEHICLE}
    WORKING_DIRECTORY ${SKYFED_SOURCE_DIR})
  set_tests_properties(e2e.ground_federation PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 240
                       LABELS e2e RUN_SERIAL TRUE)
endif()
