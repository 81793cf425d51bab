// Altitude trim of the guidance outer loop (guidance.md "Outer loops" item 5, Gains::
// altitude_integral_gain_ps / altitude_trim_limit_m): integral action on the altitude error that
// removes the SPRITE altitude loop's steady error (thesis §3.9), with anti-windup.
#include <gtest/gtest.h>

#include "helpers.h"

using namespace skyfed;
using namespace skyfed::guidance;
using test::nav_at;

namespace {

const char* kHoldPlan =
    "mission:\n"
    "  home: {ground_altitude_m: 0}\n"
    "  takeoff: {altitude_m: 20, at: 0s}\n"
    "  waypoints:\n"
    "    - {north_m: 0, east_m: 0, hold: forever}\n";

constexpr double kDt = 0.05;  // s, test::kStepNs

// Flies `steps` guidance steps with the sensed altitude fixed at `altitude_m`.
Demand fly(Guidance& g, core::SimTimeNs& t, int steps, double altitude_m) {
  Demand d;
  for (int i = 0; i < steps; ++i, t += test::kStepNs) d = g.update(t, nav_at(0, 0, altitude_m));
  return d;
}

TEST(GuidanceAltitudeTrim, IntegratesTheSteadyErrorAtTheGainAndStopsAtTheLimit) {
  Guidance g(test::config_from(kHoldPlan, "lost_link: {enabled: false}"));
  core::SimTimeNs t = 0;
  fly(g, t, 2, 19.5);  // idle -> takeoff -> waypoint (within 1 m of 20 m); profile starts at 19.5
  // The profile climbs from 19.5 m to 20 m at 2 m/s: no integration while it ramps.
  Demand d = fly(g, t, 5, 19.5);
  ASSERT_EQ(g.status().mode, Mode::waypoint);
  const double profile_m = 20.0;
  const double trim0 = d.altitude_m - profile_m;
  // Then 1 m below the target for 10 s: the trim grows by k_hi * 1 m * 10 s = 1.0 m (k_hi 0.1).
  d = fly(g, t, 200, 19.0);
  EXPECT_NEAR(d.altitude_m - profile_m - trim0, 0.1 * 1.0 * 200 * kDt, 1e-9);
  // Anti-windup: it never exceeds altitude_trim_limit_m = 3 m, however long the error lasts.
  d = fly(g, t, 2000, 19.0);
  EXPECT_DOUBLE_EQ(d.altitude_m, profile_m + 3.0);
  // And comes back down at the same rate when the vehicle is above the target.
  d = fly(g, t, 100, 21.0);
  EXPECT_NEAR(d.altitude_m, profile_m + 3.0 - 0.1 * 1.0 * 100 * kDt, 1e-9);
}

TEST(GuidanceAltitudeTrim, FrozenWhileTheProfileRampsAndZeroGainDisablesIt) {
  Guidance g(test::config_from(kHoldPlan, "lost_link: {enabled: false}"));
  core::SimTimeNs t = 0;
  // Take-off from 0 m: the profile ramps at 2 m/s for 10 s while the vehicle stays at 0 m
  // (the take-off never completes): the demand is exactly the ramp, no trim accumulates.
  fly(g, t, 1, 0.0);
  const Demand d = fly(g, t, 100, 0.0);
  EXPECT_EQ(g.status().mode, Mode::takeoff);
  EXPECT_NEAR(d.altitude_m, 100 * kDt * 2.0, 1e-9);

  Guidance off(test::config_from(kHoldPlan, "{lost_link: {enabled: false}, "
                                            "gains: {altitude_integral_gain_ps: 0}}"));
  t = 0;
  fly(off, t, 2, 20.0);
  EXPECT_DOUBLE_EQ(fly(off, t, 400, 19.0).altitude_m, 20.0);
}

}  // namespace
