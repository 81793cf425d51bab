// Flight plans and guidance configuration, read through core::ConfigNode with precise errors
// (guidance.md "Plan format"; thesis §1.3 item 5 flight-plan file FLPLN(100,5), §2.12 control
// modes, §2.14 navigation). Two plan kinds: the thesis-style timed demand table, and waypoint
// missions (home, take-off, waypoints, finish); station keeping is a mission with one
// waypoint held forever at a fixed heading.
#pragma once
#include <string>
#include <vector>

#include "core/config.h"
#include "guidance/types.h"

namespace skyfed::guidance {

// Demand limits and rates; defaults tuned with the SPRITE model (guidance.md "Tuning").
struct Limits {
  double max_bank_rad = 6.0 * kDegToRad;       // [rad] |roll demand|
  double max_pitch_rad = 6.0 * kDegToRad;      // [rad] |pitch demand|
  double min_altitude_m = 0.0;                 // [m] altitude demand floor (and waypoint check)
  double max_altitude_m = 500.0;               // [m] altitude demand ceiling
  double min_speed_mps = 0.5;                  // [m/s] accepted leg speeds (plans, set_speed)
  double max_speed_mps = 15.0;                 // [m/s] also the limit of the velocity demand
  double climb_rate_mps = 2.0;                 // [m/s] altitude demand rate limit, up
  double descent_rate_mps = 1.0;               // [m/s] altitude demand rate limit, down
  double heading_rate_rps = 30.0 * kDegToRad;  // [rad/s] heading demand rate limit
};

// Outer-loop cascade gains; defaults tuned with the SPRITE model (guidance.md "Tuning").
struct Gains {
  double position_gain_ps = 0.12;            // [1/s] position error -> velocity demand (stations)
  double cross_track_gain_ps = 0.12;         // [1/s] cross-track error -> lateral velocity demand
  double velocity_gain_ps = 0.3;             // [1/s] velocity error -> acceleration demand
  double velocity_integral_gain_ps2 = 0.02;  // [1/s^2] integral of velocity error
  double integral_limit_mps2 = 1.5;          // [m/s^2] bound of the integral acceleration
  double decel_mps2 = 0.4;                   // [m/s^2] planned deceleration into fly-over points
  double turn_accel_mps2 = 0.5;       // [m/s^2] lateral acceleration planned for fly-by turns
  double altitude_tolerance_m = 1.0;  // [m] take-off complete within this of the target
  double touchdown_height_m = 0.3;    // [m] landed below ground + this
  // Altitude trim: the demand sent to the FCS is the altitude profile plus k_hi * integral of
  // (profile - sensed altitude), integrated only while the profile is not ramping and bounded
  // by +-altitude_trim_limit_m (anti-windup). It removes the steady error of the SPRITE altitude
  // loop (thesis §3.9, ~1 m). 0 disables it.
  double altitude_integral_gain_ps = 0.1;  // [1/s] k_hi
  double altitude_trim_limit_m = 3.0;      // [m] bound of the trim
};

enum class LostLinkThen : std::uint8_t { return_home, land, hold };
enum class AtHome : std::uint8_t { land, hold };
enum class OnUplink : std::uint8_t { resume, hold };

struct LostLinkConfig {
  bool enabled = true;
  core::SimTimeNs timeout_ns = 20 * core::kNsPerS;  // no valid uplink for this long -> lost_link
  core::SimTimeNs hold_ns = 10 * core::kNsPerS;     // station keeping first (T1)
  LostLinkThen then = LostLinkThen::return_home;
  AtHome at_home = AtHome::land;
  OnUplink on_uplink = OnUplink::resume;
};

struct Home {
  double north_m = 0.0;
  double east_m = 0.0;
  double ground_altitude_m = 0.0;    // [m] landing surface at home
  double return_altitude_m = 0.0;    // [m] altitude of return_home legs
  double acceptance_radius_m = 3.0;  // [m] home reached
  double return_speed_mps = 5.0;     // [m/s] speed of return_home legs (unless set_speed)
  Eigen::Vector2d ne() const { return {north_m, east_m}; }
};

enum class Finish : std::uint8_t { return_home, hold, land };

struct Mission {
  Home home;
  double takeoff_altitude_m = 10.0;  // [m]
  bool auto_start = false;           // take off at start_at_ns without a command
  core::SimTimeNs start_at_ns = 0;
  std::vector<Waypoint> waypoints;
  Finish finish = Finish::return_home;  // after the last waypoint
  AtHome at_home = AtHome::land;        // when return_home (finish or command) reaches home
};

enum class Interp : std::uint8_t { step, linear };

// One row of the thesis flight-plan table (TIME, ROLL, PITCH, HEADING, ALTITUDE); `interp`
// says how the demand goes from this row to the next: held (step) or ramped (linear).
struct DemandRow {
  core::SimTimeNs at_ns = 0;
  Demand demand;
  Interp interp = Interp::step;
};

struct DemandTable {
  std::vector<DemandRow> rows;  // strictly increasing times; the first at 0s
  // Exact pass-through: before the first row the first row, after the last the last row.
  Demand at(core::SimTimeNs t_ns) const;
};

struct Plan {
  enum class Kind : std::uint8_t { mission, demand_table } kind = Kind::mission;
  Mission mission;
  DemandTable table;
};

struct GuidanceConfig {
  Plan plan;
  Limits limits;
  Gains gains;
  LostLinkConfig lost_link;
  bool heading_along_track = true;  // false: keep the heading held at the last station
};

// Parses `limits`, `gains`, `lost_link`, `heading` from a scenario's guidance section; without
// a `plan` key the plan is left empty for the caller to set.
//   guidance:
//     plan: ../plans/square.yaml      (path, relative to the scenario file)
//     limits: {max_bank_deg: 6, ...}
//     gains: {velocity_gain_ps: 0.6, ...}
//     lost_link: {timeout: 20s, hold: 10s, then: return_home, at_home: land, on_uplink: resume}
GuidanceConfig parse_guidance_config(const core::ConfigNode& section);
Limits parse_limits(const core::ConfigNode& node);
Gains parse_gains(const core::ConfigNode& node);
LostLinkConfig parse_lost_link(const core::ConfigNode& node);

// A plan file (deploy/plans/*.yaml); values are checked against `limits`.
Plan load_plan_file(const std::string& path, const Limits& limits);
Plan parse_plan(const core::ConfigNode& root, const Limits& limits);

// Checks one waypoint against the limits: empty when valid, else what is wrong.
std::string check_waypoint(const Waypoint& wp, const Limits& limits);
// Decodes replace_plan arguments (see encode_waypoints); empty result + *why on error.
std::vector<Waypoint> decode_waypoints(const std::vector<double>& args, const Limits& limits,
                                       std::string* why);

}  // namespace skyfed::guidance
