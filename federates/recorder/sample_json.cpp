// JSON of the federation's data types (see sample_json.h).
#include "recorder/sample_json.h"

namespace skyfed::recorder {
namespace {
template <std::size_t N>
Json arr(const std::array<double, N>& a) {
  return Json(std::vector<double>(a.begin(), a.end()));
}
}  // namespace

Json to_json(const msg::VehicleState& s) {
  return {{"vehicle", s.vehicle().to_string()},
          {"position_ned_m", arr(s.position_ned_m())},
          {"velocity_ned_mps", arr(s.velocity_ned_mps())},
          {"velocity_body_mps", arr(s.velocity_body_mps())},
          {"attitude_quat", arr(s.attitude_quat())},
          {"attitude_rad", arr(s.attitude_rad())},
          {"rates_body_rps", arr(s.rates_body_rps())},
          {"altitude_m", s.altitude_m()},
          {"airspeed_mps", s.airspeed_mps()},
          {"alpha_rad", s.alpha_rad()},
          {"beta_rad", s.beta_rad()}};
}

Json to_json(const msg::NavSolution& s) {
  return {{"vehicle", s.vehicle().to_string()},
          {"position_ned_m", arr(s.position_ned_m())},
          {"velocity_ned_mps", arr(s.velocity_ned_mps())},
          {"attitude_rad", arr(s.attitude_rad())},
          {"yaw_rate_rps", s.yaw_rate_rps()},
          {"altitude_m", s.altitude_m()},
          {"valid", s.valid()}};
}

Json to_json(const msg::GuidanceDemand& s) {
  return {{"vehicle", s.vehicle().to_string()}, {"roll_rad", s.roll_rad()},
          {"pitch_rad", s.pitch_rad()},         {"heading_rad", s.heading_rad()},
          {"altitude_m", s.altitude_m()}};
}

Json to_json(const msg::GuidanceStatus& s) {
  return {{"vehicle", s.vehicle().to_string()},
          {"mode", s.mode()},
          {"mode_name", s.mode_name().to_string()},
          {"waypoint", s.waypoint()},
          {"cross_track_m", s.cross_track_m()},
          {"along_track_m", s.along_track_m()},
          {"distance_to_go_m", s.distance_to_go_m()},
          {"time_to_go_s", s.time_to_go_s()},
          {"time_since_uplink_s", s.time_since_uplink_s()},
          {"last_rejection", s.last_rejection().to_string()},
          {"last_command_counter", s.last_command_counter()},
          {"last_command_opcode", s.last_command_opcode()}};
}

Json to_json(const msg::EnvironmentSample& s) {
  return {{"vehicle", s.vehicle().to_string()},
          {"temperature_k", s.temperature_k()},
          {"pressure_pa", s.pressure_pa()},
          {"density_kgpm3", s.density_kgpm3()},
          {"speed_of_sound_mps", s.speed_of_sound_mps()},
          {"viscosity_pas", s.viscosity_pas()},
          {"wind_ned_mps", arr(s.wind_ned_mps())},
          {"turbulence_linear_body_mps", arr(s.turbulence_linear_body_mps())},
          {"turbulence_angular_body_rps", arr(s.turbulence_angular_body_rps())},
          {"active_gusts_mask", s.active_gusts_mask()}};
}

Json to_json(const msg::RadioFrame& s) {
  return {{"vehicle", s.vehicle().to_string()}, {"frame_id", s.frame_id()},
          {"priority", s.priority()},           {"stored", s.stored()},
          {"offered_ns", s.offered_ns()},       {"delivery_ns", s.delivery_ns()},
          {"payload_bytes", s.payload().size()}};
}

Json to_json(const msg::RadioStatus& s) {
  return {{"vehicle", s.vehicle().to_string()},
          {"direction", s.direction() == 0 ? "downlink" : "uplink"},
          {"silence", s.silence()},
          {"link_up", s.link_up()},
          {"queue_bytes", s.queue_bytes()},
          {"queue_frames", s.queue_frames()},
          {"queue_capacity_bytes", s.queue_capacity_bytes()}};
}

Json to_json(const msg::LinkStats& s) {
  return {{"vehicle", s.vehicle().to_string()},
          {"direction", s.direction() == 0 ? "downlink" : "uplink"},
          {"offered_frames", s.offered_frames()},
          {"offered_bytes", s.offered_bytes()},
          {"sent_frames", s.sent_frames()},
          {"sent_bytes", s.sent_bytes()},
          {"delivered_frames", s.delivered_frames()},
          {"delivered_bytes", s.delivered_bytes()},
          {"dropped_queue_frames", s.dropped_queue_frames()},
          {"dropped_loss_frames", s.dropped_loss_frames()},
          {"dropped_silence_frames", s.dropped_silence_frames()},
          {"dropped_los_frames", s.dropped_los_frames()},
          {"dropped_bytes", s.dropped_bytes()},
          {"queued_frames", s.queued_frames()},
          {"queued_bytes", s.queued_bytes()},
          {"in_flight_frames", s.in_flight_frames()},
          {"in_flight_bytes", s.in_flight_bytes()},
          {"latency_min_ns", s.latency_min_ns()},
          {"latency_mean_ns", s.latency_mean_ns()},
          {"latency_max_ns", s.latency_max_ns()},
          {"rate_bps", s.rate_bps()},
          {"range_m", s.range_m()},
          {"silence", s.silence()},
          {"link_up", s.link_up()}};
}

Json to_json(const msg::CounterSample& s) {
  return {{"key", s.key().to_string()}, {"value", s.value()}, {"integral", s.integral()}};
}

Json to_json(const msg::BlobSample& s) {
  std::uint64_t sum = 0;
  for (auto b : s.data()) sum += b;
  return {{"key", s.key().to_string()}, {"bytes", s.data().size()}, {"byte_sum", sum}};
}

}  // namespace skyfed::recorder
