// The onboard telemetry side: period grid, radio queue decisions, store-and-forward recorder
// and playback budget, vehicle telecommands (onboard.h; docs/telemetry.md "Onboard side").
#include "vehicle/telemetry/onboard.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace skyfed::vehicle {
namespace {

constexpr std::int64_t kMaxRadioFrameBytes = 4096;  // RadioFrame.payload bound

std::uint16_t apid_of(std::span<const std::uint8_t> packet) {
  return packet.size() < 2 ? 0 : static_cast<std::uint16_t>(((packet[0] & 0x07) << 8) | packet[1]);
}

// Live packet waiting for its frame at one instant.
struct LivePacket {
  std::vector<std::uint8_t> bytes;
  std::uint16_t apid;
  int priority;
};

}  // namespace

OnboardConfig OnboardConfig::parse(const core::ConfigNode& scenario,
                                   const std::optional<core::ConfigNode>& onboard) {
  OnboardConfig c;
  std::optional<std::int64_t> rate;
  if (onboard) {
    if (!onboard->is_map()) onboard->fail("a mapping of onboard telemetry settings");
    onboard->allow_only({"downlink_rate_bps", "playback_share", "store_capacity_bytes",
                         "max_frame_bytes", "pack_packets", "auto_playback", "playback_priority"});
    if (auto r = onboard->find("downlink_rate_bps")) rate = r->as_int(1, 100'000'000'000);
    if (auto s = onboard->find("playback_share")) {
      c.playback_share = s->as_double(0.0, 1.0);
      if (!(c.playback_share > 0.0)) s->fail("a share in (0, 1]");
    }
    c.store_capacity_bytes =
        onboard->get_int("store_capacity_bytes", c.store_capacity_bytes, 0, 1'000'000'000'000);
    c.max_frame_bytes =
        onboard->get_int("max_frame_bytes", c.max_frame_bytes, 1, kMaxRadioFrameBytes);
    c.pack_packets = onboard->get_bool("pack_packets", c.pack_packets);
    c.auto_playback = onboard->get_bool("auto_playback", c.auto_playback);
    c.playback_priority =
        static_cast<int>(onboard->get_int("playback_priority", c.playback_priority, 0, 7));
  }
  if (!rate) {
    const auto link = scenario.find("link");
    const auto down = link && link->is_map() ? link->find("downlink") : std::nullopt;
    const auto r = down && down->is_map() ? down->find("rate_bps") : std::nullopt;
    if (!r) {
      const core::ConfigNode& where = onboard ? *onboard : scenario.at("telemetry");
      where.fail(
          "telemetry.onboard.downlink_rate_bps (or a link.downlink.rate_bps) [bit/s]: the "
          "playback share needs the downlink rate");
    }
    rate = r->as_int(1, 100'000'000'000);
  }
  c.downlink_rate_bps = *rate;
  return c;
}

OnboardTelemetry::OnboardTelemetry(const telemetry::Dictionary& dictionary,
                                   const std::string& dictionary_path, telemetry::HmacKey key,
                                   OnboardConfig config, PropertyRegistry& registry)
    : dictionary_(dictionary),
      config_(config),
      encoder_(dictionary),
      receiver_(dictionary, std::move(key)) {
  register_properties(registry);
  const auto& packets = dictionary_.packets();
  for (std::size_t i = 0; i < packets.size(); ++i) {
    Scheduled s;
    s.spec = &packets[i];
    s.period_ns = packets[i].period_ns;
    s.next_ns = s.period_ns;
    for (std::size_t j = 0; j < packets[i].fields.size(); ++j) {
      const std::string& property = packets[i].fields[j].property;
      const PropertyRegistry::Entry* e = registry.find(property);
      if (e) {
        s.values.push_back(e->value);
        continue;
      }
      std::string hint;
      try {
        registry.at(property);
      } catch (const std::out_of_range& ex) {
        hint = ex.what();
      }
      const std::string expected =
          "a property the vehicle registers (packet '" + packets[i].name + "': " + hint + ")";
      if (!dictionary_path.empty()) {
        const core::ConfigNode root = core::ConfigNode::load_file(dictionary_path);
        root.at("telemetry").at("packets").at(i).at("fields").at(j).at("property").fail(expected);
      }
      throw core::ConfigError(
          dictionary_.name(), 0, 0,
          "telemetry.packets[" + std::to_string(i) + "].fields[" + std::to_string(j) + "].property",
          expected);
    }
    counts_[s.spec->apid];  // every APID appears in the statistics
    schedule_.push_back(std::move(s));
  }
}

void OnboardTelemetry::register_properties(PropertyRegistry& r) {
  auto add = [&](const char* name, const double* v, const char* unit, const char* what) {
    if (!r.contains(name)) r.add(name, v, unit, what);  // a vehicle's own value wins
  };
  add("guidance/mode", &g_mode_, "-", "guidance mode of the latest GuidanceStatus (0 before any)");
  add("guidance/waypoint", &g_waypoint_, "-", "active waypoint index (-1: none)");
  add("guidance/cross_track_m", &g_cross_track_m_, "m", "cross-track error");
  add("guidance/distance_to_go_m", &g_distance_to_go_m_, "m", "distance to the active waypoint");
  add("guidance/time_since_uplink_s", &g_time_since_uplink_s_, "s",
      "time since guidance last accepted a command");
  add("tm/last_command_opcode", &tm_last_opcode_, "-",
      "opcode of the accepted command with the highest counter (vehicle or guidance)");
  add("tm/last_command_counter", &tm_last_counter_, "-",
      "anti-replay counter of that command (0: none yet)");
  add("tm/stored_packets", &tm_stored_packets_, "-", "packets in the store-and-forward recorder");
}

void OnboardTelemetry::set_radio_status(const RadioStatusView& status) {
  if (have_status_ && status.valid_ns > radio_.valid_ns)
    status_interval_ns_ = status.valid_ns - radio_.valid_ns;
  else if (!have_status_)
    status_interval_ns_ = status.valid_ns;  // unknown yet: every frame offered since t = 0
  radio_ = status;
  have_status_ = true;
  // Frames the radio has already counted in queue_bytes are no longer pending.
  const core::SimTimeNs seen_until = radio_.valid_ns - status_interval_ns_;
  while (!offered_.empty() && offered_.front().at_ns <= seen_until) offered_.pop_front();
}

void OnboardTelemetry::set_guidance_status(const GuidanceView& status) { guidance_ = status; }

bool OnboardTelemetry::radio_ready() const {
  return !have_status_ || (!radio_.silence && radio_.link_up);
}

core::SimTimeNs OnboardTelemetry::period_ns(std::uint16_t apid) const {
  for (const Scheduled& s : schedule_)
    if (s.spec->apid == apid) return s.period_ns;
  return -1;
}

std::uint32_t OnboardTelemetry::last_command_counter() const {
  return std::max(own_counter_, guidance_.last_command_counter);
}

std::uint16_t OnboardTelemetry::last_command_opcode() const {
  return guidance_.last_command_counter > own_counter_ ? guidance_.last_command_opcode
                                                       : own_opcode_;
}

core::SimTimeNs OnboardTelemetry::next_sample_ns() const {
  core::SimTimeNs next = std::numeric_limits<core::SimTimeNs>::max();
  for (const Scheduled& s : schedule_)
    if (s.period_ns > 0) next = std::min(next, s.next_ns);
  return next;
}

// ---- commands ----

void OnboardTelemetry::reject(const std::string& reason) {
  ++commands_rejected_;
  ++rejections_[reason];
}

void OnboardTelemetry::receive_uplink(core::SimTimeNs t_ns, std::span<const std::uint8_t> frame) {
  const telemetry::SplitResult split = telemetry::split_packets(frame);
  if (!split.ok()) reject(std::string(telemetry::to_string(split.rejection)));
  for (const auto packet : split.packets) {
    if (dictionary_.consumer_of_apid(apid_of(packet)) != telemetry::Consumer::kVehicle) {
      ++other_consumer_;  // guidance's commands (or anything else) are not ours
      continue;
    }
    const telemetry::Result<telemetry::Telecommand> r = receiver_.receive(packet);
    if (!r.ok()) {
      reject(std::string(telemetry::to_string(r.rejection)));
      continue;
    }
    execute(t_ns, *r.value);
  }
}

void OnboardTelemetry::execute(core::SimTimeNs t_ns, const telemetry::Telecommand& tc) {
  const std::string& name = tc.spec->name;
  if (name == "set_telemetry_rate") {
    const auto apid = static_cast<std::uint16_t>(tc.argument("apid").value_or(-1));
    const auto period_ms = static_cast<core::SimTimeNs>(tc.argument("period_ms").value_or(0));
    auto it = std::find_if(schedule_.begin(), schedule_.end(),
                           [&](const Scheduled& s) { return s.spec->apid == apid; });
    if (it == schedule_.end()) return reject("unknown_packet_apid");
    it->period_ns = period_ms * 1'000'000;
    // Next point of the new grid (multiples of the period from t = 0) strictly after t.
    if (it->period_ns > 0) it->next_ns = (t_ns / it->period_ns + 1) * it->period_ns;
  } else if (name == "playback_stored") {
    const auto n = static_cast<std::uint64_t>(tc.argument("max_packets").value_or(0));
    commanded_packets_ = n == 0 ? store_.size() : n;
  } else if (name == "clear_store") {
    for (const StoredPacket& p : store_) ++counts_[p.apid].cleared;
    store_.clear();
    store_bytes_ = 0;
    commanded_packets_ = 0;
    segment_active_ = false;
  } else {
    return reject("not_implemented");
  }
  ++commands_accepted_;
  own_counter_ = tc.counter;
  own_opcode_ = tc.opcode();
}

// ---- store ----

void OnboardTelemetry::drop_oldest() {
  ++counts_[store_.front().apid].dropped_store;
  store_bytes_ -= store_.front().bytes.size();
  store_.pop_front();
}

void OnboardTelemetry::store(std::vector<std::uint8_t> bytes, std::uint16_t apid) {
  ++counts_[apid].stored;
  const auto capacity = static_cast<std::uint64_t>(config_.store_capacity_bytes);
  if (bytes.size() > capacity) {  // can never fit: it is the one dropped
    ++counts_[apid].dropped_store;
    return;
  }
  while (store_bytes_ + bytes.size() > capacity) drop_oldest();
  store_bytes_ += bytes.size();
  store_.push_back({std::move(bytes), apid});
}

// ---- radio ----

bool OnboardTelemetry::radio_has_room(std::size_t bytes, core::SimTimeNs) {
  if (!have_status_ || radio_.queue_capacity_bytes == 0) return true;
  std::uint64_t pending = 0;  // offered after the report was made
  for (const Offered& o : offered_) pending += o.bytes;
  return radio_.queue_bytes + pending + bytes <= radio_.queue_capacity_bytes;
}

void OnboardTelemetry::offer(DownlinkFrame& frame, std::vector<DownlinkFrame>& out) {
  offered_.push_back({frame.at_ns, frame.payload.size()});
  (frame.stored ? frames_playback_ : frames_live_)++;
  out.push_back(std::move(frame));
}

void OnboardTelemetry::refresh_values() {
  g_mode_ = guidance_.mode;
  g_waypoint_ = guidance_.waypoint;
  g_cross_track_m_ = guidance_.cross_track_m;
  g_distance_to_go_m_ = guidance_.distance_to_go_m;
  g_time_since_uplink_s_ = guidance_.time_since_uplink_s;
  tm_last_counter_ = last_command_counter();
  tm_last_opcode_ = last_command_opcode();
  tm_stored_packets_ = static_cast<double>(store_.size());
}

std::vector<DownlinkFrame> OnboardTelemetry::process(core::SimTimeNs t_ns) {
  refresh_values();
  std::vector<LivePacket> live;
  std::vector<double> values;
  for (Scheduled& s : schedule_) {
    if (s.period_ns <= 0 || s.next_ns > t_ns) continue;
    values.clear();
    for (const double* v : s.values) values.push_back(*v);
    live.push_back({encoder_.encode(*s.spec, values, t_ns), s.spec->apid, s.spec->priority});
    ++counts_[s.spec->apid].generated;
    while (s.next_ns <= t_ns) s.next_ns += s.period_ns;
  }
  // The queue toward the radio: most urgent first, then dictionary order.
  std::stable_sort(live.begin(), live.end(), [](const LivePacket& a, const LivePacket& b) {
    return a.priority < b.priority;
  });

  std::vector<DownlinkFrame> out;
  bool blocked = !radio_ready();
  std::size_t i = 0;
  while (i < live.size()) {
    if (blocked) {
      store(std::move(live[i].bytes), live[i].apid);
      ++i;
      continue;
    }
    // Whole packets, in queue order, up to max_frame_bytes (a larger packet travels alone).
    DownlinkFrame f;
    f.at_ns = t_ns;
    f.priority = static_cast<std::uint8_t>(live[i].priority);
    std::size_t j = i;
    while (j < live.size()) {
      const std::size_t next = f.payload.size() + live[j].bytes.size();
      if (f.packets > 0 &&
          (!config_.pack_packets || next > static_cast<std::size_t>(config_.max_frame_bytes)))
        break;
      f.payload.insert(f.payload.end(), live[j].bytes.begin(), live[j].bytes.end());
      ++f.packets;
      ++j;
    }
    if (!radio_has_room(f.payload.size(), t_ns)) {
      blocked = true;  // neither this frame nor a less urgent one jumps the queue
      continue;
    }
    for (std::size_t k = i; k < j; ++k) ++counts_[live[k].apid].offered_live;
    offer(f, out);
    i = j;
  }
  playback(t_ns, out);
  return out;
}

void OnboardTelemetry::playback(core::SimTimeNs t_ns, std::vector<DownlinkFrame>& out) {
  auto wanted = [&] {
    return radio_ready() && !store_.empty() && (config_.auto_playback || commanded_packets_ > 0);
  };
  if (!wanted()) {
    segment_active_ = false;
    return;
  }
  if (!segment_active_) {
    segment_active_ = true;
    segment_start_ns_ = t_ns;
    segment_spent_bytes_ = 0;
  }
  // Budget of the segment: playback_share * rate / 8 octets per second since it began.
  const long double budget = static_cast<long double>(config_.playback_share) *
                             static_cast<long double>(config_.downlink_rate_bps) *
                             static_cast<long double>(t_ns - segment_start_ns_) / 8.0e9L;
  while (wanted()) {
    std::size_t n = 0, bytes = 0;
    while (n < store_.size() && (config_.auto_playback || n < commanded_packets_)) {
      const std::size_t size = store_[n].bytes.size();
      if (static_cast<long double>(segment_spent_bytes_ + bytes + size) > budget) break;
      if (n > 0 && (!config_.pack_packets ||
                    bytes + size > static_cast<std::size_t>(config_.max_frame_bytes)))
        break;
      bytes += size;
      ++n;
    }
    if (n == 0) return;  // budget not there yet
    if (!radio_has_room(bytes, t_ns)) {
      segment_active_ = false;  // the radio is full: the budget starts again when it has room
      return;
    }
    DownlinkFrame f;
    f.at_ns = t_ns;
    f.priority = static_cast<std::uint8_t>(config_.playback_priority);
    f.stored = true;
    f.packets = n;
    for (std::size_t k = 0; k < n; ++k) {
      StoredPacket& p = store_.front();
      telemetry::set_stored_flag(p.bytes, true);
      f.payload.insert(f.payload.end(), p.bytes.begin(), p.bytes.end());
      ++counts_[p.apid].played_back;
      store_bytes_ -= p.bytes.size();
      store_.pop_front();
      if (commanded_packets_ > 0) --commanded_packets_;
    }
    segment_spent_bytes_ += bytes;
    bytes_played_back_ += bytes;
    offer(f, out);
  }
  if (store_.empty()) segment_active_ = false;
}

}  // namespace skyfed::vehicle
