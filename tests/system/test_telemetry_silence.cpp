// System test of telemetry through a radio silence (issue 6 "What must be shown"; docs/telemetry.md
// "Onboard side"): SPRITE hovering (vehicle/sprite-1 with the SPRITE dictionary), environment,
// link (9600 bit/s downlink, a 30 s scheduled silence) and recorder. From the recorded
// RadioFrame.downlink.tx/.rx: nothing delivered inside the window, the stored packets arrive
// afterwards marked stored, every packet generated onboard arrives exactly once, LinkStats add up.
// Run once with real processes and once --in-process (same digests). DDS domains 160-164.
#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "harness.h"
#include "linkPubSubTypes.h"
#include "telemetry/dictionary.h"
#include "telemetry/packet.h"

using namespace skyfed::testing;
using namespace std::chrono_literals;
namespace tlm = skyfed::telemetry;

namespace {

constexpr long long kMs = 1'000'000;
constexpr long long kS = 1'000'000'000;
constexpr long long kStepNs = 10 * kMs;
// Silence [10.48 s, 40.48 s): 10.48 s falls between frames (the 10.4 s nav+air frame of 84 octets
// ends at 10.4 s + 96·8/9600 s = 10.47 s), so no frame is on air when it begins and none is lost.
constexpr long long kSilenceFromNs = 10'480 * kMs;
constexpr long long kSilenceUntilNs = 40'480 * kMs;
constexpr long long kDurationNs = 120 * kS;
constexpr double kRateBps = 9600;
constexpr double kShare = 0.3;

std::string src(const std::string& rel) { return std::string(SKYFED_SOURCE_DIR) + "/" + rel; }

std::string scenario(int domain) {
  return "name: telemetry-silence\n"
         "seed: 7\n"
         "federation:\n"
         "  domain: " +
         std::to_string(domain) +
         "\n"
         "  step: 10ms\n"
         "  duration: 120s\n"
         "  pacing: afap\n"
         "  join_timeout: 60s\n"
         "federates:\n"
         "  vehicle/sprite-1: {period: 1}\n"
         "  environment: {period: 1}\n"
         "  link: {period: 1}\n"
         "  recorder: {period: 1}\n"
         "vehicles:\n"
         "  sprite-1:\n"
         "    model: " +
         src("deploy/vehicles/sprite.yaml") +
         "\n"
         "    initial: {position_ned_m: [0, 0, -10]}\n"
         "environment:\n"
         "  atmosphere: {model: isa1976}\n"
         "link:\n"
         "  downlink: {rate_bps: 9600, overhead_bytes: 12, latency: 2ms, queue_bytes: 32768}\n"
         "  uplink: {rate_bps: 2400, overhead_bytes: 12, latency: 2ms}\n"
         "  silence: [{from: 10480ms, for: 30s, direction: downlink}]\n"
         "telemetry:\n"
         "  dictionary: " +
         src("deploy/telemetry/sprite.yaml") +
         "\n"
         "  key_file: " +
         src("deploy/keys/demo.key") +
         "\n"
         "  onboard: {downlink_rate_bps: 9600, playback_share: 0.3, store_capacity_bytes: 65536}\n";
}

struct Frame {
  long long valid_ns = 0;
  skyfed::msg::RadioFrame f;
};

// RadioFrame rows of `topic`, deserialized from the recorded CDR, in valid-time order.
std::vector<Frame> frames(const std::string& db, const std::string& topic) {
  std::vector<Frame> out;
  for (const std::string& r : query(db, "SELECT valid_ns, hex(cdr) FROM samples WHERE topic='" +
                                            topic + "' ORDER BY valid_ns, seq")) {
    const auto bar = r.find('|');
    const std::string hex = r.substr(bar + 1);
    eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(hex.size() / 2));
    for (std::size_t i = 0; i < hex.size() / 2; ++i)
      payload.data[i] = static_cast<unsigned char>(std::stoi(hex.substr(2 * i, 2), nullptr, 16));
    payload.length = static_cast<uint32_t>(hex.size() / 2);
    skyfed::msg::RadioFramePubSubType type;
    Frame fr;
    fr.valid_ns = std::stoll(r.substr(0, bar));
    EXPECT_TRUE(type.deserialize(&payload, &fr.f));
    out.push_back(std::move(fr));
  }
  return out;
}

struct Decoded {
  std::uint16_t apid;
  std::uint16_t count;
  long long onboard_ns;
  bool stored;
  unsigned long long frame_id;
  long long at_ns;  // tx: offered; rx: delivery
};

std::vector<Decoded> packets(const tlm::Dictionary& dict, const std::vector<Frame>& fs) {
  std::vector<Decoded> out;
  for (const Frame& fr : fs) {
    const auto split = tlm::split_packets(fr.f.payload());
    EXPECT_TRUE(split.ok()) << split.detail;
    for (auto p : split.packets) {
      auto d = tlm::decode_telemetry(dict, p);
      EXPECT_TRUE(d.ok()) << d.detail;
      if (!d.ok()) continue;
      EXPECT_EQ(d.value->stored, fr.f.stored()) << "frame " << fr.f.frame_id();
      out.push_back({d.value->apid, d.value->sequence_count, d.value->onboard_time_ns,
                     d.value->stored, fr.f.frame_id(), fr.valid_ns});
    }
  }
  return out;
}

class TelemetrySilence : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("tmsilence");
    const std::string file = dir_->file("s.yaml", scenario(160));
    const std::string log = dir_->path() + "/run.log";
    Process p({bin("skyfed"), "run", file, "--out", dir_->path() + "/run", "--quiet"}, log);
    rc_ = p.wait(240s).value_or(-1);
    const std::string log2 = dir_->path() + "/inproc.log";
    Process q(
        {bin("skyfed"), "run", file, "--out", dir_->path() + "/inproc", "--in-process", "--quiet"},
        log2);
    rc_inproc_ = q.wait(240s).value_or(-1);
    if (rc_ != 0) std::cerr << read_text(log);
    if (rc_inproc_ != 0) std::cerr << read_text(log2);
  }
  static void TearDownTestSuite() { delete dir_; }
  void SetUp() override {
    ASSERT_EQ(rc_, 0);
    db_ = dir_->path() + "/run/run.sqlite";
  }
  static tlm::Dictionary dict() {
    return tlm::Dictionary::load_file(src("deploy/telemetry/sprite.yaml"));
  }
  static nlohmann::json onboard_stats() {
    return summary(dir_->path() + "/run")["federates"]["vehicle/sprite-1"]["stats"]["onboard"];
  }

  static TempDir* dir_;
  static int rc_, rc_inproc_;
  std::string db_;
};
TempDir* TelemetrySilence::dir_ = nullptr;
int TelemetrySilence::rc_ = -1;
int TelemetrySilence::rc_inproc_ = -1;

}  // namespace

TEST_F(TelemetrySilence, NothingIsDeliveredInsideTheSilenceWindow) {
  const auto rx = frames(db_, "RadioFrame.downlink.rx");
  ASSERT_GT(rx.size(), 500u);
  long long inside = 0, last_before = 0, first_after = 0;
  for (const Frame& f : rx) {
    EXPECT_EQ(f.f.delivery_ns(), f.valid_ns);
    if (f.valid_ns >= kSilenceFromNs && f.valid_ns < kSilenceUntilNs) ++inside;
    if (f.valid_ns < kSilenceFromNs) last_before = f.valid_ns;
    if (f.valid_ns >= kSilenceUntilNs && first_after == 0) first_after = f.valid_ns;
  }
  EXPECT_EQ(inside, 0);
  EXPECT_LT(last_before, kSilenceFromNs);
  // The vehicle hears "silence over" in the status valid at 40.48 s; its 40.5 s frame is first.
  EXPECT_GE(first_after, kSilenceUntilNs);
  EXPECT_LT(first_after, kSilenceUntilNs + 200 * kMs);
  // Nothing was handed to the radio while the vehicle knew about the silence.
  for (const Frame& f : frames(db_, "RadioFrame.downlink.tx"))
    EXPECT_FALSE(f.valid_ns > kSilenceFromNs + kStepNs && f.valid_ns <= kSilenceUntilNs)
        << "frame " << f.f.frame_id() << " offered at " << f.valid_ns;
}

TEST_F(TelemetrySilence, PacketsSampledInTheWindowArriveAfterItMarkedStored) {
  const auto rx = packets(dict(), frames(db_, "RadioFrame.downlink.rx"));
  long long stored = 0;
  for (const Decoded& p : rx) {
    const bool in_window =
        p.onboard_ns > kSilenceFromNs + kStepNs && p.onboard_ns <= kSilenceUntilNs;
    EXPECT_EQ(p.stored, in_window)
        << "apid " << p.apid << " count " << p.count << " at " << p.onboard_ns;
    if (p.stored) {
      ++stored;
      EXPECT_GE(p.at_ns, kSilenceUntilNs);
    }
  }
  // 30 s of the SPRITE dictionary: 300 nav + 150 air + 60 fcs + 60 guidance + 30 onboard.
  EXPECT_EQ(stored, 600);
  const auto s = onboard_stats();
  long long stored_onboard = 0, played = 0, dropped = 0;
  for (const auto& [apid, n] : s["apids"].items()) {
    stored_onboard += n["stored"].get<long long>();
    played += n["played_back"].get<long long>();
    dropped += n["dropped_store"].get<long long>();
  }
  EXPECT_EQ(stored_onboard, 600);
  EXPECT_EQ(played, 600);
  EXPECT_EQ(dropped, 0);
  EXPECT_EQ(s["store_packets"], 0);
}

TEST_F(TelemetrySilence, PlaybackKeepsToItsShareOfTheLink) {
  // Stored octets offered by instant t ≤ share · rate / 8 · (t − t_ready), t_ready = 40.49 s
  // (first vehicle instant that knows the radio is ready); and it never falls behind that
  // budget by more than one packet while the store is not empty (the radio queue had room).
  const long long t_ready = kSilenceUntilNs + kStepNs;
  const double bytes_per_s = kShare * kRateBps / 8.0;  // 360 octets/s
  long long cumulative = 0;
  long long last_at = 0;
  for (const Frame& f : frames(db_, "RadioFrame.downlink.tx")) {
    if (!f.f.stored()) continue;
    cumulative += static_cast<long long>(f.f.payload().size());
    const double budget = bytes_per_s * static_cast<double>(f.valid_ns - t_ready) / 1e9;
    EXPECT_LE(cumulative, budget + 1e-6) << "at " << f.valid_ns;
    EXPECT_GT(cumulative + 43, budget) << "at " << f.valid_ns;  // 43 B: largest packet
    last_at = f.valid_ns;
  }
  const long long played_bytes = onboard_stats()["bytes_played_back"].get<long long>();
  EXPECT_EQ(cumulative, played_bytes);
  // The playback ends at the first step end at which its budget covers the stored octets:
  // t_ready + bytes / 360 B/s, rounded up to the 10 ms grid.
  const double end_s = static_cast<double>(last_at - t_ready) / 1e9;
  EXPECT_GE(end_s + 1e-9, played_bytes / bytes_per_s);
  EXPECT_LT(end_s, played_bytes / bytes_per_s + 0.010);
}

TEST_F(TelemetrySilence, EveryGeneratedPacketIsReceivedExactlyOnce) {
  const auto d = dict();
  const auto tx_frames = frames(db_, "RadioFrame.downlink.tx");
  const auto rx_frames = frames(db_, "RadioFrame.downlink.rx");
  const auto tx = packets(d, tx_frames);
  const auto rx = packets(d, rx_frames);
  const auto s = onboard_stats();
  // Onboard: each APID's packets 0 .. generated-1 were offered once (live or played back).
  std::map<std::uint16_t, std::set<std::uint16_t>> offered, received;
  for (const Decoded& p : tx) EXPECT_TRUE(offered[p.apid].insert(p.count).second);
  for (const Decoded& p : rx)
    EXPECT_TRUE(received[p.apid].insert(p.count).second)
        << "apid " << p.apid << " count " << p.count << " received twice";
  long long generated_total = 0;
  for (const tlm::PacketSpec& spec : d.packets()) {
    char name[8];
    std::snprintf(name, sizeof name, "0x%03X", spec.apid);
    const long long generated = s["apids"][name]["generated"].get<long long>();
    generated_total += generated;
    // 120 s on the period grid: nav 1200, air 600, fcs 240, guidance 240, onboard 120.
    EXPECT_EQ(generated, kDurationNs / spec.period_ns) << spec.name;
    EXPECT_EQ(static_cast<long long>(offered[spec.apid].size()), generated) << spec.name;
    if (!offered[spec.apid].empty()) {
      EXPECT_EQ(*offered[spec.apid].begin(), 0);
      EXPECT_EQ(*offered[spec.apid].rbegin(), generated - 1);
    }
  }
  // The link: every rx frame was offered; the frames not delivered are exactly those still
  // queued or in flight at the end (nothing dropped: the queue and the store were large enough).
  std::set<unsigned long long> tx_ids, rx_ids;
  for (const Frame& f : tx_frames) tx_ids.insert(f.f.frame_id());
  for (const Frame& f : rx_frames) {
    EXPECT_TRUE(tx_ids.count(f.f.frame_id()));
    EXPECT_TRUE(rx_ids.insert(f.f.frame_id()).second);
  }
  const auto last = query(db_,
                          "SELECT json FROM samples WHERE topic='LinkStats' AND "
                          "json_extract(json,'$.direction')='downlink' ORDER BY valid_ns DESC "
                          "LIMIT 1");
  ASSERT_EQ(last.size(), 1u);
  const auto ls = nlohmann::json::parse(last[0]);
  EXPECT_EQ(ls["dropped_queue_frames"], 0);
  EXPECT_EQ(ls["dropped_silence_frames"], 0);
  EXPECT_EQ(ls["dropped_loss_frames"], 0);
  EXPECT_EQ(ls["dropped_los_frames"], 0);
  const long long undelivered = static_cast<long long>(tx_ids.size() - rx_ids.size());
  // The recorder's last LinkStats (valid at the end) counts the tx frames offered up to the
  // link's last step; frames offered in the last step are not yet in it.
  const long long offered_after_stats =
      static_cast<long long>(tx_ids.size()) - ls["offered_frames"].get<long long>();
  EXPECT_GE(offered_after_stats, 0);
  EXPECT_EQ(undelivered, ls["queued_frames"].get<long long>() +
                             ls["in_flight_frames"].get<long long>() + offered_after_stats);
  long long missing = 0;
  for (const auto& [apid, counts] : offered)
    for (std::uint16_t c : counts)
      if (!received[apid].count(c)) ++missing;
  // Packets not received are only those in frames the link still holds at the end.
  long long held_packets = 0;
  for (const Frame& f : tx_frames)
    if (!rx_ids.count(f.f.frame_id()))
      held_packets += tlm::split_packets(f.f.payload()).packets.size();
  EXPECT_EQ(missing, held_packets);
  EXPECT_EQ(static_cast<long long>(rx.size()) + held_packets, generated_total);
  // The playback ends near 98.7 s and the radio's backlog of stored frames drains by about
  // 113 s: at 120 s only live frames of the last 200 ms are still on their way (the 120 s frame
  // with all five packets is offered at the end and never read by the link).
  for (const Frame& f : tx_frames) {
    if (!rx_ids.count(f.f.frame_id())) {
      EXPECT_FALSE(f.f.stored()) << "frame " << f.f.frame_id();
      EXPECT_GT(f.valid_ns, kDurationNs - 200 * kMs) << "frame " << f.f.frame_id();
    }
  }
  std::cout << "[ info ] " << generated_total << " packets generated, " << rx.size()
            << " received, " << held_packets << " in " << undelivered
            << " frames still held by the link at the end\n";
}

TEST_F(TelemetrySilence, LinkStatsAddUpAtEveryRecordedStep) {
  const long long bad = query_int(
      db_,
      "SELECT COUNT(*) FROM samples WHERE topic='LinkStats' AND ("
      "json_extract(json,'$.offered_frames') != json_extract(json,'$.delivered_frames') + "
      "json_extract(json,'$.dropped_queue_frames') + json_extract(json,'$.dropped_loss_frames') + "
      "json_extract(json,'$.dropped_silence_frames') + json_extract(json,'$.dropped_los_frames') + "
      "json_extract(json,'$.queued_frames') + json_extract(json,'$.in_flight_frames') OR "
      "json_extract(json,'$.offered_bytes') != json_extract(json,'$.delivered_bytes') + "
      "json_extract(json,'$.dropped_bytes') + json_extract(json,'$.queued_bytes') + "
      "json_extract(json,'$.in_flight_bytes'))");
  EXPECT_EQ(bad, 0);
  EXPECT_EQ(query_int(db_, "SELECT COUNT(*) FROM samples WHERE topic='LinkStats'"),
            2 * kDurationNs / kStepNs);
  // The modem told the vehicle about the silence for exactly the window, 3000 steps.
  EXPECT_EQ(query_int(db_,
                      "SELECT COUNT(*) FROM samples WHERE topic='RadioStatus' AND "
                      "json_extract(json,'$.silence') AND "
                      "json_extract(json,'$.direction')='downlink'"),
            (kSilenceUntilNs - kSilenceFromNs) / kStepNs);
}

TEST_F(TelemetrySilence, InProcessRunHasTheSameDigests) {
  ASSERT_EQ(rc_inproc_, 0);
  const auto a = summary(dir_->path() + "/run");
  const auto b = summary(dir_->path() + "/inproc");
  EXPECT_EQ(a["digest"], b["digest"]);
  for (const char* f : {"vehicle/sprite-1", "link", "environment"})
    EXPECT_EQ(a["federates"][f]["digest"], b["federates"][f]["digest"]) << f;
  EXPECT_EQ(a["federates"]["vehicle/sprite-1"]["stats"]["onboard"],
            b["federates"]["vehicle/sprite-1"]["stats"]["onboard"]);
}

// Vehicle telecommands through the federate (uplink rx frames from guidance_uplink_stub, the
// scenario's demo key): nav stopped at 1 s, a clear_store, a tampered command and one for
// guidance. In-process, 4 s, DDS domain 161 (not used in-process, kept distinct).
TEST(TelemetryCommands, UplinkCommandsReachTheOnboardSideAndAreEchoed) {
  TempDir dir("tmcmd");
  const std::string text =
      "name: telemetry-commands\n"
      "seed: 7\n"
      "federation: {domain: 161, step: 10ms, duration: 4s, pacing: afap, join_timeout: 60s}\n"
      "federates:\n"
      "  vehicle/sprite-1: {period: 1}\n"
      "  guidance_uplink_stub/sprite-1: {period: 1}\n"
      "  recorder: {period: 1}\n"
      "vehicles:\n"
      "  sprite-1: {model: " +
      src("deploy/vehicles/sprite.yaml") +
      "}\n"
      "telemetry:\n"
      "  dictionary: " +
      src("deploy/telemetry/sprite.yaml") +
      "\n"
      "  key_file: " +
      src("deploy/keys/demo.key") +
      "\n"
      "  onboard: {downlink_rate_bps: 9600}\n"
      "testing:\n"
      "  guidance_uplink_stub/sprite-1:\n"
      "    commands:\n"
      "      - {at: 1s, command: set_telemetry_rate, args: [16, 0]}\n"  // counter 1
      "      - {at: 2s, command: clear_store}\n"                        // counter 2
      "      - {at: 2500ms, command: set_telemetry_rate, args: [17, 0], tamper: true}\n"  // 3
      "      - {at: 3s, command: set_speed, args: [4]}\n";  // counter 4: guidance's
  const std::string file = dir.file("c.yaml", text);
  Process p({bin("skyfed"), "run", file, "--out", dir.path() + "/run", "--in-process", "--quiet"},
            dir.path() + "/log");
  ASSERT_EQ(p.wait(120s).value_or(-1), 0) << read_text(dir.path() + "/log");
  const auto o = summary(dir.path() + "/run")["federates"]["vehicle/sprite-1"]["stats"]["onboard"];
  EXPECT_EQ(o["uplink_frames"], 4);
  EXPECT_EQ(o["commands_accepted"], 2);
  EXPECT_EQ(o["commands_rejected"], 1);
  EXPECT_EQ(o["rejections"]["bad_hmac"], 1);
  EXPECT_EQ(o["other_consumer_packets"], 1);
  // The stop arrives valid at 1 s and is executed at the step starting at 1 s: nav 0.1 .. 1.0 s.
  EXPECT_EQ(o["apids"]["0x010"]["generated"], 10);
  EXPECT_EQ(o["apids"]["0x011"]["generated"], 20);  // the tampered stop was not executed
  // The onboard packets at 3 s and 4 s echo clear_store (0x102) with counter 2.
  const auto d = tlm::Dictionary::load_file(src("deploy/telemetry/sprite.yaml"));
  std::vector<Decoded> echo;
  for (const Decoded& x :
       packets(d, frames(dir.path() + "/run/run.sqlite", "RadioFrame.downlink.tx")))
    if (x.apid == 0x030) echo.push_back(x);
  ASSERT_EQ(echo.size(), 4u);
  const auto frame_rows = frames(dir.path() + "/run/run.sqlite", "RadioFrame.downlink.tx");
  for (const Frame& f : frame_rows) {
    for (auto pk : tlm::split_packets(f.f.payload()).packets) {
      auto t = tlm::decode_telemetry(d, pk);
      if (!t.ok() || t.value->apid != 0x030) continue;
      const double at_s = static_cast<double>(t.value->onboard_time_ns) / 1e9;
      const bool after = at_s > 2.5;
      EXPECT_EQ(*t.value->value("tm/last_command_counter"), after ? 2 : (at_s > 1.5 ? 1 : 0))
          << at_s;
      EXPECT_EQ(*t.value->value("tm/last_command_opcode"), after ? 0x102 : (at_s > 1.5 ? 0x100 : 0))
          << at_s;
    }
  }
}
