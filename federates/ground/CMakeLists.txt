# Ground station (issue 8): pure core library skyfed_ground_core (state, archive, commanding, web
# server, UDP bridge; no DDS), the ground_web_demo test server and the federate (federate.cpp,
# app/ for skyfed-ground).
find_package(nlohmann_json REQUIRED)
# Debian ships cpp-httplib compiled (libcpp-httplib.so) with a pkg-config file, no CMake package.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

add_library(skyfed_ground_core STATIC
  sequence_tracker.cpp ground_state.cpp archive.cpp commanding.cpp ground_station.cpp
  ground_config.cpp web_server.cpp udp_bridge.cpp telemetry_adapter.cpp)
target_link_libraries(skyfed_ground_core PUBLIC skyfed_core skyfed_telemetry SQLite::SQLite3 nlohmann_json::nlohmann_json
  PkgConfig::CPP_HTTPLIB Threads::Threads)
# Where the web assets and node_modules live, for executables run from the build tree.
target_compile_definitions(skyfed_ground_core PRIVATE
  SKYFED_GROUND_WEB_DIR="${CMAKE_CURRENT_SOURCE_DIR}/web"
  SKYFED_NODE_MODULES_DIR="${SKYFED_SOURCE_DIR}/node_modules")
set_target_properties(skyfed_ground_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(ground_web_demo demo/ground_web_demo.cpp)
target_link_libraries(ground_web_demo PRIVATE skyfed_ground_core CLI11::CLI11)

# The DDS side (docs/ground.md "The federate"): federate type "ground".
add_library(skyfed_ground_federate STATIC federate.cpp)
target_link_libraries(skyfed_ground_federate PUBLIC skyfed_ground_core skyfed_dds)
# The stand-in telemetry source of the testfed executable (federates/testfed/telemetry_source.cpp)
# encodes with skyfed_telemetry; skyfed_testfed itself links only skyfed_dds.
target_link_libraries(skyfed_testfed PUBLIC skyfed_telemetry)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt)
  add_subdirectory(app)
endif()
