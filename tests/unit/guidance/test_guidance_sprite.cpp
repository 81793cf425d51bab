// Closed loop of the guidance with the real SPRITE model in-process (no DDS): the vehicle file
// deploy/vehicles/sprite.yaml (sensors, analog FCS "existing" gains, Padfield rotors, fuselage;
// thesis §2.7–2.13) with the guidance defaults (guidance.md "Tuning"). Position and velocity
// come from truth (SPRITE has no navigation sensor yet); attitude, heading, altitude are sensed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "guidance/tools/sprite_loop.h"
#include "helpers.h"

using namespace skyfed;
using namespace skyfed::guidance;

namespace {

constexpr core::SimTimeNs kS = core::kNsPerS;

struct Flight {
  double max_abs_xte_m = 0.0;         // on legs, once 10 m along them
  double max_radius_m = 0.0;          // station keeping: max distance from the point
  double max_radius_late_m = 0.0;     // ... from `late_ns` on
  double max_abs_attitude_rad = 0.0;  // truth bank / inclination
  Mode final_mode = Mode::idle;
  int legs_flown = 0;
};

// Flies until `end_ns` (or until the mission holds at its end).
Flight fly(const std::string& plan, const Eigen::Vector3d& wind_ned_mps, core::SimTimeNs end_ns,
           const Eigen::Vector2d& point_ne = Eigen::Vector2d::Zero(), core::SimTimeNs late_ns = 0) {
  Guidance g(test::config_from(plan, "lost_link: {enabled: false}"));
  test::SpriteLoop sprite(SKYFED_SPRITE_FILE, "", wind_ned_mps);
  Flight f;
  int last_wp = -1;
  for (core::SimTimeNs t = 0; t <= end_ns; t += test::kStepNs) {
    const NavSolution nav = sprite.nav();
    const Demand d = g.update(t, nav);
    const Status& s = g.status();
    if (s.mode == Mode::waypoint && !s.holding_at_waypoint && s.along_track_m > 10.0)
      f.max_abs_xte_m = std::max(f.max_abs_xte_m, std::abs(s.cross_track_m));
    if (s.active_waypoint != last_wp && s.active_waypoint >= 0) {
      ++f.legs_flown;
      last_wp = s.active_waypoint;
    }
    const double r = (nav.position_ned_m.head<2>() - point_ne).norm();
    f.max_radius_m = std::max(f.max_radius_m, r);
    if (t >= late_ns) f.max_radius_late_m = std::max(f.max_radius_late_m, r);
    const Eigen::Vector3d& att = sprite.truth().attitude_rad;
    f.max_abs_attitude_rad =
        std::max({f.max_abs_attitude_rad, std::abs(att.x()), std::abs(att.y())});
    f.final_mode = s.mode;
    if (s.mode == Mode::hold) break;  // the square is done
    sprite.advance(d, t + test::kStepNs);
  }
  return f;
}

}  // namespace

TEST(GuidanceClosedLoopSprite, SquareAt10mpsIn5mpsWindBoundsCrossTrack) {
  // 150 m square, fly-over corners at 10 m/s, 5 m/s wind toward north (from the south), SPRITE
  // starting in hover at 10 m (sprite.yaml initial state). Fly-over corners stop on the
  // waypoint, so the legs start on the track and cross-track error is the tracking error.
  const Flight f =
      fly("mission:\n"
          "  home: {ground_altitude_m: 0, return_altitude_m: 10}\n"
          "  takeoff: {altitude_m: 10, at: 0s}\n"
          "  speed_mps: 10\n"
          "  turn: fly_over\n"
          "  waypoints:\n"
          "    - {north_m: 150, east_m: 0}\n"
          "    - {north_m: 150, east_m: 150}\n"
          "    - {north_m: 0, east_m: 150}\n"
          "    - {north_m: 0, east_m: 0}\n"
          "  finish: hold\n",
          {5.0, 0.0, 0.0}, 200 * kS);
  EXPECT_EQ(f.final_mode, Mode::hold) << "square not completed in 200 s";
  EXPECT_EQ(f.legs_flown, 4);
  // Bound: 8 m. With integral action the steady cross-track error in a steady wind is zero;
  // the transient comes from the SPRITE heading loop's steady error (13-27 deg, thesis §3.9
  // "large steady-state errors") re-trimmed by the velocity integrator after each corner.
  // Measured 6.7 m (150 m square, docs/img/guidance_square.png); 8 m keeps a 20 % margin.
  EXPECT_LT(f.max_abs_xte_m, 8.0);
  // The 6 deg demand limit keeps SPRITE's attitude (oscillatory loops, thesis §3.9: measured
  // peaks 11.5 deg) below 14 deg; a 15 deg pitch step alone makes this SPRITE diverge.
  EXPECT_LT(f.max_abs_attitude_rad, 14.0 * kDegToRad);
  std::printf("square: max |xte| %.2f m, max truth tilt %.1f deg\n", f.max_abs_xte_m,
              f.max_abs_attitude_rad / kDegToRad);
}

TEST(GuidanceClosedLoopSprite, StationKeepingIn5mpsWindStepStaysWithinRadius) {
  // SPRITE hovering on the point when a 5 m/s wind (3 north, -4 east) sets in at t = 0.
  const Flight f =
      fly("station_keep:\n"
          "  home: {}\n"
          "  takeoff: {altitude_m: 10, at: 0s}\n"
          "  speed_mps: 5\n"
          "  point: {north_m: 0, east_m: 0, altitude_m: 10, heading_deg: 0}\n",
          {3.0, -4.0, 0.0}, 70 * kS, {0.0, 0.0}, 60 * kS);
  EXPECT_EQ(f.final_mode, Mode::waypoint);
  // Blown off by at most 7 m (measured 5.7 m: the wind step is rejected by the velocity PI at
  // k_v = 0.3 1/s before the integrator, k_i = 0.02 1/s^2, takes over) ...
  EXPECT_LT(f.max_radius_m, 7.0);
  // ... and back within 0.5 m of the point after 60 s (measured 0.32 m).
  EXPECT_LT(f.max_radius_late_m, 0.5);
  std::printf("station: max radius %.2f m, after 60 s %.2f m\n", f.max_radius_m,
              f.max_radius_late_m);
}

TEST(GuidanceClosedLoopSprite, LostLinkTimelineIsExactWithSprite) {
  // Last heartbeat at 10 s, timeout 5 s, hold 3 s, uplink back at 25 s (on_uplink: resume).
  Guidance g(test::config_from(
      "mission:\n"
      "  home: {ground_altitude_m: 0, return_altitude_m: 10}\n"
      "  takeoff: {altitude_m: 10, at: 0s}\n"
      "  speed_mps: 5\n"
      "  waypoints:\n"
      "    - {north_m: 1000, east_m: 0}\n",
      "lost_link: {timeout: 5s, hold: 3s, then: return_home, at_home: land, on_uplink: resume}"));
  test::SpriteLoop sprite(SKYFED_SPRITE_FILE, "", Eigen::Vector3d::Zero());
  core::SimTimeNs entered = -1, returning = -1, resumed = -1;
  double speed_at_entry_mps = 0.0, speed_at_return_mps = 0.0;
  std::uint32_t counter = 0;
  for (core::SimTimeNs t = 0; t <= 26 * kS; t += test::kStepNs) {
    const NavSolution nav = sprite.nav();
    if (t % kS == 0 && (t <= 10 * kS || t >= 25 * kS))
      g.handle_command(t, {Opcode::heartbeat, ++counter, {}}, nav);
    const Demand d = g.update(t, nav);
    const Status& s = g.status();
    const double speed = nav.velocity_ned_mps.head<2>().norm();
    if (s.lost_link_phase == LostLinkPhase::hold && entered < 0) {
      entered = t;
      speed_at_entry_mps = speed;
    }
    if (s.lost_link_phase == LostLinkPhase::return_home && returning < 0) {
      returning = t;
      speed_at_return_mps = speed;
    }
    if (entered >= 0 && s.mode == Mode::waypoint && resumed < 0) resumed = t;
    sprite.advance(d, t + test::kStepNs);
  }
  EXPECT_EQ(entered, 15 * kS);
  EXPECT_EQ(returning, 18 * kS);
  EXPECT_EQ(resumed, 25 * kS);
  EXPECT_EQ(g.status().active_waypoint, 0);
  // The hold phase brakes SPRITE from its ~5 m/s cruise (measured slower after 3 s).
  EXPECT_GT(speed_at_entry_mps, 3.0);
  EXPECT_LT(speed_at_return_mps, speed_at_entry_mps);
}

TEST(GuidanceClosedLoopSprite, TakeoffWaypointsReturnHomeAndLandEndsLandedNearHome) {
  // The default mission's shape (issue 9): climb to 30 m, three fly-over waypoints at 10 m/s in
  // a 5 m/s wind, return home at 30 m and land. SPRITE starts hovering at 10 m (sprite.yaml);
  // the ground is at 0 m (no ground contact model: `landed` is the guidance's touchdown rule,
  // sensed altitude <= 0.3 m). Without the altitude trim the SPRITE altitude loop's ~1 m steady
  // error (thesis §3.9) kept it in `land` just above 0.3 m (guidance.md "Tuning").
  Guidance g(test::config_from(
      "mission:\n"
      "  home: {north_m: 0, east_m: 0, ground_altitude_m: 0, return_altitude_m: 30}\n"
      "  takeoff: {altitude_m: 30, at: 0s}\n"
      "  speed_mps: 10\n"
      "  turn: fly_over\n"
      "  waypoints:\n"
      "    - {north_m: 200, east_m: 0}\n"
      "    - {north_m: 200, east_m: 60}\n"
      "    - {north_m: 0, east_m: 60}\n"
      "  finish: return_home\n"
      "  at_home: land\n",
      "lost_link: {enabled: false}"));
  test::SpriteLoop sprite(SKYFED_SPRITE_FILE, "", {5.0, 0.0, 0.0});
  core::SimTimeNs landed = -1;
  std::vector<Mode> modes;
  for (core::SimTimeNs t = 0; t <= 250 * kS && landed < 0; t += test::kStepNs) {
    const NavSolution nav = sprite.nav();
    const Demand d = g.update(t, nav);
    if (modes.empty() || modes.back() != g.status().mode) modes.push_back(g.status().mode);
    if (g.status().mode == Mode::landed) landed = t;
    sprite.advance(d, t + test::kStepNs);
  }
  EXPECT_EQ(modes, (std::vector<Mode>{Mode::takeoff, Mode::waypoint, Mode::return_home,
                                      Mode::land, Mode::landed}));
  ASSERT_GT(landed, 0) << "not landed in 250 s";
  // Within the 3 m home acceptance radius (station keeping on the entry point while descending).
  const double miss_m = sprite.truth().position_ned_m.head<2>().norm();
  EXPECT_LT(miss_m, 3.0);
  EXPECT_LT(std::abs(-sprite.truth().position_ned_m.z()), 0.5);
  std::printf("landed at %.2f s, %.2f m from home, truth altitude %.2f m\n",
              core::to_seconds(landed), miss_m, -sprite.truth().position_ned_m.z());
}
