// Unit tests of the onboard telemetry side skyfed_onboard (issue 6 item 3; docs/telemetry.md
// "Onboard side"): exact period grid and sequence counts, priorities, store during silence and
// playback at the configured share (exact byte counts), drop-oldest store overflow, the radio
// queue check, vehicle telecommands with their rejections, and the command echo.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "vehicle/telemetry/onboard.h"

using namespace skyfed;
using namespace skyfed::vehicle;
using telemetry::decode_telemetry;
using telemetry::split_packets;

namespace {

constexpr core::SimTimeNs kMs = 1'000'000;
constexpr core::SimTimeNs kS = 1'000'000'000;
constexpr core::SimTimeNs kStep = 10 * kMs;

// nav: 100 ms, priority 1, 6 + 9 + 10 = 25 octets. slow: 300 ms, priority 3, 20 octets.
// urgent: 300 ms, priority 0, 17 octets. onboard: 1 s, priority 2, 25 octets: the echo and
// the store.
const char* kDictionary = R"(name: test
telemetry:
  packets:
    - name: nav
      apid: 0x010
      period: 100ms
      priority: 1
      fields:
        - {property: body/x_m, type: f32}
        - {property: body/y_m, type: f32}
        - {property: body/altitude_m, type: i16, scale: 0.05}
    - name: slow
      apid: 0x011
      period: 300ms
      priority: 3
      fields:
        - {property: guidance/mode, type: u8}
        - {property: guidance/waypoint, type: i16}
        - {property: guidance/cross_track_m, type: i16, scale: 0.01}
    - name: urgent
      apid: 0x012
      period: 300ms
      priority: 0
      fields:
        - {property: body/altitude_m, type: i16, scale: 0.05}
    - name: onboard
      apid: 0x030
      period: 1s
      priority: 2
      fields:
        - {property: tm/last_command_opcode, type: u16}
        - {property: tm/last_command_counter, type: u32}
        - {property: tm/stored_packets, type: u32}
commands:
  apids: {vehicle: 0x060, guidance: 0x061}
  list:
    - {name: heartbeat, opcode: 0, consumer: guidance}
    - name: set_speed
      opcode: 7
      consumer: guidance
      arguments:
        - {name: speed_mps, type: u16, scale: 0.01, min: 0, max: 25}
    - name: set_telemetry_rate
      opcode: 0x100
      consumer: vehicle
      arguments:
        - {name: apid, type: u16, min: 0, max: 2046}
        - {name: period_ms, type: u32, unit: ms, min: 0, max: 600000}
    - name: playback_stored
      opcode: 0x101
      consumer: vehicle
      arguments:
        - {name: max_packets, type: u32, min: 0, max: 1000000}
    - {name: clear_store, opcode: 0x102, consumer: vehicle}
)";

constexpr const char* kKeyHex = "000102030405060708090a0b0c0d0e0f101112131415161718191a1b1c1d1e1f";

struct Packet {
  std::uint16_t apid;
  std::uint16_t count;
  core::SimTimeNs onboard_ns;
  bool stored;
  core::SimTimeNs frame_at_ns;
  std::vector<double> values;
};

// The vehicle side of a test: a registry with body/x_m, y_m, altitude_m, the onboard object, and
// a driver that runs federation steps of 10 ms like the federate does.
class Onboard {
 public:
  explicit Onboard(OnboardConfig cfg = OnboardConfig{}, const char* dictionary = kDictionary)
      : dict_(telemetry::Dictionary::load_string(dictionary, "test.yaml")) {
    registry_.add("body/x_m", &x_m_, "m");
    registry_.add("body/y_m", &y_m_, "m");
    registry_.add("body/altitude_m", &altitude_m_, "m");
    onboard_.emplace(dict_, "", telemetry::HmacKey::from_hex(kKeyHex), cfg, registry_);
  }

  // One step [t, t + 10 ms): the radio status at t (if given), then every sample instant in
  // (t, t_end] and t_end itself; x_m follows time so each packet shows its sample instant.
  void step(core::SimTimeNs t, std::optional<RadioStatusView> status = std::nullopt) {
    if (status) {
      status->valid_ns = t;
      onboard_->set_radio_status(*status);
    }
    const core::SimTimeNs t_end = t + kStep;
    core::SimTimeNs last = -1;
    while (onboard_->next_sample_ns() <= t_end) {
      last = onboard_->next_sample_ns();
      run(last);
    }
    if (last != t_end) run(t_end);
  }
  // Steps from `from` to `until` with the radio silent in [silence_from, silence_until).
  void run_steps(core::SimTimeNs from, core::SimTimeNs until, core::SimTimeNs silence_from = -1,
                 core::SimTimeNs silence_until = -1) {
    for (core::SimTimeNs t = from; t < until; t += kStep) {
      RadioStatusView s;
      s.silence = t >= silence_from && t < silence_until;
      step(t, s);
    }
  }

  telemetry::CommandEncoder encoder() const {
    return telemetry::CommandEncoder(dict_, telemetry::HmacKey::from_hex(kKeyHex));
  }

  OnboardTelemetry& operator*() { return *onboard_; }
  OnboardTelemetry* operator->() { return &*onboard_; }
  const telemetry::Dictionary& dict() const { return dict_; }
  std::vector<DownlinkFrame> frames;
  std::vector<Packet> packets;  // every packet offered, decoded, in offer order

 private:
  void run(core::SimTimeNs t) {
    x_m_ = core::to_seconds(t);
    for (DownlinkFrame& f : onboard_->process(t)) {
      EXPECT_EQ(f.at_ns, t);
      const auto split = split_packets(f.payload);
      EXPECT_TRUE(split.ok());
      EXPECT_EQ(split.packets.size(), f.packets);
      for (auto p : split.packets) {
        auto r = decode_telemetry(dict_, p);
        EXPECT_TRUE(r.ok()) << r.detail;
        if (!r.ok()) continue;
        EXPECT_EQ(r.value->stored, f.stored);
        packets.push_back({r.value->apid, r.value->sequence_count, r.value->onboard_time_ns,
                           r.value->stored, t, r.value->values});
      }
      frames.push_back(std::move(f));
    }
  }

  telemetry::Dictionary dict_;
  PropertyRegistry registry_;
  double x_m_ = 0, y_m_ = 2.5, altitude_m_ = 10.0;
  std::optional<OnboardTelemetry> onboard_;
};

std::vector<Packet> of_apid(const std::vector<Packet>& all, std::uint16_t apid,
                            std::optional<bool> stored = std::nullopt) {
  std::vector<Packet> out;
  for (const Packet& p : all)
    if (p.apid == apid && (!stored || p.stored == *stored)) out.push_back(p);
  return out;
}

std::vector<std::uint8_t> command(telemetry::CommandEncoder& enc, const char* name,
                                  std::vector<double> args = {}) {
  auto r = enc.encode(name, args);
  EXPECT_TRUE(r.ok()) << r.detail;
  return r.ok() ? *r.value : std::vector<std::uint8_t>{};
}

OnboardConfig config(double share = 0.3, std::int64_t rate_bps = 9600) {
  OnboardConfig c;
  c.playback_share = share;
  c.downlink_rate_bps = rate_bps;
  return c;
}

}  // namespace

TEST(OnboardGrid, NavEvery100msGivesTenPacketsPerSecondAtExactInstantsWithConsecutiveCounts) {
  Onboard o;
  o.run_steps(0, 2 * kS);
  const auto nav = of_apid(o.packets, 0x010);
  ASSERT_EQ(nav.size(), 20u);  // 100, 200, ..., 2000 ms
  for (std::size_t k = 0; k < nav.size(); ++k) {
    const core::SimTimeNs t = static_cast<core::SimTimeNs>(k + 1) * 100 * kMs;
    EXPECT_EQ(nav[k].count, k);
    EXPECT_EQ(nav[k].frame_at_ns, t);
    EXPECT_NEAR(nav[k].onboard_ns, t, 30);       // CUC resolution 2^-24 s (±30 ns)
    EXPECT_FLOAT_EQ(nav[k].values[0], t / 1e9);  // sampled at its instant (f32)
    EXPECT_DOUBLE_EQ(nav[k].values[2], 10.0);    // i16, 5 cm steps
    EXPECT_FALSE(nav[k].stored);
  }
  EXPECT_EQ(of_apid(o.packets, 0x011).size(), 6u);  // 300 ms grid up to 2 s
  EXPECT_EQ(of_apid(o.packets, 0x030).size(), 2u);
  EXPECT_EQ(o->counts().at(0x010).generated, 20u);
  EXPECT_EQ(o->counts().at(0x010).offered_live, 20u);
  EXPECT_EQ(o->store_packets(), 0u);
}

TEST(OnboardGrid, GuidanceValuesBeforeAnyStatusAreModeZeroWaypointMinusOne) {
  Onboard o;
  o.run_steps(0, 300 * kMs);
  const auto slow = of_apid(o.packets, 0x011);
  ASSERT_EQ(slow.size(), 1u);
  EXPECT_EQ(slow[0].values, (std::vector<double>{0.0, -1.0, 0.0}));
  GuidanceView g;
  g.mode = 3;
  g.waypoint = 2;
  g.cross_track_m = -1.25;
  o->set_guidance_status(g);
  o.run_steps(300 * kMs, 600 * kMs);
  const auto later = of_apid(o.packets, 0x011);
  ASSERT_EQ(later.size(), 2u);
  EXPECT_EQ(later[1].values[0], 3.0);
  EXPECT_EQ(later[1].values[1], 2.0);
  EXPECT_NEAR(later[1].values[2], -1.25, 1e-12);  // i16, 1 cm steps: exact count -125
}

TEST(OnboardQueue, PacketsDueTogetherGoOutMostUrgentFirst) {
  // At 300 ms: nav (prio 1), slow (3), urgent (0) are due. Packed: one frame, urgent first.
  Onboard packed;
  packed.run_steps(0, 300 * kMs);
  ASSERT_EQ(packed.frames.size(), 3u);  // 100, 200 ms nav; 300 ms one frame of three
  const DownlinkFrame& f = packed.frames.back();
  EXPECT_EQ(f.packets, 3u);
  EXPECT_EQ(f.priority, 0);
  EXPECT_EQ(f.payload.size(), 17u + 25u + 20u);
  const std::size_t n = packed.packets.size();
  EXPECT_EQ(packed.packets[n - 3].apid, 0x012);
  EXPECT_EQ(packed.packets[n - 2].apid, 0x010);
  EXPECT_EQ(packed.packets[n - 1].apid, 0x011);

  // One packet per frame: three frames in priority order 0, 1, 3.
  OnboardConfig c;
  c.pack_packets = false;
  Onboard single(c);
  single.run_steps(0, 300 * kMs);
  ASSERT_EQ(single.frames.size(), 5u);
  EXPECT_EQ(single.frames[2].priority, 0);
  EXPECT_EQ(single.frames[3].priority, 1);
  EXPECT_EQ(single.frames[4].priority, 3);

  // max_frame_bytes 42: urgent + nav (42 octets) fit, slow needs a second frame.
  OnboardConfig small;
  small.max_frame_bytes = 42;
  Onboard split(small);
  split.run_steps(0, 300 * kMs);
  ASSERT_EQ(split.frames.size(), 4u);
  EXPECT_EQ(split.frames[2].payload.size(), 42u);
  EXPECT_EQ(split.frames[3].payload.size(), 20u);
}

TEST(OnboardQueue, RadioQueueThatWouldOverflowSendsPacketsToTheStore) {
  // Capacity 60 octets, 40 queued: a 25-octet nav packet fits once (65 > 60 after it: the
  // second one, offered before the radio reported it, must not be offered).
  Onboard o;
  RadioStatusView s;
  s.queue_bytes = 10;
  s.queue_capacity_bytes = 60;
  o.step(90 * kMs, s);  // nav at 100 ms: 10 + 25 <= 60, offered
  o.step(100 * kMs);    // no report: the pending 25 octets count
  o.step(190 * kMs);    // nav at 200 ms: 10 + 25 + 25 <= 60, offered
  o.step(290 * kMs);    // 300 ms: urgent 17 no longer fits (10 + 50 + 17 > 60): all stored
  EXPECT_EQ(o->counts().at(0x010).offered_live, 2u);
  EXPECT_EQ(o->counts().at(0x012).stored, 1u);
  EXPECT_EQ(o->store_packets(), 3u);
  // The radio reports again (all seen, queue 0, ready): live first, then playback.
  s.queue_bytes = 0;
  o.step(300 * kMs, s);
  EXPECT_EQ(o->counts().at(0x010).offered_live, 2u);
  EXPECT_EQ(o->store_packets(), 3u);  // playback budget starts at 0 at 310 ms
}

// Silence reported by the radio in [1 s, 3 s): nav samples 1.1 ... 3.0 s (20 packets of 25
// octets) are stored. share 0.5 of 8000 bit/s = 500 octets/s: the budget segment starts at the
// first instant the radio is ready again, 3.01 s, and one 25-octet packet leaves every 50 ms.
TEST(OnboardStore, SilenceIsStoredThenPlayedBackAtTheShareOfTheLinkExactly) {
  const char* dict = R"(name: nav-only
telemetry:
  packets:
    - name: nav
      apid: 0x010
      period: 100ms
      priority: 1
      fields:
        - {property: body/x_m, type: f32}
        - {property: body/y_m, type: f32}
        - {property: body/altitude_m, type: i16, scale: 0.05}
commands:
  apids: {vehicle: 0x060, guidance: 0x061}
  list:
    - {name: clear_store, opcode: 0x102, consumer: vehicle}
)";
  Onboard o(config(0.5, 8000), dict);
  o.run_steps(0, 6 * kS, 1 * kS, 3 * kS);
  const auto& c = o->counts().at(0x010);
  EXPECT_EQ(c.generated, 60u);
  EXPECT_EQ(c.stored, 20u);
  EXPECT_EQ(c.played_back, 20u);
  EXPECT_EQ(c.offered_live, 40u);
  EXPECT_EQ(o->store_packets(), 0u);
  const auto stored = of_apid(o.packets, 0x010, true);
  ASSERT_EQ(stored.size(), 20u);
  for (std::size_t k = 0; k < stored.size(); ++k) {
    // Oldest first, original counts (10 .. 29) and sample times (1.1 .. 3.0 s).
    EXPECT_EQ(stored[k].count, 10 + k);
    EXPECT_NEAR(stored[k].onboard_ns, 1100 * kMs + static_cast<core::SimTimeNs>(k) * 100 * kMs, 30);
    // Leaves at 3.01 s + 50 ms·(k+1): budget 500 B/s · (t − 3.01 s) ≥ 25·(k+1).
    EXPECT_EQ(stored[k].frame_at_ns, 3010 * kMs + static_cast<core::SimTimeNs>(k + 1) * 50 * kMs);
  }
  // Bytes played back in (3.01 s, 3.51 s] = 500 · 0.5 = 250 octets exactly.
  std::uint64_t bytes = 0;
  for (const DownlinkFrame& f : o.frames)
    if (f.stored && f.at_ns <= 3510 * kMs) bytes += f.payload.size();
  EXPECT_EQ(bytes, 250u);
  EXPECT_EQ(o->bytes_played_back(), 500u);
  // Nothing at all went to the radio while it reported silence.
  for (const DownlinkFrame& f : o.frames)
    EXPECT_FALSE(f.at_ns > 1000 * kMs && f.at_ns <= 3000 * kMs);
  // Live packets are never held back by the playback: the nav stream continues at 3.1 s.
  EXPECT_EQ(of_apid(o.packets, 0x010, false)[10].frame_at_ns, 3100 * kMs);
}

TEST(OnboardStore, FullStoreDropsTheOldestAndCountsThem) {
  OnboardConfig c = config(0.5, 8000);
  c.store_capacity_bytes = 100;  // four nav packets
  Onboard o(c);
  o.run_steps(0, 1 * kS, 0, 1 * kS);  // silent: nav at 0.1..1.0 s, urgent/slow at 0.3, 0.6, 0.9
  // 10 nav (25) + 3 urgent (17) + 3 slow (20) + 1 onboard (25) stored, in instant and priority
  // order. 100 octets keep the longest newest suffix that fits: onboard@1.0, nav@1.0, slow@0.9,
  // nav@0.9 (95 octets; urgent@0.9 would make 112); the 13 older ones are dropped.
  std::uint64_t stored = 0, dropped = 0;
  for (const auto& [apid, n] : o->counts()) {
    stored += n.stored;
    dropped += n.dropped_store;
  }
  EXPECT_EQ(stored, 17u);
  EXPECT_EQ(o->store_packets(), 4u);
  EXPECT_EQ(o->store_bytes(), 95u);
  EXPECT_EQ(dropped, 13u);
  // The newest packets are kept: nav at 1.0 s is the last one in the store.
  o.run_steps(1 * kS, 3 * kS);
  const auto played = of_apid(o.packets, 0x010, true);
  ASSERT_FALSE(played.empty());
  EXPECT_EQ(played.back().count, 9u);
  EXPECT_NEAR(played.back().onboard_ns, 1000 * kMs, 30);
  std::uint64_t played_total = 0, dropped_total = 0;
  for (const auto& [apid, n] : o->counts()) {
    played_total += n.played_back;
    dropped_total += n.dropped_store;
  }
  EXPECT_EQ(played_total + dropped_total, 17u);  // everything stored is accounted for
  EXPECT_EQ(dropped_total, dropped);
}

TEST(OnboardCommands, SetTelemetryRateChangesThePeriodOnItsGridAndZeroStops) {
  Onboard o;
  auto enc = o.encoder();
  o.run_steps(0, 350 * kMs);
  // At 350 ms: nav every 200 ms -> next samples at 400, 600, 800 ms.
  o->receive_uplink(350 * kMs, command(enc, "set_telemetry_rate", {0x010, 200}));
  EXPECT_EQ(o->period_ns(0x010), 200 * kMs);
  o.run_steps(350 * kMs, 900 * kMs);
  auto nav = of_apid(o.packets, 0x010);
  ASSERT_EQ(nav.size(), 3u + 3u);
  EXPECT_EQ(nav[3].frame_at_ns, 400 * kMs);
  EXPECT_EQ(nav[4].frame_at_ns, 600 * kMs);
  EXPECT_EQ(nav[5].frame_at_ns, 800 * kMs);
  EXPECT_EQ(nav[5].count, 5u);  // counts stay consecutive
  o->receive_uplink(900 * kMs, command(enc, "set_telemetry_rate", {0x010, 0}));
  o.run_steps(900 * kMs, 2 * kS);
  EXPECT_EQ(of_apid(o.packets, 0x010).size(), 6u);
  // An APID the dictionary does not send: authentic, but not executed.
  o->receive_uplink(2 * kS, command(enc, "set_telemetry_rate", {0x7F0, 100}));
  EXPECT_EQ(o->commands_accepted(), 2u);
  EXPECT_EQ(o->commands_rejected(), 1u);
  EXPECT_EQ(o->rejections().at("unknown_packet_apid"), 1u);
}

TEST(OnboardCommands, PlaybackAndClearStoreByCommand) {
  OnboardConfig c = config(1.0, 96000);  // 12 000 octets/s: the budget never limits here
  c.auto_playback = false;
  Onboard o(c);
  auto enc = o.encoder();
  o.run_steps(0, 1 * kS, 0, 1 * kS);  // silent for 1 s: 17 packets stored
  EXPECT_EQ(o->store_packets(), 17u);
  o.run_steps(1 * kS, 1500 * kMs);  // ready, but no playback without a command
  EXPECT_TRUE(of_apid(o.packets, 0x010, true).empty());
  o->receive_uplink(1500 * kMs, command(enc, "playback_stored", {3}));
  o.run_steps(1500 * kMs, 2 * kS);
  std::size_t played = 0;
  for (const Packet& p : o.packets) played += p.stored;
  EXPECT_EQ(played, 3u);
  EXPECT_EQ(o->store_packets(), 14u);
  o->receive_uplink(2 * kS, command(enc, "clear_store"));
  EXPECT_EQ(o->store_packets(), 0u);
  std::uint64_t cleared = 0;
  for (const auto& [apid, n] : o->counts()) cleared += n.cleared;
  EXPECT_EQ(cleared, 14u);
  // playback_stored 0 = everything stored at the time of the command.
  o.run_steps(2 * kS, 3 * kS, 2 * kS, 3 * kS);
  const std::uint64_t in_store = o->store_packets();
  EXPECT_GT(in_store, 0u);
  o->receive_uplink(3 * kS, command(enc, "playback_stored", {0}));
  o.run_steps(3 * kS, 4 * kS);
  EXPECT_EQ(o->store_packets(), 0u);
  played = 0;
  for (const Packet& p : o.packets) played += p.stored;
  EXPECT_EQ(played, 3u + in_store);
  EXPECT_EQ(o->commands_accepted(), 3u);
}

TEST(OnboardCommands, BadHmacAndReplayAreRejectedCountedAndNotExecuted) {
  Onboard o;
  auto enc = o.encoder();
  auto stop = command(enc, "set_telemetry_rate", {0x010, 0});
  auto tampered = stop;
  tampered.back() ^= 0x01;
  o->receive_uplink(0, tampered);
  EXPECT_EQ(o->period_ns(0x010), 100 * kMs);
  o->receive_uplink(0, stop);
  EXPECT_EQ(o->period_ns(0x010), 0);
  auto restart = command(enc, "set_telemetry_rate", {0x010, 100});
  o->receive_uplink(0, restart);
  o->receive_uplink(0, stop);  // replayed: its counter (1) is below the last accepted (2)
  EXPECT_EQ(o->period_ns(0x010), 100 * kMs);
  // Guidance's commands are not the vehicle's business: neither executed nor rejected.
  o->receive_uplink(0, command(enc, "set_speed", {5.0}));
  // A frame whose second packet has a broken length: the first is still executed.
  auto frame = command(enc, "set_telemetry_rate", {0x011, 600});
  frame.insert(frame.end(), {0x18, 0x60, 0xC0});
  o->receive_uplink(0, frame);
  EXPECT_EQ(o->period_ns(0x011), 600 * kMs);
  EXPECT_EQ(o->commands_accepted(), 3u);
  EXPECT_EQ(o->commands_rejected(), 3u);
  EXPECT_EQ(o->rejections().at("bad_hmac"), 1u);
  EXPECT_EQ(o->rejections().at("replayed_counter"), 1u);
  EXPECT_EQ(o->rejections().at("short"), 1u);
  EXPECT_EQ(o->other_consumer_packets(), 1u);
}

TEST(OnboardCommands, EchoIsTheAcceptedCommandWithTheHighestCounter) {
  Onboard o;
  auto enc = o.encoder();
  o->receive_uplink(0, command(enc, "set_telemetry_rate", {0x011, 300}));  // counter 1
  GuidanceView g;
  g.last_command_counter = 5;  // guidance accepted set_speed #5 meanwhile
  g.last_command_opcode = 7;
  o->set_guidance_status(g);
  o.run_steps(0, 1 * kS);
  auto echo = of_apid(o.packets, 0x030);
  ASSERT_EQ(echo.size(), 1u);
  EXPECT_EQ(echo[0].values, (std::vector<double>{7, 5, 0}));  // opcode, counter, stored packets
  for (int i = 0; i < 5; ++i) (void)enc.encode("heartbeat");  // counters 2..6 used by guidance
  o->receive_uplink(1 * kS, command(enc, "clear_store"));     // counter 7
  o.run_steps(1 * kS, 2 * kS);
  echo = of_apid(o.packets, 0x030);
  ASSERT_EQ(echo.size(), 2u);
  EXPECT_EQ(echo[1].values, (std::vector<double>{0x102, 7, 0}));
  EXPECT_EQ(o->last_command_counter(), 7u);
}

TEST(OnboardCommands, StoredPacketCountIsSampledInTheOnboardPacket) {
  Onboard o(config(0.3, 9600));
  o.run_steps(0, 1 * kS, 0, 2 * kS);  // silent: the onboard packet at 1 s sees 15 stored
  o.run_steps(1 * kS, 2 * kS, 0, 2 * kS);
  o.run_steps(2 * kS, 4 * kS);
  const auto echo = of_apid(o.packets, 0x030, true);
  ASSERT_GE(echo.size(), 1u);
  EXPECT_EQ(echo[0].values[2], 15.0);  // nav 0.1 .. 0.9 s, urgent and slow at 0.3, 0.6, 0.9 s
}

TEST(OnboardConfigTest, MissingPropertyNamesTheDictionaryFieldWithItsPosition) {
  const auto dir = std::filesystem::temp_directory_path() / "skyfed-onboard-test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "bad.yaml").string();
  std::string text = kDictionary;
  text.replace(text.find("body/y_m"), 8, "body/yy_m");
  std::ofstream(path) << text;
  const auto dict = telemetry::Dictionary::load_file(path);
  PropertyRegistry r;
  double x = 0, y = 0, a = 0;
  r.add("body/x_m", &x, "m");
  r.add("body/y_m", &y, "m");
  r.add("body/altitude_m", &a, "m");
  try {
    OnboardTelemetry o(dict, path, telemetry::HmacKey::from_hex(kKeyHex), OnboardConfig{}, r);
    FAIL() << "expected a ConfigError";
  } catch (const core::ConfigError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 10);
    EXPECT_EQ(e.key_path(), "telemetry.packets[0].fields[1].property");
    EXPECT_NE(std::string(e.what()).find("body/yy_m"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(OnboardConfigTest, SectionKeysAreValidatedAndTheRateFallsBackToTheLink) {
  auto doc = core::ConfigNode::load_string(
      "telemetry:\n  onboard: {playback_share: 0.25, store_capacity_bytes: 4096}\n"
      "link:\n  downlink: {rate_bps: 19200}\n",
      "s.yaml");
  auto c = OnboardConfig::parse(doc, doc.at("telemetry").find("onboard"));
  EXPECT_EQ(c.downlink_rate_bps, 19200);
  EXPECT_DOUBLE_EQ(c.playback_share, 0.25);
  EXPECT_EQ(c.store_capacity_bytes, 4096);

  auto typo = core::ConfigNode::load_string(
      "telemetry:\n  onboard: {downlink_rate_bps: 9600, playback_shar: 0.25}\n", "t.yaml");
  try {
    OnboardConfig::parse(typo, typo.at("telemetry").find("onboard"));
    FAIL() << "expected a ConfigError";
  } catch (const core::ConfigError& e) {
    EXPECT_EQ(e.key_path(), "telemetry.onboard.playback_shar");
    EXPECT_EQ(e.line(), 2);
  }
  auto zero = core::ConfigNode::load_string(
      "telemetry:\n  onboard: {downlink_rate_bps: 9600, playback_share: 0}\n", "z.yaml");
  EXPECT_THROW(OnboardConfig::parse(zero, zero.at("telemetry").find("onboard")), core::ConfigError);
  auto norate = core::ConfigNode::load_string("telemetry:\n  dictionary: x\n", "n.yaml");
  EXPECT_THROW(OnboardConfig::parse(norate, std::nullopt), core::ConfigError);
}
