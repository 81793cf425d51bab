# System tests: whole scenarios (several real federates, run by `skyfed run`), each test_<name>.cpp
# one gtest binary whose ctest names are system.<name>.<Suite>.<Test>. They use the integration
# harness (tests/integration/harness.h) and each its own DDS domains (see the file's header).
find_package(nlohmann_json REQUIRED)
file(GLOB skyfed_system_tests ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
set(skyfed_system_bins skyfed skyfed-recorder skyfed-vehicle skyfed-environment skyfed-link
    skyfed-guidance skyfed-ground skyfed-testfed)
foreach(source ${skyfed_system_tests})
  get_filename_component(name ${source} NAME_WE)
  string(REGEX REPLACE "^test_" "" short ${name})
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests/integration)
  target_link_libraries(${name} PRIVATE GTest::gtest_main SQLite::SQLite3
                                        nlohmann_json::nlohmann_json Threads::Threads
                                        skyfed_telemetry skyfed_idl)
  target_compile_definitions(${name} PRIVATE SKYFED_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
                                             SKYFED_SOURCE_DIR="${SKYFED_SOURCE_DIR}")
  foreach(b ${skyfed_system_bins})
    if(TARGET ${b})
      add_dependencies(${name} ${b})
    endif()
  endforeach()
  gtest_discover_tests(${name} TEST_PREFIX "system.${short}." DISCOVERY_TIMEOUT 30
                       PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
endforeach()
