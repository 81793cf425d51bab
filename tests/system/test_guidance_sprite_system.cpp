// System tests of the guidance with SPRITE as separate federates over the link (issue 7 "What
// must be shown"; docs/guidance.md "System tests with SPRITE"): skyfed-vehicle (SPRITE,
// deploy/vehicles/sprite.yaml), skyfed-environment (5 m/s wind, light Dryden turbulence),
// skyfed-guidance, skyfed-link and the uplink sender (the scripted stand-in or skyfed-ground),
// everything checked from the recorded topics in run.sqlite. DDS domains 170-174.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <vector>

#include "../integration/harness.h"

using namespace skyfed::testing;
using namespace std::chrono_literals;

namespace {

using Json = nlohmann::json;
constexpr long long kMs = 1'000'000;
constexpr long long kS = 1'000'000'000;
constexpr long long kBaseStepNs = 10 * kMs;      // federation step
constexpr long long kGuidanceStepNs = 50 * kMs;  // guidance period 5
constexpr double kPi = 3.14159265358979323846;
constexpr double kLightSpeedMps = 299'792'458.0;

// Uplink of the link scenarios: 2400 bit/s, 12 octets of framing, 150 ms latency, no jitter
// or loss (so every instant is computable), ground station at the origin.
constexpr long long kUplinkRateBps = 2400;
constexpr long long kUplinkOverheadBytes = 12;
constexpr long long kUplinkLatencyNs = 150 * kMs;

struct RunSetup {
  std::string tag;
  int domain = 170;
  std::string duration = "60s";
  std::string plan;
  std::string initial_ned_m = "[0, 0, -10]";
  std::string lost_link = "{enabled: false}";
  std::string link_silence;  // "" or a `silence:` list
  std::string uplink;        // "" or the stub's settings (publish: tx)
  std::string ground;        // "" or the `ground:` section: skyfed-ground sends the uplink
  bool in_process = true;
};

RunSetup setup(const std::string& tag, int domain, const std::string& duration) {
  RunSetup s;
  s.tag = tag;
  s.domain = domain;
  s.duration = duration;
  return s;
}

std::string scenario_text(const RunSetup& s) {
  const std::string src = SKYFED_SOURCE_DIR;
  std::string y =
      "name: gncsys-" + s.tag + "\n"
      "seed: 11\n"
      "federation:\n"
      "  domain: " + std::to_string(s.domain) + "\n"
      "  step: 10ms\n"
      "  duration: " + s.duration + "\n"
      "  pacing: afap\n"
      "  join_timeout: 60s\n"
      "federates:\n"
      "  vehicle/sprite-1: {period: 1}\n"
      "  environment: {period: 1}\n"
      "  guidance/sprite-1: {period: 5}\n"
      "  recorder: {period: 1}\n";
  if (!s.uplink.empty() || !s.ground.empty()) y += "  link: {period: 1}\n";
  if (!s.uplink.empty()) y += "  guidance_uplink_stub/sprite-1: {period: 1}\n";
  if (!s.ground.empty()) y += "  ground/sprite-1: {period: 1}\n";
  y += "vehicles:\n"
       "  sprite-1:\n"
       "    model: " + src + "/deploy/vehicles/sprite.yaml\n"
       "    initial: {position_ned_m: " + s.initial_ned_m +
       ", attitude_deg: [0, 0, 0], velocity_body_mps: [0, 0, 0]}\n"
       "environment:\n"
       "  atmosphere: {model: isa1976}\n"
       "  wind: {steady_ned_mps: [5, 0, 0]}\n"
       "  turbulence: {model: dryden, intensity: light, span_m: 1.6}\n"
       "telemetry:\n"
       "  dictionary: " + src + "/deploy/telemetry/sprite.yaml\n"
       "  key_file: " + src + "/deploy/keys/demo.key\n"
       "  onboard: {downlink_rate_bps: 19200}\n"  // the vehicle's onboard telemetry
       "guidance:\n"
       "  plan: plan.yaml\n"
       "  lost_link: " + s.lost_link + "\n";
  if (!s.ground.empty()) y += "ground: " + s.ground + "\n";
  if (!s.uplink.empty() || !s.ground.empty()) {
    y += "link:\n"
         "  ground_station: {position_ned_m: [0, 0, 0]}\n"
         "  downlink: {rate_bps: 19200, overhead_bytes: 12, latency: 2ms}\n"
         "  uplink: {rate_bps: " + std::to_string(kUplinkRateBps) +
         ", overhead_bytes: " + std::to_string(kUplinkOverheadBytes) + ", latency: 150ms}\n";
    if (!s.link_silence.empty()) y += "  silence: " + s.link_silence + "\n";
    if (!s.uplink.empty())
      y += "testing:\n"
           "  guidance_uplink_stub/sprite-1:\n" + s.uplink;
  }
  return y;
}

struct RunResult {
  std::string dir, log;
  int status = -1;
  std::string db() const { return dir + "/run.sqlite"; }
};

RunResult run_scenario(const TempDir& tmp, const RunSetup& s) {
  tmp.file(s.tag + "/plan.yaml", s.plan);
  const std::string file = tmp.file(s.tag + "/scenario.yaml", scenario_text(s));
  RunResult r{tmp.path() + "/" + s.tag + "/run", tmp.path() + "/" + s.tag + "/run.log"};
  std::vector<std::string> argv{bin("skyfed"), "run", file, "--out", r.dir, "--quiet"};
  if (s.in_process) argv.push_back("--in-process");
  Process p(argv, r.log);
  r.status = p.wait(300s).value_or(-1);
  return r;
}

// (valid_ns, json) of one topic for sprite-1, in valid-time order.
std::vector<std::pair<long long, Json>> samples(const std::string& db, const std::string& topic) {
  std::vector<std::pair<long long, Json>> out;
  for (const auto& row : query(db, "SELECT valid_ns, json FROM samples WHERE topic='" + topic +
                                       "' AND key='sprite-1' ORDER BY valid_ns, seq")) {
    const auto bar = row.find('|');
    out.emplace_back(std::stoll(row.substr(0, bar)), Json::parse(row.substr(bar + 1)));
  }
  return out;
}

std::map<long long, Json> by_time(const std::vector<std::pair<long long, Json>>& v) {
  std::map<long long, Json> m;
  for (const auto& [t, j] : v) m[t] = j;
  return m;
}

// Latest sample valid at or before t.
const Json& at_or_before(const std::map<long long, Json>& m, long long t) {
  auto it = m.upper_bound(t);
  if (it == m.begin()) throw std::runtime_error("no sample at or before " + std::to_string(t));
  return std::prev(it)->second;
}

long long ceil_div(long long a, long long b) { return (a + b - 1) / b; }
// The first guidance step start at or after t (guidance.md "The federate": step rule).
long long first_guidance_step_at_or_after(long long t) {
  return ceil_div(t, kGuidanceStepNs) * kGuidanceStepNs;
}

double horizontal_distance(const Json& position_ned_m, double north_m, double east_m) {
  return std::hypot(position_ned_m[0].get<double>() - north_m,
                    position_ned_m[1].get<double>() - east_m);
}

// Link delivery instant of a frame offered at `offer_ns` onto a free uplink (docs/link.md
// LNK-1, LNK-2): serialization of payload + overhead at the rate, the latency, and the
// propagation over the range at the end of transmission (vehicle position of the link step
// that processed that instant: the latest VehicleState valid at that step's start).
long long expected_delivery_ns(long long offer_ns, long long payload_bytes,
                               const std::map<long long, Json>& vehicle_states) {
  const long long bits = (payload_bytes + kUplinkOverheadBytes) * 8;
  const long long end_ns = offer_ns + ceil_div(bits * kS, kUplinkRateBps);
  const long long step_start = (end_ns - 1) / kBaseStepNs * kBaseStepNs;
  const Json& p = at_or_before(vehicle_states, step_start)["position_ned_m"];
  const double range_m = std::sqrt(std::pow(p[0].get<double>(), 2) +
                                   std::pow(p[1].get<double>(), 2) +
                                   std::pow(p[2].get<double>(), 2));
  return end_ns + kUplinkLatencyNs + static_cast<long long>(std::ceil(range_m / kLightSpeedMps * 1e9));
}

// ---- 1. square ----

// 150 m square of fly-over waypoints at 10 m/s and 10 m (deploy/plans/square.yaml without the
// landing). Fly-over: the SPRITE-tuned fly-by anticipation at 10 m/s for a 90 deg turn is
// R tan 45 = V^2/a_lat = 200 m, longer than the 150 m legs (guidance.md "Tuning").
const std::string kSquarePlan =
    "mission:\n"
    "  home: {ground_altitude_m: 0, return_altitude_m: 10}\n"
    "  takeoff: {altitude_m: 10, at: 0s}\n"
    "  speed_mps: 10\n"
    "  acceptance_radius_m: 5\n"
    "  turn: fly_over\n"
    "  waypoints:\n"
    "    - {north_m: 150, east_m: 0}\n"
    "    - {north_m: 150, east_m: 150}\n"
    "    - {north_m: 0, east_m: 150}\n"
    "    - {north_m: 0, east_m: 0}\n"
    "  finish: hold\n";

TEST(GuidanceSystem, SquareAt10mpsIn5mpsWindCrossTrackBounded) {
  TempDir tmp("gncsys-square");
  RunSetup s = setup("square", 170, "150s");
  s.plan = kSquarePlan;
  const RunResult r = run_scenario(tmp, s);
  ASSERT_EQ(r.status, 0) << read_text(r.log);
  const auto status = samples(r.db(), "GuidanceStatus");
  const auto truth = samples(r.db(), "VehicleState");
  ASSERT_EQ(status.size(), 150u * kS / kGuidanceStepNs);

  double max_xte_m = 0.0;
  std::vector<int> order;
  long long done_ns = -1;
  for (const auto& [t, j] : status) {
    const int wp = j["waypoint"];
    if (j["mode_name"] == "waypoint" && (order.empty() || order.back() != wp)) order.push_back(wp);
    if (j["mode_name"] == "waypoint" && j["along_track_m"].get<double>() > 10.0)
      max_xte_m = std::max(max_xte_m, std::abs(j["cross_track_m"].get<double>()));
    if (j["mode_name"] == "hold" && done_ns < 0) done_ns = t;
  }
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3}));
  ASSERT_GT(done_ns, 0) << "square not completed in 150 s";
  // Bound 12 m (guidance.md "System tests with SPRITE"): 6.7 m, the steady-wind transient of
  // the same square flown in-process without turbulence (GuidanceClosedLoopSprite), plus the
  // turbulence: light Dryden at 10 m has sigma_v = 1.46 m/s (MIL-F-8785C low altitude, W20 =
  // 15 kt), and SPRITE's position loops give 1.14 m per m/s of wind change (5.7 m peak for the
  // 5 m/s wind step of the station-keeping unit test): 3 sigma_v -> 5.0 m. The 50 ms of extra
  // loop delay over the federation is small against the 3.3 s velocity-loop time constant.
  EXPECT_LT(max_xte_m, 6.7 + 5.0);
  // The 6 deg tilt demands keep SPRITE's truth attitude (oscillatory loops) below 14 deg.
  double max_tilt_rad = 0.0;
  for (const auto& [t, j] : truth)
    max_tilt_rad = std::max({max_tilt_rad, std::abs(j["attitude_rad"][0].get<double>()),
                             std::abs(j["attitude_rad"][1].get<double>())});
  EXPECT_LT(max_tilt_rad, 14.0 * kPi / 180.0);
  std::printf("square: max |xte| %.2f m, max tilt %.1f deg, done at %.2f s\n", max_xte_m,
              max_tilt_rad * 180.0 / kPi, done_ns / 1e9);
}

// ---- 2. station keeping ----

TEST(GuidanceSystem, StationKeepingIn5mpsWindWithLightTurbulenceWithinRadius) {
  TempDir tmp("gncsys-station");
  RunSetup s = setup("station", 171, "120s");
  s.plan =
      "station_keep:\n"
      "  home: {}\n"
      "  takeoff: {altitude_m: 10, at: 0s}\n"
      "  speed_mps: 5\n"
      "  point: {north_m: 0, east_m: 0, altitude_m: 10, heading_deg: 0}\n";
  const RunResult r = run_scenario(tmp, s);
  ASSERT_EQ(r.status, 0) << read_text(r.log);
  const auto nav = samples(r.db(), "NavSolution");
  double max_r = 0.0, max_r_settled = 0.0;
  for (const auto& [t, j] : nav) {
    const double d = horizontal_distance(j["position_ned_m"], 0.0, 0.0);
    max_r = std::max(max_r, d);
    if (t >= 60 * kS) max_r_settled = std::max(max_r_settled, d);
  }
  // The 5 m/s wind acts as a step at t = 0 (SPRITE starts at rest in the air). Unit test
  // (no turbulence): 5.7 m peak, i.e. 1.14 m per m/s of wind change, and 0.32 m after 60 s.
  // Light Dryden turbulence at 10 m: sigma_u = sigma_v = 1.46 m/s (MIL-F-8785C low altitude,
  // W20 = 15 kt), correlation time L_u / V = 67 m / 5 m/s = 13 s, slower than the loops, so
  // it acts like a slowly varying wind: 3 sigma (4.4 m/s) -> 5.0 m. Bounds: the step plus
  // that, 5.7 + 5.0 m, before settling ...
  EXPECT_LT(max_r, 5.7 + 5.0);
  // ... and the turbulence part alone (plus the 0.32 m residual) once the integrator has
  // trimmed the mean wind, from 60 s on.
  EXPECT_LT(max_r_settled, 0.32 + 5.0);
  const auto status = by_time(samples(r.db(), "GuidanceStatus"));
  EXPECT_EQ(status.rbegin()->second["mode_name"], "waypoint");
  std::printf("station: max radius %.2f m, after 60 s %.2f m\n", max_r, max_r_settled);
}

// ---- 3. hold from the ground through the link ----

// A long leg north at 10 m/s, so the vehicle is flying when the command arrives.
const std::string kLegPlan =
    "mission:\n"
    "  home: {ground_altitude_m: 0, return_altitude_m: 10}\n"
    "  takeoff: {altitude_m: 10, at: 0s}\n"
    "  speed_mps: 10\n"
    "  turn: fly_over\n"
    "  waypoints:\n"
    "    - {north_m: 1500, east_m: 0}\n"
    "  finish: hold\n";

// The hold_here frame handed to the radio at `command_tx_ns` (the only tx frame valid then;
// heartbeats are on whole seconds) is delivered after serialization + latency + propagation,
// and guidance switches to hold in its first step at or after the delivery.
void check_hold_over_link(const RunResult& r, long long command_tx_ns) {
  const auto tx = samples(r.db(), "RadioFrame.uplink.tx");
  const auto cmd = std::find_if(tx.begin(), tx.end(),
                                [&](const auto& f) { return f.first == command_tx_ns; });
  ASSERT_NE(cmd, tx.end()) << "no uplink tx frame valid at " << command_tx_ns;
  const long long frame_id = cmd->second["frame_id"];
  const long long bytes = cmd->second["payload_bytes"];

  // Delivered by the link after serialization + latency (+ propagation, < 1 us here).
  const auto rx = samples(r.db(), "RadioFrame.uplink.rx");
  const auto del = std::find_if(rx.begin(), rx.end(),
                                [&](const auto& f) { return f.second["frame_id"] == frame_id; });
  ASSERT_NE(del, rx.end());
  const long long delivery = del->first;
  EXPECT_EQ(del->second["delivery_ns"].get<long long>(), delivery);
  EXPECT_EQ(del->second["offered_ns"].get<long long>(), command_tx_ns);
  const auto truth = by_time(samples(r.db(), "VehicleState"));
  EXPECT_EQ(delivery, expected_delivery_ns(command_tx_ns, bytes, truth));
  const long long serialization_ns =
      ceil_div((bytes + kUplinkOverheadBytes) * 8 * kS, kUplinkRateBps);
  EXPECT_GE(delivery - command_tx_ns, serialization_ns + kUplinkLatencyNs);
  EXPECT_LT(delivery - command_tx_ns, serialization_ns + kUplinkLatencyNs + 1000);

  // Guidance switches in its first step with t >= delivery; that step's status is valid 50 ms
  // later. The status before says waypoint.
  const auto status = by_time(samples(r.db(), "GuidanceStatus"));
  const long long t_switch = first_guidance_step_at_or_after(delivery);
  EXPECT_EQ(status.at(t_switch)["mode_name"], "waypoint");
  EXPECT_EQ(status.at(t_switch + kGuidanceStepNs)["mode_name"], "hold");
  EXPECT_EQ(status.rbegin()->second["mode_name"], "hold");
  for (const auto& [t, j] : status)
    if (t <= t_switch && t > 15 * kS) {
      EXPECT_EQ(j["mode_name"], "waypoint") << t;
    }
  std::printf("hold: %lld B at %.3f s, serialization %.6f ms, delivery %.9f s, switch step %.3f s\n",
              bytes, command_tx_ns / 1e9, serialization_ns / 1e6, delivery / 1e9, t_switch / 1e9);
}

TEST(GuidanceSystem, HoldCommandFromTheGroundTakesEffectOneLinkLatencyLater) {
  TempDir tmp("gncsys-hold");
  RunSetup s = setup("hold", 172, "40s");
  s.plan = kLegPlan;
  s.lost_link = "{enabled: true, timeout: 20s, hold: 10s, then: return_home}";
  s.uplink =
      "    publish: tx\n"
      "    heartbeat_period: 1s\n"
      "    commands: [{at: 30500ms, command: hold_here}]\n";
  // Real processes (vehicle, environment, guidance, link, stub, recorder), then the same
  // scenario in-process on the same domain: identical digests (determinism rule).
  // GNCSYS_IN_PROCESS=1 runs only the in-process one (when the process binaries are stale).
  s.in_process = std::getenv("GNCSYS_IN_PROCESS") != nullptr;
  const RunResult r = run_scenario(tmp, s);
  ASSERT_EQ(r.status, 0) << read_text(r.log);
  if (!s.in_process) {
    RunSetup again = s;
    again.tag = "hold-in-process";
    again.in_process = true;
    const RunResult r2 = run_scenario(tmp, again);
    ASSERT_EQ(r2.status, 0) << read_text(r2.log);
    EXPECT_EQ(summary(r.dir)["digest"], summary(r2.dir)["digest"]);
  }
  EXPECT_EQ(samples(r.db(), "RadioFrame.uplink.tx").size(), 41u);  // 40 heartbeats + hold_here
  check_hold_over_link(r, 30'500 * kMs);
}

TEST(GuidanceSystem, HoldCommandFromSkyfedGroundScriptTakesEffectOneLinkLatencyLater) {
  // The same with the ground federate (docs/ground.md) as the sender: a scripted command due
  // at 30.5 s is submitted in the ground step starting then and sent valid at that step's end,
  // 30.51 s (ground period 1 = 10 ms).
  TempDir tmp("gncsys-ground");
  RunSetup s = setup("ground", 172, "40s");
  s.plan = kLegPlan;
  s.lost_link = "{enabled: true, timeout: 20s, hold: 10s, then: return_home}";
  s.ground = "{heartbeat_period: 1s, commands: [{at: 30500ms, command: hold_here}]}";
  const RunResult r = run_scenario(tmp, s);
  ASSERT_EQ(r.status, 0) << read_text(r.log);
  check_hold_over_link(r, 30'510 * kMs);
}

// ---- 4. lost link ----

RunSetup lost_link_setup(const std::string& tag) {
  RunSetup s = setup(tag, 173, "115s");
  s.plan = kLegPlan;
  s.lost_link = "{enabled: true, timeout: 20s, hold: 10s, then: return_home, at_home: land, "
                "on_uplink: resume}";
  // Uplink silenced from 40.5 s for 60 s: the heartbeat of 40 s is through (on air for about
  // 0.1 s), the ones from 41 s on wait in the radio's queue.
  s.link_silence = "[{from: 40500ms, for: 60s, direction: uplink}]";
  return s;
}

// `heartbeat_40s_ns`: when the sender hands the 40 s heartbeat to the radio.
void check_lost_link(const RunResult& r, long long heartbeat_40s_ns) {
  const auto truth = by_time(samples(r.db(), "VehicleState"));
  const auto tx = by_time(samples(r.db(), "RadioFrame.uplink.tx"));
  const auto rx = samples(r.db(), "RadioFrame.uplink.rx");
  const auto status = by_time(samples(r.db(), "GuidanceStatus"));
  const auto nav = by_time(samples(r.db(), "NavSolution"));
  const long long bytes = tx.at(heartbeat_40s_ns)["payload_bytes"];

  // Last delivery before the silence: the heartbeat offered at 40 s.
  const long long silence_from = 40'500 * kMs, silence_until = 100'500 * kMs;
  long long last_before = -1, first_after = -1;
  for (const auto& [t, f] : rx) {
    if (t < silence_from + kS) last_before = std::max(last_before, t);
    if (t >= silence_from + kS && first_after < 0) first_after = t;
    EXPECT_FALSE(t > silence_from + kS && t < silence_until) << "delivered inside the silence " << t;
  }
  EXPECT_EQ(last_before, expected_delivery_ns(heartbeat_40s_ns, bytes, truth));
  // After the silence the queued heartbeats drain; the first starts when the window ends.
  EXPECT_EQ(first_after, expected_delivery_ns(silence_until, bytes, truth));

  // Lost link: first guidance step with t - t_accepted >= 20 s; hold (T1) 10 s; then return
  // home; resume in the first step with t >= the first delivery after the silence.
  const long long t_accept = first_guidance_step_at_or_after(last_before);
  const long long t_lost = t_accept + 20 * kS;
  const long long t_return = t_lost + 10 * kS;
  const long long t_resume = first_guidance_step_at_or_after(first_after);
  const long long dt = kGuidanceStepNs;  // a step's status is valid at its end
  EXPECT_EQ(status.at(t_lost)["mode_name"], "waypoint");
  EXPECT_EQ(status.at(t_lost + dt)["mode_name"], "lost_link");
  EXPECT_NEAR(status.at(t_lost + dt)["time_since_uplink_s"].get<double>(), 20.0, 1e-9);
  // Hold phase: a station at the point of loss (zero along-track; the distance to go is the
  // overshoot while braking from 10 m/s, below the planned braking distance V^2 / (2 a_dec) =
  // 125 m since SPRITE brakes at up to g tan 6 deg = 1.03 m/s^2 > a_dec = 0.4 m/s^2) ...
  double max_overshoot_m = 0.0;
  for (long long t = t_lost + dt; t <= t_return; t += dt) {
    EXPECT_EQ(status.at(t)["mode_name"], "lost_link") << t;
    EXPECT_EQ(status.at(t)["along_track_m"].get<double>(), 0.0) << t;
    max_overshoot_m = std::max(max_overshoot_m, status.at(t)["distance_to_go_m"].get<double>());
  }
  EXPECT_LT(max_overshoot_m, 10.0 * 10.0 / (2 * 0.4));
  // ... then the leg home: distance to go = distance from the nav position to home.
  const Json& ret = status.at(t_return + dt);
  EXPECT_EQ(ret["mode_name"], "lost_link");
  EXPECT_NEAR(ret["distance_to_go_m"].get<double>(),
              horizontal_distance(at_or_before(nav, t_return)["position_ned_m"], 0.0, 0.0), 1e-6);
  EXPECT_GT(ret["distance_to_go_m"].get<double>(), 300.0);
  EXPECT_GT(status.at(t_resume)["along_track_m"].get<double>(), 50.0);  // flying home
  // Resumption: back on the leg to waypoint 0 (on_uplink: resume).
  EXPECT_EQ(status.at(t_resume)["mode_name"], "lost_link");
  EXPECT_EQ(status.at(t_resume + dt)["mode_name"], "waypoint");
  EXPECT_EQ(status.at(t_resume + dt)["waypoint"], 0);
  for (const auto& [t, j] : status) {
    const bool lost = t > t_lost && t <= t_resume;
    EXPECT_EQ(j["mode_name"] == "lost_link", lost) << t;
  }
  std::printf("lost link: last rx %.9f s, lost %.2f s, return %.2f s, first rx %.9f s, resume %.2f s,"
              " hold overshoot %.1f m\n", last_before / 1e9, (t_lost + dt) / 1e9,
              (t_return + dt) / 1e9, first_after / 1e9, (t_resume + dt) / 1e9, max_overshoot_m);
}

TEST(GuidanceSystem, SixtySecondSilenceGivesHoldReturnHomeAndResumption) {
  TempDir tmp("gncsys-lost");
  RunSetup s = lost_link_setup("lost");
  s.uplink =
      "    publish: tx\n"
      "    heartbeat_period: 1s\n";
  const RunResult r = run_scenario(tmp, s);
  ASSERT_EQ(r.status, 0) << read_text(r.log);
  check_lost_link(r, 40 * kS);
}

TEST(GuidanceSystem, SixtySecondSilenceWithSkyfedGroundHeartbeats) {
  // The ground federate's heartbeats (1 s grid, sent valid at the end of its step: k s + 10 ms).
  TempDir tmp("gncsys-lost-ground");
  RunSetup s = lost_link_setup("lost-ground");
  s.ground = "{heartbeat_period: 1s}";
  const RunResult r = run_scenario(tmp, s);
  ASSERT_EQ(r.status, 0) << read_text(r.log);
  check_lost_link(r, 40'010 * kMs);
}

// ---- 5. take-off, survey, return home, land ----

TEST(GuidanceSystem, TakeoffSurveyReturnHomeAndLandEndsLandedNearHome) {
  TempDir tmp("gncsys-mission");
  RunSetup s = setup("mission", 174, "200s");
  s.initial_ned_m = "[0, 0, 0]";  // on the ground station's site (no ground contact model)
  s.plan =
      "mission:\n"
      "  home: {north_m: 0, east_m: 0, ground_altitude_m: 0, return_altitude_m: 30}\n"
      "  takeoff: {altitude_m: 30, at: 0s}\n"
      "  speed_mps: 10\n"
      "  acceptance_radius_m: 5\n"
      "  turn: fly_over\n"
      "  waypoints:\n"
      "    - {north_m: 200, east_m: 0}\n"
      "    - {north_m: 200, east_m: 60}\n"
      "    - {north_m: 0, east_m: 60}\n"
      "  finish: return_home\n"
      "  at_home: land\n";
  const RunResult r = run_scenario(tmp, s);
  ASSERT_EQ(r.status, 0) << read_text(r.log);
  const auto status = by_time(samples(r.db(), "GuidanceStatus"));
  const auto truth = by_time(samples(r.db(), "VehicleState"));
  long long landed = -1;
  std::vector<std::string> modes;
  for (const auto& [t, j] : status) {
    const std::string m = j["mode_name"];
    if (modes.empty() || modes.back() != m) modes.push_back(m);
    if (m == "landed" && landed < 0) landed = t;
  }
  EXPECT_EQ(modes, (std::vector<std::string>{"idle", "takeoff", "waypoint", "return_home", "land",
                                             "landed"}));
  ASSERT_GT(landed, 0);
  const Json& at_touchdown = at_or_before(truth, landed);
  // Home acceptance radius 3 m, plus the drift while descending 30 m at 1 m/s in the wind.
  const double miss_m = horizontal_distance(at_touchdown["position_ned_m"], 0.0, 0.0);
  EXPECT_LT(miss_m, 3.0);
  // Touchdown: sensed altitude <= ground + 0.3 m (guidance default), truth within 0.5 m.
  EXPECT_LT(std::abs(at_touchdown["altitude_m"].get<double>()), 0.5);
  std::printf("mission: landed at %.2f s, %.2f m from home, truth altitude %.2f m\n", landed / 1e9,
              miss_m, at_touchdown["altitude_m"].get<double>());
}

}  // namespace
