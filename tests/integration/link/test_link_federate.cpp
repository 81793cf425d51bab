// Integration tests of the link federate skyfed-link (issue 6 item 4; docs/link.md "The
// federate"): saturation throughput, exact delivery instants, a scheduled silence window,
// LinkStats bookkeeping at every recorded step, operator silence through `skyfed control` in a
// realtime run, and identical digests over repeated and in-process runs. DDS domains 125-129.
#include <gtest/gtest.h>

#include <cmath>

#include "harness.h"
#include "link/federate.h"

using namespace skyfed::testing;
using namespace std::chrono_literals;

namespace {

constexpr long long kMs = 1'000'000;
constexpr long long kS = 1'000'000'000;

// ⌈bits·10⁹ / R⌉ (LNK-1).
long long tx_ns(long long payload, long long overhead, long long rate_bps) {
  const long long num = (payload + overhead) * 8 * kS;
  return (num + rate_bps - 1) / rate_bps;
}

struct Scenario {
  int domain = 125;
  std::string duration = "10s";
  std::string pacing = "afap";
  std::string vehicles = "  uav-1: {initial: {position_ned_m: [0, 0, 0]}}\n";
  std::string link;   // the link: section body (indented two spaces)
  std::string flows;  // radio_source flows (flow mappings, one per line, indented four spaces)

  std::string text() const {
    return "name: linkfed\n"
           "seed: 11\n"
           "federation:\n"
           "  domain: " + std::to_string(domain) + "\n"
           "  step: 10ms\n"
           "  duration: " + duration + "\n"
           "  pacing: " + pacing + "\n"
           "  join_timeout: 30s\n"
           "federates:\n"
           "  link: {period: 1}\n"
           "  radio_source: {period: 1}\n"
           "  radio_sink: {period: 1}\n"
           "  recorder: {period: 1}\n"
           "vehicles:\n" + vehicles +
           "link:\n" + link +
           "testing:\n"
           "  radio_source:\n"
           "    flows:\n" + flows;
  }
};

// Runs the scenario to completion in `dir`/`name`; returns the run directory.
std::string run_scenario(const TempDir& dir, const Scenario& s, const std::string& name,
                         const std::vector<std::string>& extra = {}) {
  const auto file = dir.file(name + ".yaml", s.text());
  const std::string run = dir.path() + "/" + name;
  std::vector<std::string> args{"run", file, "--out", run, "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  const int st = run_skyfed(args, dir.path() + "/" + name + ".log");
  EXPECT_EQ(st, 0) << read_text(dir.path() + "/" + name + ".log");
  return run;
}

// LNK-9 through the federate: offered = delivered + dropped + queued + in flight in every
// recorded LinkStats sample, frames and bytes. Returns the number of samples checked.
long long expect_stats_add_up(const std::string& db) {
  const long long bad = query_int(
      db,
      "SELECT COUNT(*) FROM samples WHERE topic='LinkStats' AND ("
      "json_extract(json,'$.offered_frames') != json_extract(json,'$.delivered_frames') + "
      "json_extract(json,'$.dropped_queue_frames') + json_extract(json,'$.dropped_loss_frames') + "
      "json_extract(json,'$.dropped_silence_frames') + json_extract(json,'$.dropped_los_frames') + "
      "json_extract(json,'$.queued_frames') + json_extract(json,'$.in_flight_frames') OR "
      "json_extract(json,'$.offered_bytes') != json_extract(json,'$.delivered_bytes') + "
      "json_extract(json,'$.dropped_bytes') + json_extract(json,'$.queued_bytes') + "
      "json_extract(json,'$.in_flight_bytes'))");
  EXPECT_EQ(bad, 0);
  return query_int(db, "SELECT COUNT(*) FROM samples WHERE topic='LinkStats'");
}

const char* kSaturatingLink =
    "  downlink: {rate_bps: 9600, overhead_bytes: 12, latency: 2ms, queue_bytes: 1000}\n"
    "  uplink: {rate_bps: 2400, overhead_bytes: 12, latency: 2ms, queue_bytes: 2048}\n";
const char* kSaturatingFlows =
    "      - {vehicle: uav-1, direction: downlink, bytes: 100, period: 10ms}\n"
    "      - {vehicle: uav-1, direction: uplink, bytes: 20, period: 100ms, start: 50ms}\n";

// 19.2 kbit/s downlink with room for a silence backlog; a slow uplink.
const char* kBacklogLink =
    "  downlink: {rate_bps: 19200, overhead_bytes: 12, latency: 2ms, queue_bytes: 16384}\n"
    "  uplink: {rate_bps: 2400, overhead_bytes: 12, latency: 2ms}\n";

// RadioStatus samples of `direction` reporting silence.
long long silent_status_rows(const std::string& db, const std::string& direction) {
  return query_int(db, "SELECT COUNT(*) FROM samples WHERE topic='RadioStatus' AND "
                       "json_extract(json,'$.silence') AND json_extract(json,'$.direction')='" +
                           direction + "'");
}

}  // namespace

TEST(LinkFederate, SilenceArgumentsParseOrAreRejected) {
  using skyfed::link::SilenceDirection;
  std::string err;
  auto a = skyfed::link::parse_silence_arguments("on downlink", &err);
  ASSERT_TRUE(a);
  EXPECT_TRUE(a->on);
  EXPECT_EQ(a->which, SilenceDirection::kDownlink);
  auto b = skyfed::link::parse_silence_arguments(" off ", &err);
  ASSERT_TRUE(b);
  EXPECT_FALSE(b->on);
  EXPECT_EQ(b->which, SilenceDirection::kBoth);
  EXPECT_EQ(skyfed::link::parse_silence_arguments("on uplink", &err)->which, SilenceDirection::kUplink);
  EXPECT_FALSE(skyfed::link::parse_silence_arguments("", &err));
  EXPECT_FALSE(skyfed::link::parse_silence_arguments("maybe", &err));
  EXPECT_NE(err.find("'maybe'"), std::string::npos) << err;
  EXPECT_FALSE(skyfed::link::parse_silence_arguments("on sideways", &err));
  EXPECT_FALSE(skyfed::link::parse_silence_arguments("on downlink now", &err));
}

// LNK-10 through `skyfed validate`: a typo in the link section names file:line:col and key.
TEST(LinkFederate, BadLinkSectionIsRejectedWithItsPosition) {
  TempDir dir("linkfed-validate");
  Scenario s;
  s.link = "  downlink: {rate_bps: 9600, latncy: 2ms}\n  uplink: {rate_bps: 2400}\n";
  s.flows = kSaturatingFlows;
  const auto file = dir.file("bad.yaml", s.text());
  EXPECT_EQ(run_skyfed({"validate", file}, dir.path() + "/log", 60s), 2);
  const std::string log = read_text(dir.path() + "/log");
  EXPECT_NE(log.find("bad.yaml:"), std::string::npos) << log;
  EXPECT_NE(log.find("link.downlink.latncy"), std::string::npos) << log;
}

// Throughput at saturation = R·L/(L+H) (docs/link.md "Serialization"): 100 B every 10 ms
// (80 kbit/s) into 9600 bit/s with 12 B overhead. The channel is busy from the first offer at
// 10 ms; a frame counts when its delivery (end + 2 ms) is within the 10 s run.
TEST(LinkFederate, SaturatedThroughputIsRateTimesPayloadShare) {
  TempDir dir("linkfed-sat");
  Scenario s;
  s.domain = 125;
  s.link = kSaturatingLink;
  s.flows = kSaturatingFlows;
  const std::string run = run_scenario(dir, s, "sat");
  auto sum = summary(run);
  ASSERT_EQ(sum["outcome"], "finished");
  const std::string db = run + "/run.sqlite";
  const long long delivered_bytes = query_int(
      db, "SELECT SUM(json_extract(json,'$.payload_bytes')) FROM samples "
          "WHERE topic='RadioFrame.downlink.rx'");
  const double expected = 9600.0 * 100.0 / 112.0 * (10.0 - 0.010 - 0.002) / 8.0;  // 10 701.4 B
  EXPECT_NEAR(static_cast<double>(delivered_bytes), expected, 100.0);  // one frame
  // The same count in the link's final LinkStats and at the sink (which checked every frame).
  EXPECT_EQ(query_int(db, "SELECT json_extract(json,'$.delivered_bytes') FROM samples WHERE "
                          "topic='LinkStats' AND json_extract(json,'$.direction')='downlink' "
                          "ORDER BY valid_ns DESC LIMIT 1"),
            delivered_bytes);
  // The sink's last step starts at 9.99 s: it has seen every frame delivered by then (106; the
  // 107th arrives at 12 ms + 107·T_tx = 9.998667 s).
  EXPECT_EQ(sum["federates"]["radio_sink"]["stats"]["downlink_bytes"],
            query_int(db, "SELECT SUM(json_extract(json,'$.payload_bytes')) FROM samples WHERE "
                          "topic='RadioFrame.downlink.rx' AND valid_ns <= 9990000000"));
  EXPECT_GT(query_int(db, "SELECT json_extract(json,'$.dropped_queue_frames') FROM samples WHERE "
                          "topic='LinkStats' AND json_extract(json,'$.direction')='downlink' "
                          "ORDER BY valid_ns DESC LIMIT 1"),
            800);  // 999 offered, ~107 delivered, ~9 queued or in flight
  // 1000 steps x 2 directions, all adding up.
  EXPECT_EQ(expect_stats_add_up(db), 2000);
  // The link holds no payload it will never deliver: held = queued + in flight at the end.
  const auto& down = sum["federates"]["link"]["stats"]["vehicles"]["uav-1"]["downlink"];
  EXPECT_EQ(down["payloads_held"].get<long long>(),
            down["queued_frames"].get<long long>() + down["in_flight_frames"].get<long long>());
}

// Delivery instant = offer + ⌈(L+H)·8/R⌉ + latency + ⌈range/c⌉ exactly (LNK-1/2), with the
// vehicle at its initial position 4000 m east of the station (no VehicleState in this run).
TEST(LinkFederate, DeliveryInstantsAreSerializationPlusLatencyExactly) {
  TempDir dir("linkfed-exact");
  Scenario s;
  s.domain = 126;
  s.duration = "3s";
  s.vehicles = "  uav-1: {initial: {position_ned_m: [0, 4000, 0]}}\n";
  s.link = "  downlink: {rate_bps: 19200, overhead_bytes: 12, latency: 2ms}\n"
           "  uplink: {rate_bps: 2400, overhead_bytes: 12, latency: 5ms}\n";
  s.flows = "      - {vehicle: uav-1, direction: downlink, bytes: 100, period: 500ms}\n"
            "      - {vehicle: uav-1, direction: uplink, bytes: 20, period: 1s, start: 250ms}\n";
  const std::string run = run_scenario(dir, s, "exact");
  const std::string db = run + "/run.sqlite";
  const long long light_ns = static_cast<long long>(std::ceil(4000.0 * 1e9 / 299'792'458.0));
  ASSERT_EQ(light_ns, 13'343);
  struct Dir {
    const char* name;
    long long expected_delay_ns;
    long long frames;
  };
  for (const Dir d : {Dir{"downlink", tx_ns(100, 12, 19200) + 2 * kMs + light_ns, 5},
                      Dir{"uplink", tx_ns(20, 12, 2400) + 5 * kMs + light_ns, 3}}) {
    const std::string topic = std::string("RadioFrame.") + d.name;
    auto rows = query(db,
                      "SELECT tx.valid_ns, rx.valid_ns, json_extract(rx.json,'$.delivery_ns'), "
                      "json_extract(rx.json,'$.offered_ns') FROM samples rx JOIN samples tx ON "
                      "json_extract(rx.json,'$.frame_id') = json_extract(tx.json,'$.frame_id') "
                      "WHERE rx.topic='" + topic + ".rx' AND tx.topic='" + topic + ".tx' "
                      "ORDER BY rx.valid_ns");
    // downlink: frames at 0.5 .. 2.5 s (the one at 3.0 s is offered at the end); uplink 0.25,
    // 1.25, 2.25 s.
    ASSERT_EQ(static_cast<long long>(rows.size()), d.frames) << d.name;
    for (const auto& r : rows) {
      long long tx_valid, rx_valid, delivery, offered;
      ASSERT_EQ(std::sscanf(r.c_str(), "%lld|%lld|%lld|%lld", &tx_valid, &rx_valid, &delivery, &offered), 4);
      EXPECT_EQ(rx_valid, tx_valid + d.expected_delay_ns) << d.name << " " << r;
      EXPECT_EQ(delivery, rx_valid) << r;
      EXPECT_EQ(offered, tx_valid) << r;  // offered at its valid time (a step start)
    }
  }
  EXPECT_EQ(tx_ns(100, 12, 19200), 46'666'667);
  EXPECT_EQ(expect_stats_add_up(db), 600);
}

// A scheduled downlink silence [2 s, 4 s) (LNK-7): 100 B every 100 ms from 60 ms at 19.2 kbit/s
// (46.67 ms per frame). The frame offered at 1.96 s is on air at 2 s and lost (silence); nothing
// is delivered inside the window; the 20 frames offered inside it are queued and the backlog
// starts at 4 s exactly and drains at the spare capacity (~1.8 s).
TEST(LinkFederate, ScheduledSilenceDeliversNothingInsideAndDrainsAfter) {
  TempDir dir("linkfed-silence");
  Scenario s;
  s.domain = 127;
  s.duration = "8s";
  s.link = std::string(kBacklogLink) + "  silence: [{from: 2s, for: 2s, direction: downlink}]\n";
  s.flows = "      - {vehicle: uav-1, direction: downlink, bytes: 100, period: 100ms, start: 60ms}\n"
            "      - {vehicle: uav-1, direction: uplink, bytes: 20, period: 500ms}\n";
  const std::string run = run_scenario(dir, s, "silence");
  const std::string db = run + "/run.sqlite";
  const long long t_tx = tx_ns(100, 12, 19200);
  const std::string rx = "SELECT COUNT(*) FROM samples WHERE topic='RadioFrame.downlink.rx' AND ";
  // Frames that ended before 2 s arrive by 2.002 s; nothing else until the backlog.
  EXPECT_EQ(query_int(db, rx + "valid_ns > 2002000000 AND valid_ns < 4000000000"), 0);
  EXPECT_EQ(query_int(db, "SELECT MIN(valid_ns) FROM samples WHERE topic='RadioFrame.downlink.rx' "
                          "AND valid_ns >= 4000000000"),
            4 * kS + t_tx + 2 * kMs);
  // The uplink is not silenced: its frames offered at 2.0, 2.5, 3.0 and 3.5 s arrive inside.
  EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM samples WHERE topic='RadioFrame.uplink.rx' AND "
                          "valid_ns > 2000000000 AND valid_ns < 4000000000"),
            4);
  const std::string last =
      "SELECT json_extract(json,'$.X') FROM samples WHERE topic='LinkStats' AND "
      "json_extract(json,'$.direction')='downlink' ORDER BY valid_ns DESC LIMIT 1";
  auto final_of = [&](const std::string& field) {
    std::string q = last;
    q.replace(q.find("$.X"), 3, "$." + field);
    return query_int(db, q);
  };
  EXPECT_EQ(final_of("dropped_silence_frames"), 1);
  EXPECT_EQ(final_of("dropped_queue_frames"), 0);
  EXPECT_EQ(final_of("queued_frames"), 0);  // drained
  // 80 frames offered (0.06 .. 7.96 s); one lost; the last one may still be in flight at 8 s.
  EXPECT_EQ(final_of("offered_frames"), 80);
  EXPECT_EQ(final_of("delivered_frames") + final_of("in_flight_frames"), 79);
  // Drain at the spare capacity, 1/46.67 ms - 1/100 ms = 11.43 frames/s: the 20 backlog frames
  // plus the 16 arrivals 4.06 .. 5.56 s go back to back from 4 s; the 36th starts at
  // 4 s + 35·T_tx = 5.633333345 s, before the next arrival (5.66 s), so the first step end with
  // an empty queue is 5.64 s.
  const long long drained_ns = query_int(
      db, "SELECT MIN(valid_ns) FROM samples WHERE topic='LinkStats' AND "
          "json_extract(json,'$.direction')='downlink' AND valid_ns > 4000000000 AND "
          "json_extract(json,'$.queued_frames') = 0");
  EXPECT_EQ(4 * kS + 35 * t_tx, 5'633'333'345);
  EXPECT_EQ(drained_ns, 5'640'000'000);
  // What the modem reports: silence at every step end in [2 s, 4 s), downlink only.
  EXPECT_EQ(silent_status_rows(db, "downlink"),
            200);
  EXPECT_EQ(query_int(db, "SELECT MIN(valid_ns) FROM samples WHERE topic='RadioStatus' AND "
                          "json_extract(json,'$.silence')"),
            2 * kS);
  EXPECT_EQ(silent_status_rows(db, "uplink"),
            0);
  EXPECT_EQ(expect_stats_add_up(db), 1600);
}

// Operator silence through `skyfed control` during a realtime run (real processes): downlink
// silenced from the step the command is taken until the "off" command; a malformed command is
// rejected (logged and counted) and changes nothing.
TEST(LinkFederate, CommandedSilenceThroughSkyfedControlInRealtime) {
  TempDir dir("linkfed-control");
  Scenario s;
  s.domain = 128;
  s.duration = "12s";
  s.pacing = "realtime";
  s.link = kBacklogLink;
  s.flows = "      - {vehicle: uav-1, direction: downlink, bytes: 100, period: 100ms}\n"
            "      - {vehicle: uav-1, direction: uplink, bytes: 20, period: 500ms}\n";
  const auto file = dir.file("rt.yaml", s.text());
  const std::string run = dir.path() + "/rt";
  const std::string db = run + "/run.sqlite";
  Process orch({bin("skyfed"), "run", file, "--out", run, "--quiet"}, dir.path() + "/log");
  ASSERT_TRUE(eventually([&] { return query_int(db, "SELECT COUNT(*) FROM steps") > 100; }, 60s))
      << read_text(dir.path() + "/log");
  const std::vector<std::string> target{"--domain", "128", "--target", "link"};
  auto control = [&](std::vector<std::string> args) {
    args.insert(args.begin(), "control");
    args.insert(args.end(), target.begin(), target.end());
    return run_skyfed(args, dir.path() + "/c.log", 30s);
  };
  EXPECT_EQ(control({"silence", "maybe"}), 0) << read_text(dir.path() + "/c.log");
  EXPECT_EQ(control({"silence", "on", "downlink"}), 0) << read_text(dir.path() + "/c.log");
  std::this_thread::sleep_for(1500ms);
  EXPECT_EQ(control({"silence", "off", "downlink"}), 0) << read_text(dir.path() + "/c.log");
  auto st = orch.wait(60s);
  ASSERT_TRUE(st.has_value());
  ASSERT_EQ(*st, 0) << read_text(dir.path() + "/log");
  auto sum = summary(run);
  EXPECT_EQ(sum["outcome"], "finished");
  EXPECT_EQ(sum["federates"]["link"]["stats"]["commands_applied"], 2);
  EXPECT_EQ(sum["federates"]["link"]["stats"]["commands_rejected"], 1);
  // Silence reported from the step end after "on" (t_on + 10 ms) to the step end at "off".
  const std::string silent =
      "FROM samples WHERE topic='RadioStatus' AND json_extract(json,'$.silence') AND "
      "json_extract(json,'$.direction')='downlink'";
  const long long first = query_int(db, "SELECT MIN(valid_ns) " + silent);
  const long long last = query_int(db, "SELECT MAX(valid_ns) " + silent);
  ASSERT_GT(first, 1 * kS);
  const long long t_on = first - 10 * kMs, t_off = last;
  EXPECT_GT(t_off - t_on, 500 * kMs);  // 1.5 s of wall time apart at realtime pacing
  EXPECT_EQ(query_int(db, "SELECT COUNT(*) " + silent), (t_off - t_on) / (10 * kMs));
  // Nothing on air inside: frames that ended before t_on arrive by t_on + 2 ms; the backlog
  // starts at t_off exactly.
  EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM samples WHERE topic='RadioFrame.downlink.rx' AND "
                          "valid_ns > " + std::to_string(t_on + 2 * kMs) +
                          " AND valid_ns < " + std::to_string(t_off)),
            0);
  EXPECT_EQ(query_int(db, "SELECT MIN(valid_ns) FROM samples WHERE topic='RadioFrame.downlink.rx' "
                          "AND valid_ns >= " + std::to_string(t_off)),
            t_off + tx_ns(100, 12, 19200) + 2 * kMs);
  EXPECT_EQ(silent_status_rows(db, "uplink"),
            0);
  expect_stats_add_up(db);
}

// Determinism (DESIGN.md "The time protocol"): the same saturating scenario with a silence
// window, twice with real processes and once in-process, gives the same digests and rows.
TEST(LinkFederate, RepeatedAndInProcessRunsAreIdentical) {
  TempDir dir("linkfed-determinism");
  Scenario s;
  s.domain = 129;
  s.duration = "3s";
  s.link = std::string(kSaturatingLink) + "  silence: [{from: 1s, for: 500ms, direction: both}]\n";
  s.flows = kSaturatingFlows;
  const std::string r1 = run_scenario(dir, s, "r1");
  const std::string r2 = run_scenario(dir, s, "r2");
  const std::string r3 = run_scenario(dir, s, "r3", {"--in-process"});
  auto s1 = summary(r1), s2 = summary(r2), s3 = summary(r3);
  EXPECT_EQ(s1["digest"], s2["digest"]);
  EXPECT_EQ(s1["digest"], s3["digest"]);
  for (const char* n : {"link", "radio_source", "radio_sink"}) {
    EXPECT_EQ(s1["federates"][n]["digest"], s2["federates"][n]["digest"]) << n;
    EXPECT_EQ(s1["federates"][n]["digest"], s3["federates"][n]["digest"]) << n;
  }
  const std::string rows =
      "SELECT topic, source, seq, step, valid_ns, key, json, cdr FROM samples ORDER BY id";
  auto rows1 = query(r1 + "/run.sqlite", rows);
  EXPECT_GT(rows1.size(), 1000u);
  EXPECT_EQ(rows1, query(r2 + "/run.sqlite", rows));
  EXPECT_EQ(rows1, query(r3 + "/run.sqlite", rows));
}

// Geometry from VehicleState (LNK-6): vehicle_stub flies east at 1000 m/s from the station;
// max_range_m 2000. The link uses the state valid at its step start t (position 1000·t m), so
// the range reported at the end of the step from 1 s is 1000 m, the link is down from the step
// at 2.01 s (reported at its end, 2.02 s), and the frame on air then (offered at 2.0 s) is lost
// no_line_of_sight; the 9 frames offered after it wait in the queue. Runs after the
// determinism test on the same domain (tests run serially).
TEST(LinkFederate, VehicleStateDrivesRangeAndLineOfSight) {
  TempDir dir("linkfed-los");
  Scenario s;
  s.domain = 129;
  s.duration = "3s";
  s.link = "  ground_station: {max_range_m: 2000}\n" + std::string(kBacklogLink);
  s.flows = "      - {vehicle: uav-1, direction: downlink, bytes: 100, period: 100ms}\n";
  std::string text = s.text();
  text.replace(text.find("  recorder:"), 0, "  vehicle_stub/uav-1: {period: 1}\n");
  text += "  vehicle_stub/uav-1: {start_position_ned_m: [0, 0, 0], velocity_ned_mps: [0, 1000, 0]}\n";
  const auto file = dir.file("los.yaml", text);
  const std::string run = dir.path() + "/los";
  ASSERT_EQ(run_skyfed({"run", file, "--out", run, "--quiet"}, dir.path() + "/log"), 0)
      << read_text(dir.path() + "/log");
  const std::string db = run + "/run.sqlite";
  const std::string down = "FROM samples WHERE json_extract(json,'$.direction')='downlink' AND ";
  EXPECT_EQ(query(db, "SELECT json_extract(json,'$.range_m') " + down +
                          "topic='LinkStats' AND valid_ns = 1010000000"),
            std::vector<std::string>{"1000.0"});
  EXPECT_EQ(query_int(db, "SELECT MIN(valid_ns) " + down +
                              "topic='RadioStatus' AND NOT json_extract(json,'$.link_up')"),
            2'020'000'000);
  EXPECT_EQ(query_int(db, "SELECT MAX(valid_ns) " + down +
                              "topic='RadioStatus' AND json_extract(json,'$.link_up')"),
            2'010'000'000);
  const std::string final_row = "topic='LinkStats' ORDER BY valid_ns DESC LIMIT 1";
  EXPECT_EQ(query_int(db, "SELECT json_extract(json,'$.dropped_los_frames') " + down + final_row), 1);
  EXPECT_EQ(query_int(db, "SELECT json_extract(json,'$.queued_frames') " + down + final_row), 9);
  EXPECT_EQ(query_int(db, "SELECT json_extract(json,'$.delivered_frames') " + down + final_row), 19);
  expect_stats_add_up(db);
}
