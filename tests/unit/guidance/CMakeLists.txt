# Guidance model unit tests (pure, no DDS): geometry, plans, outer loops, modes, lost link,
# closed loop against the point-mass stand-in (and SPRITE when its targets exist).
add_executable(test_guidance
  test_geometry.cpp test_plan.cpp test_outer_loop.cpp test_modes.cpp test_lost_link.cpp
  test_closed_loop.cpp test_altitude_trim.cpp)
target_link_libraries(test_guidance PRIVATE skyfed_guidance_model GTest::gtest_main)
target_compile_definitions(test_guidance PRIVATE
  SKYFED_PLANS_DIR="${SKYFED_SOURCE_DIR}/deploy/plans")
gtest_discover_tests(test_guidance DISCOVERY_TIMEOUT 30)

# Closed loop with the real SPRITE model, when its targets are part of the build.
if(TARGET skyfed_sprite)
  add_executable(test_guidance_sprite test_guidance_sprite.cpp)
  target_link_libraries(test_guidance_sprite PRIVATE skyfed_guidance_model skyfed_sprite
                        GTest::gtest_main)
  target_compile_definitions(test_guidance_sprite PRIVATE
    SKYFED_SPRITE_FILE="${SKYFED_SOURCE_DIR}/deploy/vehicles/sprite.yaml")
  gtest_discover_tests(test_guidance_sprite DISCOVERY_TIMEOUT 30)
endif()
