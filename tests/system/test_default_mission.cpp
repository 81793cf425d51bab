// The default mission end to end (issue 9 "What must be shown"): deploy/scenarios/sprite-survey.yaml
// run as the README's main command runs it (`skyfed run SCENARIO --report`, after set-up), checked
// from what it recorded — mission completed, landed near home, lost link entered and left at the
// instants the lost-link rule gives, no packet lost that the queue and store sizes allowed to keep,
// the report written — and the digest of a second run (in-process) identical.
// DDS domain 180 (the scenario's own domain 17 is left to users' runs).
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "harness.h"

namespace {

using namespace std::chrono_literals;
using namespace skyfed::testing;
using Json = nlohmann::json;

const std::string kScenario = std::string(SKYFED_SOURCE_DIR) + "/deploy/scenarios/sprite-survey.yaml";
constexpr long long kMs = 1'000'000;
constexpr long long kGuidanceStepNs = 50 * kMs;  // guidance/sprite-1 period 5 x 10 ms
constexpr long long kSilenceFromNs = 60'000 * kMs, kSilenceToNs = 90'000 * kMs;
constexpr long long kLostLinkTimeoutNs = 15'000 * kMs;

// First grid instant of the guidance (multiples of its 50 ms period) at or after t.
long long guidance_step_at_or_after(long long t_ns) {
  return (t_ns + kGuidanceStepNs - 1) / kGuidanceStepNs * kGuidanceStepNs;
}

struct Mission {
  TempDir dir{"default-mission"};
  std::string run = dir.path() + "/run";
  int status = -1;
  Mission() { status = run_skyfed({"run", kScenario, "--out", run, "--domain", "180", "--report"}, dir.path() + "/log"); }
  std::string db() const { return run + "/run.sqlite"; }
};

Mission& mission() {
  static Mission m;  // one run of about 30 s shared by the checks below
  return m;
}

TEST(DefaultMission, CompletesWithALandingNearHome) {
  Mission& m = mission();
  ASSERT_EQ(m.status, 0) << read_text(m.dir.path() + "/log");
  const Json s = summary(m.run);
  EXPECT_EQ(s["outcome"], "completed");
  EXPECT_NE(s["reason"].get<std::string>().find("landed"), std::string::npos) << s["reason"];
  EXPECT_EQ(s["federates"]["guidance/sprite-1"]["stats"]["final_mode"], "landed");
  // Truth at the last recorded state: on the ground (guidance's touchdown rule: sensed altitude
  // within 0.3 m of the ground) and within 3 m of home — the 5 m home acceptance radius is where
  // the descent starts; the descent holds the home point against the 5 m/s wind (measured 1.5 m in
  // GuidanceSystem.TakeoffSurveyReturnHomeAndLandEndsLandedNearHome).
  const auto last = query(m.db(),
                          "SELECT json FROM samples WHERE topic='VehicleState' ORDER BY valid_ns DESC LIMIT 1");
  ASSERT_EQ(last.size(), 1u);
  const Json v = Json::parse(last[0]);
  const double n = v["position_ned_m"][0], e = v["position_ned_m"][1];
  EXPECT_LT(std::hypot(n, e), 3.0);
  EXPECT_LT(std::abs(v["altitude_m"].get<double>()), 0.5);
  // The survey was flown: every waypoint of the plan became active in turn.
  const auto waypoints = query(m.db(),
                               "SELECT DISTINCT json_extract(json, '$.waypoint') FROM samples "
                               "WHERE topic='GuidanceStatus' AND json_extract(json, '$.mode_name')='waypoint' ORDER BY 1");
  EXPECT_EQ(waypoints, (std::vector<std::string>{"0", "1", "2", "3", "4"}));
}

TEST(DefaultMission, LostLinkEnteredAndLeftAtTheInstantsOfTheRule) {
  Mission& m = mission();
  ASSERT_EQ(m.status, 0);
  // Uplink frames delivered to the vehicle, by delivery instant.
  std::vector<long long> rx;
  for (const auto& row : query(m.db(), "SELECT json_extract(json, '$.delivery_ns') FROM samples "
                                       "WHERE topic='RadioFrame.uplink.rx' ORDER BY valid_ns"))
    rx.push_back(std::stoll(row));
  ASSERT_FALSE(rx.empty());
  long long last_before = -1, first_after = -1;
  for (long long d : rx) {
    EXPECT_FALSE(d >= kSilenceFromNs && d < kSilenceToNs) << "uplink frame delivered inside the silence at " << d;
    if (d < kSilenceFromNs) last_before = d;
    if (d >= kSilenceToNs && first_after < 0) first_after = d;
  }
  ASSERT_GT(last_before, 0);
  ASSERT_GT(first_after, 0);
  // docs/guidance.md "The federate": a command delivered at d is taken in the first guidance step
  // with t >= d; lost link is entered in the first step with t - t_taken >= timeout; the status of
  // a step is valid at its end (t + 50 ms).
  const long long taken = guidance_step_at_or_after(last_before);
  const long long entered_valid = guidance_step_at_or_after(taken + kLostLinkTimeoutNs) + kGuidanceStepNs;
  const long long resumed_valid = guidance_step_at_or_after(first_after) + kGuidanceStepNs;
  const auto modes = query(m.db(), "SELECT valid_ns, json_extract(json, '$.mode_name') FROM samples "
                                   "WHERE topic='GuidanceStatus' ORDER BY valid_ns");
  long long first_lost = -1, first_after_lost = -1;
  std::string after_mode;
  for (const auto& row : modes) {
    const long long t = std::stoll(row.substr(0, row.find('|')));
    const std::string mode = row.substr(row.find('|') + 1);
    if (mode == "lost_link" && first_lost < 0) first_lost = t;
    if (first_lost >= 0 && first_after_lost < 0 && mode != "lost_link") {
      first_after_lost = t;
      after_mode = mode;
    }
  }
  EXPECT_EQ(first_lost, entered_valid);
  EXPECT_EQ(first_after_lost, resumed_valid);
  EXPECT_EQ(after_mode, "waypoint");  // on_uplink: resume
  std::printf("last uplink %.3f s, lost link %.3f s, first uplink after %.3f s, resumed %.3f s\n",
              last_before / 1e9, first_lost / 1e9, first_after / 1e9, first_after_lost / 1e9);
}

TEST(DefaultMission, NoPacketLostThatTheSizesAllowedToKeep) {
  Mission& m = mission();
  ASSERT_EQ(m.status, 0);
  const Json s = summary(m.run);
  const Json& link = s["federates"]["link"]["stats"]["vehicles"]["sprite-1"];
  const Json& onboard = s["federates"]["vehicle/sprite-1"]["stats"]["onboard"];
  const Json& ground = s["federates"]["ground"]["stats"];
  // The 16 kB radio queue and the 256 kB store are far above the 30 s backlog (~21 kB): nothing
  // may be dropped, by the link (any cause) or from the store.
  EXPECT_EQ(link["downlink"]["dropped_frames"], 0);
  EXPECT_EQ(link["uplink"]["dropped_frames"], 0);
  std::uint64_t stored = 0;
  for (const auto& [apid, a] : onboard["apids"].items()) {
    EXPECT_EQ(a["dropped_store"], 0) << apid;
    stored += a["stored"].get<std::uint64_t>();
  }
  // 30 s of every packet at its period were stored (deploy/telemetry/sprite.yaml: nav 10 Hz,
  // air 5 Hz, fcs 2 Hz, guidance 2 Hz, onboard 1 Hz = 20 packets/s), give or take the packets due
  // at the two edges of the window.
  EXPECT_NEAR(static_cast<double>(stored), 30 * 20.0, 5.0);
  EXPECT_EQ(onboard["store_packets"], 0);  // all played back before the end
  // Every packet generated onboard is archived at the ground exactly once, except those of the
  // last step, still on air when the run ended (at most one 100 ms nav period's worth).
  std::map<std::string, std::uint64_t> generated;
  for (const auto& [apid, a] : onboard["apids"].items()) generated[apid] = a["generated"];
  std::uint64_t played_back = 0;
  for (const auto& [name, p] : ground["packets"].items()) {
    char apid[8];
    std::snprintf(apid, sizeof apid, "0x%03x", p["apid"].get<int>());
    ASSERT_TRUE(generated.count(apid)) << apid;
    EXPECT_EQ(p["missing"], 0) << name;
    EXPECT_EQ(p["duplicates"], 0) << name;
    const std::uint64_t archived = p["archived"];
    EXPECT_LE(archived, generated[apid]) << name;
    EXPECT_GE(archived + 1, generated[apid]) << name;
    played_back += p["received_stored"].get<std::uint64_t>();
  }
  EXPECT_EQ(played_back, stored);
  // LinkStats add up at the end: offered = delivered + dropped + queued + in flight.
  const auto rows = query(m.db(), "SELECT json FROM samples WHERE topic='LinkStats' ORDER BY valid_ns DESC LIMIT 2");
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& r : rows) {
    const Json j = Json::parse(r);
    EXPECT_EQ(j["offered_frames"].get<std::uint64_t>(),
              j["delivered_frames"].get<std::uint64_t>() + j["dropped_queue_frames"].get<std::uint64_t>() +
                  j["dropped_loss_frames"].get<std::uint64_t>() + j["dropped_silence_frames"].get<std::uint64_t>() +
                  j["dropped_los_frames"].get<std::uint64_t>() + j["queued_frames"].get<std::uint64_t>() +
                  j["in_flight_frames"].get<std::uint64_t>());
  }
}

TEST(DefaultMission, ReportWrittenAndSecondRunHasTheSameDigest) {
  Mission& m = mission();
  ASSERT_EQ(m.status, 0);
  const std::string html = read_text(m.run + "/report/index.html");
  EXPECT_NE(html.find("sprite-survey"), std::string::npos);
  EXPECT_NE(html.find("data:image/png;base64,"), std::string::npos);
  const std::string second = m.dir.path() + "/second";
  ASSERT_EQ(run_skyfed({"run", kScenario, "--out", second, "--in-process", "--quiet"}, m.dir.path() + "/log2"), 0);
  EXPECT_EQ(summary(second)["digest"], summary(m.run)["digest"]);
  EXPECT_EQ(summary(second)["steps_completed"], summary(m.run)["steps_completed"]);
}

}  // namespace
