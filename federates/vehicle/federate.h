// The vehicle federate (federation mode of skyfed-vehicle; issue 3 item 5, DESIGN.md "Data flow"):
// flies one vehicle parameter file inside the federation. Reads EnvironmentSample and
// GuidanceDemand for its vehicle, publishes VehicleState (truth) and NavSolution (sensed); with a
// `telemetry:` section also the onboard telemetry side (vehicle/telemetry/onboard.h, issue 6
// item 3): downlink RadioFrames from the dictionary, store-and-forward, vehicle telecommands.
#pragma once
#include <array>
#include <memory>
#include <optional>
#include <string>

#include "dds/federate.h"
#include "telemetry/dictionary.h"
#include "vehicle/dynamics/vehicle.h"
#include "vehicle/telemetry/onboard.h"

namespace skyfed::vehicle {

// Registers federate type "vehicle" (executable "skyfed-vehicle"). Scenario use:
//   federates:
//     vehicle/<name>: {period: 1}
//   vehicles:
//     <name>:
//       model: ../vehicles/sprite.yaml     # relative to the scenario file, must exist
//       initial: {position_ned_m: [m], attitude_deg: [deg], velocity_body_mps: [m/s],
//                 rates_body_dps: [deg/s]}  # optional; replaces the file's initial state,
//                                           # a missing key is 0 (attitude_rad/rates_body_rps too)
//   telemetry:                             # optional: runs the onboard telemetry side
//     dictionary: ../telemetry/sprite.yaml # keys shared with guidance and ground; only
//     key_file: ../keys/demo.key           # dictionary, key_file and onboard are read here
//     onboard: {downlink_rate_bps: 9600, playback_share: 0.3, store_capacity_bytes: 262144,
//               max_frame_bytes: 1024, pack_packets: true, auto_playback: true,
//               playback_priority: 7}     # all optional (OnboardConfig; rate falls back to
//                                         # link.downlink.rate_bps)
void register_vehicle_federate();

// The federate itself (exposed for in-process tests). Per step [t, t_end):
//  1. EnvironmentSample (latest valid <= t, key = vehicle name): air density [kg/m^3], total wind
//     = wind_ned_mps + the body-axis linear turbulence turned into NED with the attitude at t,
//     angular turbulence [rad/s] in body axes. Before the first sample: 1.225 kg/m^3, calm.
//  2. GuidanceDemand (latest valid <= t) -> the inputs demand/roll_rad, demand/pitch_rad,
//     demand/heading_rad [rad], demand/altitude_m [m, up] of those the vehicle has.
//  3. Vehicle::advance_to(t_end).
//  4. VehicleState (truth) and NavSolution, both valid at t_end. NavSolution attitude, yaw rate
//     and altitude come from sensors/roll_rad, sensors/pitch_rad, sensors/heading_rad,
//     sensors/yaw_rate_rps, sensors/altitude_m when the vehicle has them (each channel on its
//     own), else from truth; position and velocity are always truth (no position sensor).
// With a `telemetry:` section, before 3: the latest downlink RadioStatus (events, direction 0,
// valid <= t), the latest GuidanceStatus (valid <= t) and the uplink rx frames valid <= t (vehicle
// telecommands executed at t); 3 becomes: for each instant s in (t, t_end] at which a packet is
// due, advance_to(s), sample, and write the frames the onboard side offers at s with valid time
// s (RadioFrame.downlink.tx, key = vehicle, offered_ns = s); then advance_to(t_end) and the
// playback frames due at t_end.
class VehicleFederate final : public dds::Federate {
 public:
  void configure(const dds::FederateConfig& config, dds::Ports& ports) override;
  void step(dds::StepContext& ctx) override;
  // {"vehicle", "model", "t_s", "steps", "environment_samples_used", "demand_samples_used",
  //  "nav_from_sensors", "integrator": {accepted_steps, rejected_steps, forced_accepts,
  //  min_step_ns, max_step_ns, max_error_ratio}} and with telemetry "onboard": {frames_live,
  //  frames_playback, bytes_played_back, store_packets, store_bytes, commands_accepted,
  //  commands_rejected, rejections: {reason: n}, uplink_frames, other_consumer_packets,
  //  last_command_counter, apids: {"0x010":
  //  {generated, offered_live, stored, played_back, dropped_store, cleared}, ...}}
  std::string finish() override;

  const Vehicle& vehicle() const { return *vehicle_; }

 private:
  void apply_environment(const msg::EnvironmentSample& s);
  void publish();
  void configure_telemetry(const dds::FederateConfig& cfg, const core::ConfigNode& section,
                           dds::Ports& ports);
  void read_telemetry_inputs(core::SimTimeNs t);
  void write_downlink(std::vector<DownlinkFrame> frames);

  std::string name_;   // vehicle name (the instance part of "vehicle/<name>"): the sample key
  std::string model_;  // resolved model path
  std::unique_ptr<Vehicle> vehicle_;
  dds::Input<msg::EnvironmentSample>* environment_in_ = nullptr;
  dds::Input<msg::GuidanceDemand>* demand_in_ = nullptr;
  dds::Output<msg::VehicleState>* state_out_ = nullptr;
  dds::Output<msg::NavSolution>* nav_out_ = nullptr;

  // Writable demand inputs (roll, pitch, heading, altitude); nullptr when the vehicle has none.
  std::array<double*, 4> demand_{};
  // Sensor outputs (roll, pitch, heading, yaw rate, altitude); nullptr -> truth.
  std::array<const double*, 5> sensed_{};
  const double* altitude_m_ = nullptr;  // body/altitude_m

  // Environment currently applied (set_environment only when it changes).
  std::optional<std::array<double, 7>> applied_environment_;
  std::uint64_t steps_ = 0;
  // Distinct input samples used (a state input repeats its latest sample until a new one).
  struct UsedSamples {
    std::uint64_t distinct = 0;
    std::uint64_t seq = 0;
    std::string source;
    void see(const msg::SampleHeader& h);
  };
  UsedSamples environment_used_, demand_used_;

  // Onboard telemetry side (only with a scenario `telemetry:` section).
  std::optional<telemetry::Dictionary> dictionary_;  // outlives onboard_
  std::unique_ptr<OnboardTelemetry> onboard_;
  dds::EventInput<msg::RadioStatus>* radio_in_ = nullptr;
  dds::EventInput<msg::RadioFrame>* uplink_in_ = nullptr;
  dds::Input<msg::GuidanceStatus>* guidance_in_ = nullptr;
  dds::Output<msg::RadioFrame>* downlink_out_ = nullptr;
  std::uint64_t frame_id_ = 0, uplink_frames_ = 0;
};

}  // namespace skyfed::vehicle
