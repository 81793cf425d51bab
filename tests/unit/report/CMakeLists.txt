# Tests of `skyfed report` (issue 9 item 3; docs/report.md): test_report.py runs small scenarios
# in-process with the built skyfed and checks the report; e2e.report_page opens it in headless
# Chromium. Needs the skyfed target (and ground_web_demo for report.ground_archive).
if(NOT TARGET skyfed)
  return()
endif()
set(report_env "SKYFED_BIN=$<TARGET_FILE:skyfed>" "SKYFED_SOURCE_DIR=${SKYFED_SOURCE_DIR}")
if(TARGET skyfed_ground_federate)
  list(APPEND report_env "SKYFED_HAVE_GROUND=1")
endif()
if(TARGET ground_web_demo)
  list(APPEND report_env "SKYFED_GROUND_DEMO=$<TARGET_FILE:ground_web_demo>")
endif()
foreach(case vehicle_run:ReportVehicleRun point_mass_link:ReportPointMassLink
             ground_archive:ReportGroundArchive ground_federate:ReportGroundFederate
             bad_run_dir:ReportBadRunDir)
  string(REPLACE ":" ";" parts ${case})
  list(GET parts 0 name)
  list(GET parts 1 class)
  add_test(NAME report.${name}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_report.py -v ${class})
  set_tests_properties(report.${name} PROPERTIES ENVIRONMENT "${report_env}" TIMEOUT 300
                                                 LABELS report)
endforeach()
# Skipped (not passed) when ground_web_demo is not part of the build.
set_tests_properties(report.ground_archive report.ground_federate PROPERTIES
  SKIP_REGULAR_EXPRESSION "OK \\(skipped=")

add_test(NAME e2e.report_page
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_report_page.sh $<TARGET_FILE:skyfed>
  WORKING_DIRECTORY ${SKYFED_SOURCE_DIR})
set_tests_properties(e2e.report_page PROPERTIES ENVIRONMENT "${report_env}")
set_tests_properties(e2e.report_page PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS e2e)
