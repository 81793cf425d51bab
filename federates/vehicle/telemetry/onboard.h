// The onboard telemetry side of a vehicle (issue 6 item 3; docs/telemetry.md "Onboard side";
// DESIGN.md "Data flow"): samples dictionary packets from the property registry on their period
// grid, hands whole CCSDS packets to the radio only as the modem can take them (F Prime ComQueue
// style: priorities, one decision per "ready"), keeps the rest in a bounded store-and-forward
// recorder played back at a share of the link, and executes authenticated vehicle telecommands.
// Pure C++: no DDS header; the vehicle federate (federates/vehicle/federate.cpp) is its adapter.
#pragma once
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/time.h"
#include "telemetry/command.h"
#include "telemetry/dictionary.h"
#include "telemetry/packet.h"
#include "vehicle/dynamics/property_registry.h"

namespace skyfed::vehicle {

// The scenario's `telemetry.onboard:` mapping (every key optional).
struct OnboardConfig {
  // [bit/s] downlink rate the playback share refers to. From `telemetry.onboard.downlink_rate_bps`
  // or, when absent, the scenario's `link.downlink.rate_bps` (what the radio was configured to).
  std::int64_t downlink_rate_bps = 9600;
  // [-] in (0, 1]: stored packets are played back at playback_share * downlink_rate_bps / 8
  // packet octets per second of simulated time (link overhead not included).
  double playback_share = 0.3;
  std::int64_t store_capacity_bytes = 262144;  // [byte] of stored packets; drop-oldest when full
  std::int64_t max_frame_bytes = 1024;         // [byte] 1..4096: packets are packed up to this
  bool pack_packets = true;                    // false: one packet per frame
  bool auto_playback = true;  // false: only `playback_stored` commands start a playback
  int playback_priority = 7;  // 0..7: RadioFrame.priority of played-back frames

  // Parses and validates the mapping (ConfigError: file:line:col, key, expected). `scenario` is
  // the whole document, for the link.downlink.rate_bps fallback.
  static OnboardConfig parse(const core::ConfigNode& scenario,
                             const std::optional<core::ConfigNode>& onboard);
};

// What the modem tells its host (RadioStatus, direction downlink).
struct RadioStatusView {
  core::SimTimeNs valid_ns = 0;  // [ns] when the modem reported it
  bool silence = false;
  bool link_up = true;
  std::uint64_t queue_bytes = 0;           // [byte] payload octets waiting in the radio
  std::uint64_t queue_capacity_bytes = 0;  // [byte] 0: unknown (no limit assumed)
};

// The latest GuidanceStatus of this vehicle, as the onboard side samples it.
struct GuidanceView {
  double mode = 0.0;
  double waypoint = -1.0;  // -1: no active waypoint
  double cross_track_m = 0.0;
  double distance_to_go_m = 0.0;
  double time_since_uplink_s = 0.0;
  std::uint32_t last_command_counter = 0;  // last command guidance accepted (0: none)
  std::uint16_t last_command_opcode = 0;
};

// One frame for the radio (RadioFrame.downlink.tx): whole Space Packets, concatenated.
struct DownlinkFrame {
  core::SimTimeNs at_ns = 0;  // [ns] instant it is handed to the radio (the sample's valid time)
  std::uint8_t priority = 0;  // most urgent packet's priority (live) or playback_priority
  bool stored = false;        // played back from the store (every packet has the stored flag)
  std::vector<std::uint8_t> payload;
  std::size_t packets = 0;
};

// Per-APID bookkeeping (packets).
struct ApidCounts {
  std::uint64_t generated = 0;      // sampled and encoded
  std::uint64_t offered_live = 0;   // handed to the radio at their sample instant
  std::uint64_t stored = 0;         // put into the store (radio not ready)
  std::uint64_t played_back = 0;    // handed to the radio from the store
  std::uint64_t dropped_store = 0;  // evicted by a full store (drop-oldest)
  std::uint64_t cleared = 0;        // removed by clear_store
};

class OnboardTelemetry {
 public:
  // Registers guidance/{mode, waypoint, cross_track_m, distance_to_go_m, time_since_uplink_s}
  // and tm/{last_command_opcode, last_command_counter, stored_packets} in `registry`, then checks
  // that every dictionary field's property exists: a missing one is a core::ConfigError at that
  // field's `property:` in `dictionary_path` (file:line:col). `dictionary` and `registry` must
  // outlive this object. Each packet is first sampled one period after t = 0.
  OnboardTelemetry(const telemetry::Dictionary& dictionary, const std::string& dictionary_path,
                   telemetry::HmacKey key, OnboardConfig config, PropertyRegistry& registry);
  OnboardTelemetry(const OnboardTelemetry&) = delete;
  OnboardTelemetry& operator=(const OnboardTelemetry&) = delete;

  // ---- inputs (state at the step start) ----
  void set_radio_status(const RadioStatusView& status);
  void set_guidance_status(const GuidanceView& status);
  // Splits an uplink frame received at `t_ns` and executes the authentic, fresh telecommands
  // addressed to the vehicle (other consumers' packets are counted and ignored).
  void receive_uplink(core::SimTimeNs t_ns, std::span<const std::uint8_t> frame);

  // ---- time ----
  // Earliest instant at which a packet is due (INT64_MAX when every packet is stopped).
  core::SimTimeNs next_sample_ns() const;
  // Processes instant `t_ns` (non-decreasing between calls): samples and encodes every packet due
  // at t_ns (the owner has brought the registry's values to t_ns), then decides what the radio
  // gets at t_ns: live packets in priority order while it has room, the rest into the store;
  // then stored packets as the playback budget allows. Returns the frames to offer at t_ns.
  std::vector<DownlinkFrame> process(core::SimTimeNs t_ns);

  // ---- state and statistics ----
  const std::map<std::uint16_t, ApidCounts>& counts() const { return counts_; }
  std::uint64_t store_packets() const { return store_.size(); }
  std::uint64_t store_bytes() const { return store_bytes_; }
  // Radio ready at the last status: no silence, link up (queue room is checked per frame).
  bool radio_ready() const;
  core::SimTimeNs period_ns(std::uint16_t apid) const;  // 0: stopped; -1: unknown APID
  std::uint64_t commands_accepted() const { return commands_accepted_; }
  std::uint64_t commands_rejected() const { return commands_rejected_; }
  // Rejections by reason: telemetry::to_string(Rejection) or "unknown_packet_apid".
  const std::map<std::string, std::uint64_t>& rejections() const { return rejections_; }
  std::uint64_t other_consumer_packets() const { return other_consumer_; }
  std::uint64_t frames_live() const { return frames_live_; }
  std::uint64_t frames_playback() const { return frames_playback_; }
  std::uint64_t bytes_played_back() const { return bytes_played_back_; }
  std::uint32_t last_command_counter() const;  // the echo: highest of vehicle's and guidance's
  std::uint16_t last_command_opcode() const;
  const OnboardConfig& config() const { return config_; }

 private:
  struct Scheduled {
    const telemetry::PacketSpec* spec = nullptr;
    std::vector<const double*> values;  // registry pointers, spec->fields order
    core::SimTimeNs period_ns = 0;      // 0: stopped
    core::SimTimeNs next_ns = 0;
  };
  struct StoredPacket {
    std::vector<std::uint8_t> bytes;
    std::uint16_t apid = 0;
  };
  struct Offered {
    core::SimTimeNs at_ns;
    std::uint64_t bytes;
  };

  void register_properties(PropertyRegistry& registry);
  void execute(core::SimTimeNs t_ns, const telemetry::Telecommand& tc);
  void reject(const std::string& reason);
  void store(std::vector<std::uint8_t> bytes, std::uint16_t apid);
  void drop_oldest();
  bool radio_has_room(std::size_t bytes, core::SimTimeNs t_ns);
  void offer(DownlinkFrame& frame, std::vector<DownlinkFrame>& out);
  void playback(core::SimTimeNs t_ns, std::vector<DownlinkFrame>& out);
  void refresh_values();

  const telemetry::Dictionary& dictionary_;
  OnboardConfig config_;
  telemetry::TelemetryEncoder encoder_;
  telemetry::CommandReceiver receiver_;
  std::vector<Scheduled> schedule_;  // dictionary order

  RadioStatusView radio_;
  bool have_status_ = false;
  core::SimTimeNs status_interval_ns_ = 0;  // between the last two distinct reports
  std::deque<Offered> offered_;             // frames offered recently (radio not yet aware)

  std::deque<StoredPacket> store_;
  std::uint64_t store_bytes_ = 0;
  // Playback budget segment: active while the radio is ready and the store not empty.
  bool segment_active_ = false;
  core::SimTimeNs segment_start_ns_ = 0;
  std::uint64_t segment_spent_bytes_ = 0;
  std::uint64_t commanded_packets_ = 0;  // packets still to play back by command

  GuidanceView guidance_;
  std::uint32_t own_counter_ = 0;
  std::uint16_t own_opcode_ = 0;

  // Values the dictionary samples (guidance/*, tm/*), registered by address.
  double g_mode_ = 0, g_waypoint_ = -1, g_cross_track_m_ = 0, g_distance_to_go_m_ = 0,
         g_time_since_uplink_s_ = 0;
  double tm_last_opcode_ = 0, tm_last_counter_ = 0, tm_stored_packets_ = 0;

  std::map<std::uint16_t, ApidCounts> counts_;
  std::map<std::string, std::uint64_t> rejections_;
  std::uint64_t commands_accepted_ = 0, commands_rejected_ = 0, other_consumer_ = 0;
  std::uint64_t frames_live_ = 0, frames_playback_ = 0, bytes_played_back_ = 0;
};

}  // namespace skyfed::vehicle
