# Vehicle: dynamics core, vehicle models, sensors, flight control, onboard telemetry, federate.
foreach(sub dynamics models/sprite sensors fcs telemetry)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt)
  add_subdirectory(app)
endif()
# The federate runs the onboard telemetry side when the scenario has a telemetry: section.
if(TARGET skyfed_vehicle_federate AND TARGET skyfed_onboard)
  target_link_libraries(skyfed_vehicle_federate PUBLIC skyfed_onboard)
endif()
