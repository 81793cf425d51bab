// Test federates with exactly known outputs, for the federation's own integration tests and
// benchmarks: "counter" (publishes its step count, checks that it saw every sample of the
// counters it reads, exactly when they became valid) and "blob" (128-byte all-to-all traffic).
// Fault injection: crash_at_step, hang_at_step, busy_us (CPU burn per step).
#pragma once
#include "dds/federate.h"

namespace skyfed::testfed {

void register_test_federates();
// radio_source / radio_sink (radio_stub.cpp), for the link federate's tests; called by the above.
void register_radio_stub_federates();
// "vehicle_stub" (vehicle_stub.cpp): a VehicleState on a known straight path; called by the above.
void register_vehicle_stub();
// "environment_stub" (environment_stub.cpp): known density, wind and turbulence per vehicle.
void register_environment_stub();
// "telemetry_source" (telemetry_source.cpp): dictionary packets on RadioFrame.downlink.tx, for the
// ground federate's tests.
void register_telemetry_source();

}  // namespace skyfed::testfed
