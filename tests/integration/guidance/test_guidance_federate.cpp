// Integration test of the guidance federate `skyfed-guidance` (issue 7 items 1, 3, 4;
// docs/guidance.md "The federate") with the point-mass stand-in and the scripted uplink stub:
// waypoint progress, a hold_here telecommand taking effect at the expected step, bad-HMAC and
// replayed frames rejected and reported, lost link at the expected step, identical digests
// (in-process twice, real processes once). DDS domains 135-139.
#include <gtest/gtest.h>

#include <map>

#include "../harness.h"

using namespace skyfed::testing;
using namespace std::chrono_literals;

namespace {

constexpr long long kStepNs = 100'000'000;  // 100 ms
constexpr long long kMs = 1'000'000;

const std::string kPlan =
    "mission:\n"
    "  home: {north_m: 0, east_m: 0, ground_altitude_m: 0, return_altitude_m: 10}\n"
    "  takeoff: {altitude_m: 10, at: 0s}\n"
    "  speed_mps: 5\n"
    "  acceptance_radius_m: 3\n"
    // Fly-over: at 5 m/s the fly-by anticipation for a 90 deg turn (R tan 45 = 50 m) is longer
    // than the 40 m first leg, which would switch at once.
    "  turn: fly_over\n"
    "  waypoints:\n"
    "    - {north_m: 40, east_m: 0}\n"
    "    - {north_m: 40, east_m: 120}\n"
    "  finish: hold\n";

// Uplink script of the mission run: a good heartbeat (counter 1), the same frame replayed, a
// frame with a corrupted tag (counter 2, never accepted), hold_here (counter 3) at 30.05 s.
const std::string kMissionUplink =
    "    commands:\n"
    "      - {at: 3050ms, command: heartbeat}\n"
    "      - {at: 4050ms, replay: true}\n"
    "      - {at: 5050ms, command: heartbeat, tamper: true}\n"
    "      - {at: 30050ms, command: hold_here}\n";

std::string scenario(int domain, const std::string& duration, const std::string& lost_link,
                     const std::string& uplink) {
  const std::string src = SKYFED_SOURCE_DIR;
  return "name: gncfed\n"
         "seed: 5\n"
         "federation:\n"
         "  domain: " + std::to_string(domain) + "\n"
         "  step: 100ms\n"
         "  duration: " + duration + "\n"
         "  pacing: afap\n"
         "  join_timeout: 30s\n"
         "federates:\n"
         "  guidance/sprite-1: {period: 1}\n"
         "  guidance_point_mass/sprite-1: {period: 1}\n"
         "  guidance_uplink_stub/sprite-1: {period: 1}\n"
         "  recorder: {period: 1}\n"
         "telemetry:\n"
         "  dictionary: " + src + "/deploy/telemetry/sprite.yaml\n"
         "  key_file: " + src + "/deploy/keys/demo.key\n"
         "guidance:\n"
         "  plan: plan.yaml\n"
         "  lost_link: " + lost_link + "\n"
         "testing:\n"
         "  guidance_uplink_stub/sprite-1:\n" + uplink;
}

struct Run {
  std::string dir, log;
  int status = -1;
  std::string db() const { return dir + "/run.sqlite"; }
};

Run run_scenario(const TempDir& tmp, const std::string& tag, const std::string& text,
                 bool in_process) {
  tmp.file("plan.yaml", kPlan);
  const auto s = tmp.file(tag + ".yaml", text);
  Run r{tmp.path() + "/" + tag, tmp.path() + "/" + tag + ".log"};
  std::vector<std::string> args{"run", s, "--out", r.dir, "--quiet"};
  if (in_process) args.push_back("--in-process");
  r.status = run_skyfed(args, r.log);
  return r;
}

// GuidanceStatus samples by valid time.
std::map<long long, nlohmann::json> statuses(const std::string& db) {
  std::map<long long, nlohmann::json> out;
  for (const auto& row : query(db, "SELECT valid_ns, json FROM samples WHERE topic='GuidanceStatus' "
                                   "AND key='sprite-1' ORDER BY valid_ns")) {
    const auto bar = row.find('|');
    out[std::stoll(row.substr(0, bar))] = nlohmann::json::parse(row.substr(bar + 1));
  }
  return out;
}

// Three runs of the mission scenario (in-process twice, processes once) and the lost-link run.
struct Runs {
  TempDir tmp{"gncfed"};
  Run mission[3];
  Run lost;
  Runs() {
    const std::string no_loss = "{enabled: true, timeout: 100s}";
    for (int i = 0; i < 3; ++i)
      mission[i] = run_scenario(tmp, "m" + std::to_string(i),
                                scenario(135 + i, "40s", no_loss, kMissionUplink), i < 2);
    // Lost link after 5 s without a valid command; the one heartbeat is delivered at 2.05 s.
    lost = run_scenario(tmp, "lost",
                        scenario(138, "10s", "{enabled: true, timeout: 5s, hold: 10s}",
                                 "    commands:\n      - {at: 2050ms, command: heartbeat}\n"),
                        true);
  }
};

const Runs& runs() {
  static Runs r;
  return r;
}

TEST(GuidanceFederate, PublishesDemandAndStatusEveryStepIdleBeforeTheFirstNavSolution) {
  const auto& r = runs();
  ASSERT_EQ(r.mission[0].status, 0) << read_text(r.mission[0].log);
  const auto s = summary(r.mission[0].dir);
  EXPECT_EQ(s["outcome"], "finished");
  const long long steps = 40'000'000'000LL / kStepNs;
  EXPECT_EQ(query_int(r.mission[0].db(), "SELECT COUNT(*) FROM samples WHERE topic='GuidanceDemand'"), steps);
  EXPECT_EQ(query_int(r.mission[0].db(), "SELECT COUNT(*) FROM samples WHERE topic='GuidanceStatus'"), steps);
  const auto st = statuses(r.mission[0].db());
  // Step 0 has no NavSolution (the stand-in's first is valid at 0.1 s): idle, then take-off.
  EXPECT_EQ(st.at(kStepNs)["mode_name"], "idle");
  EXPECT_EQ(st.at(2 * kStepNs)["mode_name"], "takeoff");
  EXPECT_EQ(s["federates"]["guidance/sprite-1"]["stats"]["steps_without_nav"], 1);
}

TEST(GuidanceFederate, WaypointModeProgressesThroughThePlan) {
  const auto& r = runs();
  ASSERT_EQ(r.mission[0].status, 0) << read_text(r.mission[0].log);
  const auto st = statuses(r.mission[0].db());
  long long first_wp0 = -1, first_wp1 = -1;
  double dtg_start = -1, dtg_before_switch = -1;
  for (const auto& [t, j] : st) {
    if (t > 30'000 * kMs) break;  // before the hold_here
    if (j["mode_name"] != "waypoint") continue;
    if (j["waypoint"] == 0) {
      if (first_wp0 < 0) { first_wp0 = t; dtg_start = j["distance_to_go_m"]; }
      dtg_before_switch = j["distance_to_go_m"];
    }
    if (j["waypoint"] == 1 && first_wp1 < 0) first_wp1 = t;
  }
  ASSERT_GT(first_wp0, 0);
  ASSERT_GT(first_wp1, first_wp0);
  // Leg 0 starts about 40 m out and ends inside the 3 m acceptance radius.
  EXPECT_NEAR(dtg_start, 40.0, 1.0);
  EXPECT_LT(dtg_before_switch, 3.0 + 0.5);  // 0.5 m: one 100 ms step at 5 m/s
}

TEST(GuidanceFederate, HoldHereTakesEffectInTheStatusValidRightAfterItsStep) {
  const auto& r = runs();
  ASSERT_EQ(r.mission[0].status, 0) << read_text(r.mission[0].log);
  const auto st = statuses(r.mission[0].db());
  // Delivered at 30.05 s: read by the step at t = 30.1 s, whose status is valid at 30.2 s.
  EXPECT_EQ(st.at(30'100 * kMs)["mode_name"], "waypoint");
  EXPECT_EQ(st.at(30'200 * kMs)["mode_name"], "hold");
  EXPECT_EQ(st.at(40'000 * kMs)["mode_name"], "hold");
  const auto stats = summary(r.mission[0].dir)["federates"]["guidance/sprite-1"]["stats"];
  EXPECT_EQ(stats["accepted"], 2);  // heartbeat #1 and hold_here #3
}

TEST(GuidanceFederate, ReplayedAndBadHmacFramesAreRejectedAndReported) {
  const auto& r = runs();
  ASSERT_EQ(r.mission[0].status, 0) << read_text(r.mission[0].log);
  const auto st = statuses(r.mission[0].db());
  EXPECT_EQ(st.at(4'100 * kMs)["last_rejection"], "");
  // The replay is read in the step at 4.1 s, reported at 4.2 s; the bad tag at 5.1 s / 5.2 s.
  EXPECT_NE(st.at(4'200 * kMs)["last_rejection"].get<std::string>().find("replayed_counter"),
            std::string::npos) << st.at(4'200 * kMs);
  EXPECT_NE(st.at(5'200 * kMs)["last_rejection"].get<std::string>().find("bad_hmac"),
            std::string::npos) << st.at(5'200 * kMs);
  // The valid heartbeat at 3.05 s restarted the uplink clock at t = 3.1 s.
  EXPECT_NEAR(st.at(5'200 * kMs)["time_since_uplink_s"].get<double>(), 2.0, 1e-9);
  const auto stats = summary(r.mission[0].dir)["federates"]["guidance/sprite-1"]["stats"];
  EXPECT_EQ(stats["rejected"], 2);
  EXPECT_EQ(stats["rejections"]["replayed_counter"], 1);
  EXPECT_EQ(stats["rejections"]["bad_hmac"], 1);
}

TEST(GuidanceFederate, LostLinkAtExactlyTheTimeoutAfterTheLastValidCommand) {
  const auto& r = runs();
  ASSERT_EQ(r.lost.status, 0) << read_text(r.lost.log);
  const auto st = statuses(r.lost.db());
  // Heartbeat handled at t = 2.1 s; timeout 5 s: the step at t = 7.1 s enters lost_link, so the
  // status valid at 7.2 s is the first to say so.
  EXPECT_NE(st.at(7'100 * kMs)["mode_name"], "lost_link");
  EXPECT_EQ(st.at(7'200 * kMs)["mode_name"], "lost_link");
  EXPECT_NEAR(st.at(7'200 * kMs)["time_since_uplink_s"].get<double>(), 5.0, 1e-9);
  for (const auto& [t, j] : st)
    if (t < 7'200 * kMs) EXPECT_NE(j["mode_name"], "lost_link") << t;
}

TEST(GuidanceFederate, DigestsIdenticalOnRepeatAndWithRealProcesses) {
  const auto& r = runs();
  for (int i = 0; i < 3; ++i) ASSERT_EQ(r.mission[i].status, 0) << read_text(r.mission[i].log);
  const auto s0 = summary(r.mission[0].dir), s1 = summary(r.mission[1].dir),
             s2 = summary(r.mission[2].dir);
  EXPECT_EQ(s0["digest"], s1["digest"]);
  EXPECT_EQ(s0["digest"], s2["digest"]);
  for (const char* f : {"guidance/sprite-1", "guidance_point_mass/sprite-1",
                        "guidance_uplink_stub/sprite-1"}) {
    EXPECT_EQ(s0["federates"][f]["digest"], s1["federates"][f]["digest"]) << f;
    EXPECT_EQ(s0["federates"][f]["digest"], s2["federates"][f]["digest"]) << f;
  }
}

}  // namespace
