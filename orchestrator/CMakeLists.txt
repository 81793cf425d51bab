# The orchestrator and the `skyfed` command. Federate libraries present in the build
# (skyfed_<part>_federate) are linked in for the in-process mode and validation.
find_package(nlohmann_json REQUIRED)
add_library(skyfed_orchestrator STATIC orchestrator.cpp spawner.cpp run_result.cpp in_process.cpp
                                       federate_types.cpp)
target_include_directories(skyfed_orchestrator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skyfed_orchestrator PUBLIC skyfed_dds skyfed_testfed skyfed_recorder
                                                  nlohmann_json::nlohmann_json)
foreach(part vehicle environment link guidance ground)
  if(TARGET skyfed_${part}_federate)
    string(TOUPPER ${part} upper)
    target_compile_definitions(skyfed_orchestrator PRIVATE SKYFED_HAVE_${upper})
    target_link_libraries(skyfed_orchestrator PUBLIC skyfed_${part}_federate)
  endif()
endforeach()
add_executable(skyfed main.cpp)
target_link_libraries(skyfed PRIVATE skyfed_orchestrator)
# `skyfed report` runs this script (overridable at run time by env SKYFED_REPORT_SCRIPT).
target_compile_definitions(skyfed PRIVATE
  SKYFED_REPORT_SCRIPT="${SKYFED_SOURCE_DIR}/tools/report/skyfed_report.py")
