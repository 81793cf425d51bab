// Integration tests of the ground federate skyfed-ground (issue 8; docs/ground.md "The federate")
// with the real link federate and the stand-in onboard side telemetry_source: archive
// completeness against what the link delivered (also after SIGINT mid-run), garbage and
// truncated frames counted and ignored, a scripted command reaching guidance as an authenticated
// telecommand, bad `ground:` input rejected with its position. DDS domains 165-169.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "../harness.h"

using namespace skyfed::testing;
using namespace std::chrono_literals;

namespace {

constexpr long long kMs = 1'000'000;

const std::string kPlan =
    "mission:\n"
    "  home: {north_m: 0, east_m: 0, ground_altitude_m: 0, return_altitude_m: 10}\n"
    "  takeoff: {altitude_m: 10, at: 0s}\n"
    "  speed_mps: 5\n"
    "  acceptance_radius_m: 3\n"
    "  turn: fly_over\n"
    "  waypoints:\n"
    "    - {north_m: 200, east_m: 0}\n"
    "  finish: hold\n";

struct Scenario {
  int domain = 165;
  std::string duration = "20s";
  std::string loss = "{model: none}";
  std::string ground = "  archive_batch_packets: 50\n";  // the ground: section body
  std::string source;                                    // telemetry_source settings body
  bool guidance = false;

  std::string text() const {
    const std::string src = SKYFED_SOURCE_DIR;
    std::string t =
        "name: gndfed\n"
        "seed: 3\n"
        "federation:\n"
        "  domain: " +
        std::to_string(domain) +
        "\n"
        "  step: 10ms\n"
        "  duration: " +
        duration +
        "\n"
        "  pacing: afap\n"
        "  join_timeout: 30s\n"
        "federates:\n"
        "  link: {period: 1}\n"
        "  telemetry_source/sprite-1: {period: 1}\n"
        "  ground: {period: 1}\n"
        "  recorder: {period: 1}\n";
    if (guidance)
      t += "  guidance/sprite-1: {period: 1}\n  guidance_point_mass/sprite-1: {period: 1}\n";
    t += "vehicles:\n"
         "  sprite-1: {initial: {position_ned_m: [0, 0, -10]}}\n"
         "telemetry:\n"
         "  dictionary: " +
         src +
         "/deploy/telemetry/sprite.yaml\n"
         "  key_file: " +
         src +
         "/deploy/keys/demo.key\n"
         "link:\n"
         "  downlink: {rate_bps: 19200, overhead_bytes: 12, latency: 2ms, loss: " +
         loss +
         "}\n"
         "  uplink: {rate_bps: 2400, overhead_bytes: 12, latency: 2ms}\n"
         "ground:\n" +
         ground;
    if (guidance) t += "guidance:\n  plan: plan.yaml\n  lost_link: {enabled: false}\n";
    if (!source.empty()) t += "testing:\n  telemetry_source/sprite-1:\n" + source;
    return t;
  }
};

struct GroundRun {
  std::string dir, log;
  int status = -1;
  std::string db() const { return dir + "/run.sqlite"; }
  std::string archive() const { return dir + "/ground.sqlite"; }
  nlohmann::json ground() const { return summary(dir)["federates"]["ground"]["stats"]; }
};

GroundRun run_scenario(const TempDir& tmp, const std::string& tag, const Scenario& s,
                       bool in_process) {
  tmp.file("plan.yaml", kPlan);
  const auto file = tmp.file(tag + ".yaml", s.text());
  GroundRun r{tmp.path() + "/" + tag, tmp.path() + "/" + tag + ".log"};
  std::vector<std::string> args{"run", file, "--out", r.dir, "--quiet"};
  if (in_process) args.push_back("--in-process");
  r.status = run_skyfed(args, r.log);
  return r;
}

// Frame ids of the stand-in: APID << 32 | index of the packet in its stream.
std::map<long long, std::set<long long>> frames_by_apid(const std::string& db,
                                                        const std::string& topic) {
  std::map<long long, std::set<long long>> out;
  for (const auto& row :
       query(db, "SELECT json_extract(json, '$.frame_id') FROM samples WHERE topic='" + topic +
                     "' AND key='sprite-1'")) {
    const long long id = std::stoll(row);
    out[id >> 32].insert(id & 0xffffffffLL);
  }
  return out;
}

std::map<long long, std::set<long long>> archived_by_apid(const std::string& archive) {
  std::map<long long, std::set<long long>> out;
  for (const auto& row : query(archive, "SELECT apid, seq FROM packets")) {
    const auto bar = row.find('|');
    out[std::stoll(row.substr(0, bar))].insert(std::stoll(row.substr(bar + 1)));
  }
  return out;
}

long long final_downlink_delivered(const std::string& db) {
  return query_int(db,
                   "SELECT json_extract(json, '$.delivered_frames') FROM samples WHERE "
                   "topic='LinkStats' AND json_extract(json, '$.direction')='downlink' "
                   "ORDER BY valid_ns DESC LIMIT 1");
}

// Every packet the link delivered is archived once, and every sequence count between an APID's
// first and last delivered packet is archived or reported missing - exactly the frames the link
// dropped (3 % independent loss, seed 3).
TEST(GroundFederate, ArchiveHoldsEveryDeliveredPacketAndEverySequenceIsAccountedFor) {
  TempDir tmp("gndfed-complete");
  Scenario s;
  s.domain = 165;
  s.loss = "{model: independent, probability: 0.03}";
  const GroundRun r = run_scenario(tmp, "complete", s, false);
  ASSERT_EQ(r.status, 0) << read_text(r.log);
  const auto tx = frames_by_apid(r.db(), "RadioFrame.downlink.tx");
  const auto rx = frames_by_apid(r.db(), "RadioFrame.downlink.rx");
  const auto archived = archived_by_apid(r.archive());
  const auto g = r.ground();
  ASSERT_EQ(tx.size(), 5u);  // the five SPRITE packets
  long long rx_total = 0, lost_total = 0;
  for (const auto& [apid, sent] : tx) {
    const auto& got = rx.at(apid);
    rx_total += static_cast<long long>(got.size());
    // The archive holds exactly the delivered packets (14-bit sequence count = stream index in runs
    // this short).
    EXPECT_EQ(archived.at(apid), got) << "apid " << apid;
    long long lost_inside = 0;
    for (long long n = *got.begin(); n <= *got.rbegin(); ++n) lost_inside += got.count(n) == 0;
    lost_total += lost_inside;
    for (const auto& el : g["packets"].items()) {
      const nlohmann::json& st = el.value();
      const std::string name = el.key();
      if (st["apid"] != apid) continue;
      EXPECT_EQ(st["archived"], static_cast<long long>(got.size())) << name;
      EXPECT_EQ(st["missing"], lost_inside) << name;
      EXPECT_EQ(st["received_realtime"].get<long long>() + st["missing"].get<long long>(),
                *got.rbegin() - *got.begin() + 1)
          << name;
    }
  }
  EXPECT_GE(lost_total, 5);  // the loss model did drop frames inside the streams (11 with seed 3)
  EXPECT_EQ(final_downlink_delivered(r.db()), rx_total);
  EXPECT_EQ(g["packets_archived"], rx_total);
  EXPECT_EQ(g["packets_received"], rx_total);
  EXPECT_EQ(g["frames"], rx_total);
  EXPECT_EQ(query(r.archive(), "PRAGMA integrity_check").at(0), "ok");
}

// SIGINT to `skyfed run` mid-run: the ground commits and closes its archive in finish(); what
// was ingested is all there.
TEST(GroundFederate, SigintMidRunLosesNothingOfTheArchive) {
  TempDir tmp("gndfed-sigint");
  Scenario s;
  s.domain = 166;
  s.duration = "3600s";
  s.ground = "  archive_batch_packets: 1000\n  archive_batch_time: 60s\n";
  const auto file = tmp.file("sigint.yaml", s.text());
  const std::string dir = tmp.path() + "/sigint", log = tmp.path() + "/sigint.log";
  Process p({bin("skyfed"), "run", file, "--out", dir, "--quiet"}, log);
  // The first batch commits after 1000 packets (about 50 s of simulated time).
  ASSERT_TRUE(eventually(
      [&] { return query_int(dir + "/ground.sqlite", "SELECT COUNT(*) FROM packets") > 0; }, 120s))
      << read_text(log);
  std::this_thread::sleep_for(500ms);
  p.signal(SIGINT);
  ASSERT_TRUE(p.wait(60s).has_value()) << read_text(log);
  const GroundRun r{dir, log};
  const auto g = r.ground();
  const long long archived = query_int(r.archive(), "SELECT COUNT(*) FROM packets");
  EXPECT_EQ(g["packets_archived"], archived);
  EXPECT_EQ(g["packets_received"], archived);  // nothing ingested is missing from the file
  EXPECT_GT(archived, 1000);
  // No loss configured: every APID's counts are contiguous from 0.
  for (const auto& [apid, seqs] : archived_by_apid(r.archive())) {
    EXPECT_EQ(*seqs.begin(), 0) << apid;
    EXPECT_EQ(*seqs.rbegin() + 1, static_cast<long long>(seqs.size())) << apid;
  }
  EXPECT_EQ(query(r.archive(), "PRAGMA integrity_check").at(0), "ok");
}

// Two garbage frames (version bits 111) and two truncated packets among the telemetry: counted
// by reason, archived as bad frames, and the packet streams have no gap.
TEST(GroundFederate, GarbageAndTruncatedFramesAreCountedAndIgnored) {
  TempDir tmp("gndfed-garbage");
  Scenario s;
  s.domain = 167;
  s.duration = "10s";
  s.source =
      "    inject:\n"
      "      - {at: 1005ms, kind: garbage, bytes: 40}\n"
      "      - {at: 2005ms, kind: truncated, packet: nav}\n"
      "      - {at: 3005ms, kind: garbage, bytes: 300}\n"
      "      - {at: 4005ms, kind: truncated, packet: onboard}\n";
  const GroundRun r = run_scenario(tmp, "garbage", s, true);
  ASSERT_EQ(r.status, 0) << read_text(r.log);
  const auto g = r.ground();
  EXPECT_EQ(g["rejected"]["bad_version"], 2) << g;
  EXPECT_EQ(g["rejected"]["bad_length"], 2) << g;
  EXPECT_EQ(g["rejected"].size(), 2u) << g;
  EXPECT_EQ(g["bad_frames_archived"], 4);
  const auto rx = frames_by_apid(r.db(), "RadioFrame.downlink.rx");
  EXPECT_EQ(rx.at(0xFFFF).size(), 4u);  // the injected frames were delivered
  long long packets = 0;
  for (const auto& [apid, got] : rx)
    if (apid != 0xFFFF) packets += static_cast<long long>(got.size());
  EXPECT_EQ(g["packets_archived"], packets);
  EXPECT_EQ(g["frames"], packets + 4);
  for (const auto& el : g["packets"].items()) {
    EXPECT_EQ(el.value()["gaps"], 0) << el.key();
    EXPECT_EQ(el.value()["missing"], 0) << el.key();
  }
  EXPECT_GE(g["events"]["bad_frame"].get<long long>(), 2);  // one per distinct reason sentence
  EXPECT_LE(g["events"]["bad_frame"].get<long long>(), 4);
}

// A scripted hold_here at 20 s is signed by the ground, carried by the link's uplink and accepted
// by guidance (which authenticates it), and the stand-in's echo of its counter makes the ground
// mark it accepted. Uplink timing (docs/link.md): submitted in the step at 20.00 s, written valid
// at 20.01 s, 28 + 12 octets at 2400 bit/s = 133.33 ms + 2 ms latency -> delivered 20.145 s, read
// by guidance at 20.15 s, whose status valid at 20.16 s is the first to say hold.
TEST(GroundFederate, ScriptedCommandReachesGuidanceAuthenticated) {
  TempDir tmp("gndfed-command");
  Scenario s;
  s.domain = 168;
  s.duration = "25s";
  s.guidance = true;
  s.ground = "  heartbeat_period: 1s\n  commands:\n    - {at: 20s, command: hold_here, args: {}}\n";
  const GroundRun r = run_scenario(tmp, "command", s, true);
  ASSERT_EQ(r.status, 0) << read_text(r.log);
  std::map<long long, std::string> mode;
  for (const auto& row : query(r.db(),
                               "SELECT valid_ns, json_extract(json, '$.mode_name') FROM "
                               "samples WHERE topic='GuidanceStatus' ORDER BY valid_ns")) {
    const auto bar = row.find('|');
    mode[std::stoll(row.substr(0, bar))] = row.substr(bar + 1);
  }
  EXPECT_NE(mode.at(20'150 * kMs), "hold");
  EXPECT_EQ(mode.at(20'160 * kMs), "hold");
  EXPECT_EQ(mode.at(25'000 * kMs), "hold");
  const auto gs = summary(r.dir)["federates"]["guidance/sprite-1"]["stats"];
  const auto g = r.ground();
  const long long uplink_rx =
      query_int(r.db(), "SELECT COUNT(*) FROM samples WHERE topic='RadioFrame.uplink.rx'");
  EXPECT_EQ(gs["rejected"], 0) << gs;
  EXPECT_EQ(gs["accepted"], uplink_rx);  // every delivered telecommand verified
  EXPECT_EQ(g["uplink_frames"], g["commands"]["heartbeats_sent"].get<long long>() + 1);
  EXPECT_EQ(g["commands"]["scripted"], 1);
  EXPECT_EQ(g["commands"]["commands_sent"], 1);
  EXPECT_EQ(g["commands"]["commands_accepted"], 1) << g;
  const auto history = query(r.archive(),
                             "SELECT state FROM commands WHERE name='hold_here' "
                             "ORDER BY rowid");
  EXPECT_EQ(history, (std::vector<std::string>{"queued", "sent", "accepted"}));
}

// Bad `ground:` input: `skyfed validate` exits 2 naming file:line:col, key and expectation.
TEST(GroundFederate, BadGroundSectionIsRejectedWithItsPosition) {
  TempDir tmp("gndfed-bad");
  Scenario s;
  s.ground = "  commands:\n    - {at: 3s, command: hold_there}\n";
  const auto bad_command = tmp.file("badcmd.yaml", s.text());
  EXPECT_EQ(run_skyfed({"validate", bad_command}, tmp.path() + "/cmd.log", 60s), 2);
  const std::string cmd_log = read_text(tmp.path() + "/cmd.log");
  EXPECT_NE(cmd_log.find("badcmd.yaml:"), std::string::npos) << cmd_log;
  EXPECT_NE(cmd_log.find("ground.commands[0].command: expected a command the dictionary accepts "
                         "(unknown command 'hold_there'"),
            std::string::npos)
      << cmd_log;
  s.ground = "  los_timout: 2s\n";
  const auto bad_key = tmp.file("badkey.yaml", s.text());
  EXPECT_EQ(run_skyfed({"validate", bad_key}, tmp.path() + "/key.log", 60s), 2);
  const std::string key_log = read_text(tmp.path() + "/key.log");
  EXPECT_NE(key_log.find("badkey.yaml:"), std::string::npos) << key_log;
  EXPECT_NE(key_log.find("ground.los_timout"), std::string::npos) << key_log;
  s.ground = "  commands:\n    - {at: 3s, command: set_speed, args: {speed_mps: 40}}\n";
  const auto bad_arg = tmp.file("badarg.yaml", s.text());
  EXPECT_EQ(run_skyfed({"validate", bad_arg}, tmp.path() + "/arg.log", 60s), 2);
  const std::string arg_log = read_text(tmp.path() + "/arg.log");
  EXPECT_NE(arg_log.find("out of range"), std::string::npos) << arg_log;
}

}  // namespace
