// The link federate (DESIGN.md "Link model"; docs/link.md "The federate" and "Time and the
// adapter contract"): the DDS side of skyfed_link_model. Each step: vehicle positions, operator
// silence commands, offers of the tx frames, advance to the step end, rx frames at their exact
// delivery instants, throttled drop reports, RadioStatus and LinkStats per vehicle and direction.
#include "link/federate.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <unordered_map>
#include <utility>
#include <vector>

#include "dds/federate.h"
#include "dds/registry.h"
#include "link/link.h"

namespace skyfed::link {

std::optional<SilenceCommand> parse_silence_arguments(const std::string& arguments,
                                                      std::string* error) {
  std::istringstream in(arguments);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  auto fail = [&](const std::string& why) -> std::optional<SilenceCommand> {
    if (error) *error = why;
    return std::nullopt;
  };
  if (words.empty() || words.size() > 2)
    return fail("expected 'on|off [downlink|uplink|both]', got '" + arguments + "'");
  SilenceCommand c;
  if (words[0] == "on") {
    c.on = true;
  } else if (words[0] != "off") {
    return fail("expected 'on' or 'off', got '" + words[0] + "'");
  }
  if (words.size() == 2) {
    if (words[1] == "downlink") {
      c.which = SilenceDirection::kDownlink;
    } else if (words[1] == "uplink") {
      c.which = SilenceDirection::kUplink;
    } else if (words[1] != "both") {
      return fail("expected 'downlink', 'uplink' or 'both', got '" + words[1] + "'");
    }
  }
  return c;
}

namespace {

constexpr std::array<Direction, 2> kDirections{Direction::kDownlink, Direction::kUplink};
constexpr core::SimTimeNs kDropReportInterval = core::kNsPerS;  // one warn line per cause per s

std::uint32_t clamp_u32(std::uint64_t v) {
  return static_cast<std::uint32_t>(std::min<std::uint64_t>(v, std::numeric_limits<std::uint32_t>::max()));
}

std::string json_escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out;
}

// A frame handed to the model: what the model does not carry (payload, the producer's id).
struct Held {
  std::uint64_t frame_id = 0;
  std::uint8_t priority = 0;
  bool stored = false;
  std::vector<std::uint8_t> payload;
};

// One direction of one vehicle's link, with the payloads it holds and its drop reports.
struct DirectionState {
  std::unordered_map<std::uint64_t, Held> held;  // key: model id
  std::uint64_t next_id = 1;
  std::array<std::uint64_t, kDropCauseCount> unreported{};  // drops since the last warn line
  std::array<core::SimTimeNs, kDropCauseCount> last_report_ns;
  DirectionState() { last_report_ns.fill(std::numeric_limits<core::SimTimeNs>::min()); }
};

struct VehicleLink {
  std::string name;
  Eigen::Vector3d initial_position_ned_m = Eigen::Vector3d::Zero();
  std::unique_ptr<Link> link;
  std::array<DirectionState, 2> dirs;  // index: Direction
};

class LinkFederate : public dds::Federate {
 public:
  void configure(const dds::FederateConfig& cfg, dds::Ports& ports) override {
    log_ = cfg.log;
    name_ = cfg.name;
    instance_ = cfg.instance;
    const core::ConfigNode link_section = cfg.scenario.at("link");
    const LinkConfig link_config = parse_link_config(link_section);
    const core::ConfigNode vehicles = cfg.scenario.at("vehicles");
    const auto entries = vehicles.entries();
    if (entries.empty()) vehicles.fail("a mapping naming at least one vehicle");
    for (const auto& [name, node] : entries) {
      VehicleLink v;
      v.name = name;
      if (node.is_map()) {
        if (auto initial = node.find("initial"); initial && initial->is_map()) {
          if (auto p = initial->find("position_ned_m")) v.initial_position_ned_m = p->as_vec3();
        }
      }
      v.link = std::make_unique<Link>(link_config, cfg.federation.seed, name);
      index_[name] = vehicles_.size();
      vehicles_.push_back(std::move(v));
    }
    tx_[0] = &ports.events<msg::RadioFrame>(dds::topic::kDownlinkTx);
    tx_[1] = &ports.events<msg::RadioFrame>(dds::topic::kUplinkTx);
    state_in_ = &ports.input<msg::VehicleState>(dds::topic::kVehicleState);
    rx_[0] = &ports.output<msg::RadioFrame>(dds::topic::kDownlinkRx);
    rx_[1] = &ports.output<msg::RadioFrame>(dds::topic::kUplinkRx);
    status_out_ = &ports.output<msg::RadioStatus>(dds::topic::kRadioStatus);
    stats_out_ = &ports.output<msg::LinkStats>(dds::topic::kLinkStats);
  }

  void step(dds::StepContext& ctx) override {
    const core::SimTimeNs t = ctx.t_ns;
    // 1. Geometry at t: the latest VehicleState valid at or before t, else the initial position.
    for (auto& v : vehicles_) {
      auto s = state_in_->latest(v.name, t);
      const auto& p = s ? s->position_ned_m() : std::array<double, 3>{};
      const Eigen::Vector3d pos =
          s ? Eigen::Vector3d(p[0], p[1], p[2]) : v.initial_position_ned_m;
      v.link->set_vehicle_position(pos, t);
    }
    // 2. Operator silence commands at this boundary.
    for (const auto& c : ctx.commands) apply_command(c, t);
    // 3. Offers: every tx frame valid at or before t, in (valid, source, seq) order, at t.
    for (std::size_t d = 0; d < 2; ++d)
      for (auto& f : tx_[d]->take_until(t)) offer(kDirections[d], f, t);
    // 4. Deliveries up to the step end, each published at its exact delivery instant.
    for (auto& v : vehicles_) {
      for (std::size_t d = 0; d < 2; ++d) {
        Channel& ch = v.link->channel(kDirections[d]);
        auto& ds = v.dirs[d];
        for (const auto& del : ch.advance_to(ctx.t_end_ns)) {
          auto it = ds.held.find(del.id);
          if (it == ds.held.end()) throw std::logic_error("link: delivery of an unknown frame id");
          msg::RadioFrame out;
          out.vehicle(v.name);
          out.frame_id(it->second.frame_id);
          out.priority(it->second.priority);
          out.stored(it->second.stored);
          out.offered_ns(del.offer_ns);
          out.delivery_ns(del.delivery_ns);
          out.payload(std::move(it->second.payload));
          ds.held.erase(it);
          rx_[d]->write(out, del.delivery_ns);
        }
        // 5. Release the payloads of dropped frames; report drops, throttled.
        for (const auto& drop : ch.take_drops()) {
          ds.held.erase(drop.id);
          ++ds.unreported[static_cast<std::size_t>(drop.cause)];
        }
        report_drops(v.name, kDirections[d], ds, ctx.t_end_ns, false);
      }
    }
    // 6. Modem status and truth statistics, valid at the step end.
    for (auto& v : vehicles_) {
      for (std::size_t d = 0; d < 2; ++d) {
        const Channel& ch = v.link->channel(kDirections[d]);
        publish_status(v.name, static_cast<std::uint8_t>(d), ch.status());
        publish_stats(v.name, static_cast<std::uint8_t>(d), ch.stats());
      }
    }
    notice_link_edges(ctx.t_end_ns);
  }

  // The first vehicle's two directions: state, the rate a frame starting now would use, queue.
  std::string status_text() const override {
    if (vehicles_.empty()) return {};
    std::string text;
    for (std::size_t d = 0; d < 2; ++d) {
      const RadioStatus st = vehicles_.front().link->channel(kDirections[d]).status();
      char part[64];
      std::snprintf(part, sizeof part, "%s%s %s %.1fk q %.1f kB", d ? ", " : "",
                    std::string(to_string(kDirections[d])).c_str(), state_word(st),
                    st.rate_bps / 1000.0, static_cast<double>(st.queue_bytes) / 1000.0);
      text += part;
    }
    return text;
  }
  std::string take_notice() override { return std::exchange(notice_, std::string()); }

  static const char* state_word(const RadioStatus& st) {
    return st.silence_on ? "SILENCE" : st.link_up ? "up" : "NO SIGHT";
  }

  // A notice when a direction of the first vehicle's link goes silent / out of sight or comes
  // back.
  void notice_link_edges(core::SimTimeNs t) {
    if (vehicles_.empty()) return;
    for (std::size_t d = 0; d < 2; ++d) {
      const RadioStatus st = vehicles_.front().link->channel(kDirections[d]).status();
      const bool up = st.link_up && !st.silence_on;
      if (edges_seen_ && up != was_up_[d])
        notice_ += (notice_.empty() ? "t=" + core::format_duration(t) + " " : std::string(", ")) +
                   std::string(to_string(kDirections[d])) + (up ? " back" : std::string(" ") + state_word(st));
      was_up_[d] = up;
    }
    edges_seen_ = true;
  }

  std::string finish() override {
    std::ostringstream j;
    j << "{\"commands_applied\": " << commands_applied_
      << ", \"commands_rejected\": " << commands_rejected_
      << ", \"frames_unknown_vehicle\": " << frames_unknown_vehicle_
      << ", \"frames_empty\": " << frames_empty_ << ", \"vehicles\": {";
    bool first_vehicle = true;
    for (auto& v : vehicles_) {
      j << (first_vehicle ? "" : ", ") << "\"" << json_escape(v.name) << "\": {";
      first_vehicle = false;
      for (std::size_t d = 0; d < 2; ++d) {
        report_drops(v.name, kDirections[d], v.dirs[d], 0, true);
        const LinkStats s = v.link->channel(kDirections[d]).stats();
        j << (d ? ", " : "") << "\"" << to_string(kDirections[d]) << "\": {"
          << "\"offered_frames\": " << s.offered.frames << ", \"offered_bytes\": " << s.offered.bytes
          << ", \"delivered_frames\": " << s.delivered.frames
          << ", \"delivered_bytes\": " << s.delivered.bytes
          << ", \"dropped_frames\": " << s.dropped.frames << ", \"dropped_bytes\": " << s.dropped.bytes;
        for (std::size_t c = 0; c < kDropCauseCount; ++c)
          j << ", \"dropped_" << to_string(static_cast<DropCause>(c))
            << "_frames\": " << s.dropped_by_cause[c].frames;
        j << ", \"queued_frames\": " << s.queued.frames
          << ", \"in_flight_frames\": " << s.in_flight.frames
          << ", \"payloads_held\": " << v.dirs[d].held.size()
          << ", \"latency_mean_ns\": " << std::llround(s.latency_mean_ns)
          << ", \"latency_max_ns\": " << s.latency_max_ns << "}";
      }
      j << "}";
    }
    j << "}}";
    return j.str();
  }

 private:
  void offer(Direction dir, msg::RadioFrame& f, core::SimTimeNs t) {
    const std::string vehicle = f.vehicle().to_string();
    auto found = index_.find(vehicle);
    if (found == index_.end()) {
      if (frames_unknown_vehicle_++ == 0 || frames_unknown_vehicle_ % 1000 == 0)
        log_->warn("{} frame from {} for vehicle '{}' not in the scenario's vehicles: ignored "
                   "({} so far)", to_string(dir), f.header().source().to_string(), vehicle,
                   frames_unknown_vehicle_);
      return;
    }
    if (f.payload().empty()) {
      if (frames_empty_++ == 0 || frames_empty_ % 1000 == 0)
        log_->warn("{} frame {} from {} has no payload: ignored ({} so far)", to_string(dir),
                   f.frame_id(), f.header().source().to_string(), frames_empty_);
      return;
    }
    VehicleLink& v = vehicles_[found->second];
    auto& ds = v.dirs[static_cast<std::size_t>(dir)];
    const std::uint64_t id = ds.next_id++;
    Frame frame{static_cast<std::uint32_t>(f.payload().size()), f.priority(), id};
    ds.held[id] = Held{f.frame_id(), f.priority(), f.stored(), std::move(f.payload())};
    // A rejected frame comes back through take_drops() (cause queue_full) and is released there.
    v.link->channel(dir).offer(frame, t);
  }

  void apply_command(const msg::RunCommand& c, core::SimTimeNs t) {
    const std::string target = c.target().to_string();
    if (!target.empty() && target != "link" && target != name_ && target != instance_) return;
    const std::string command = c.command().to_string();
    if (command != "silence") {
      ++commands_rejected_;
      log_->warn("operator command '{}' (id {}) is not one the link takes (silence): ignored",
                 command, c.id());
      return;
    }
    std::string error;
    auto parsed = parse_silence_arguments(c.arguments().to_string(), &error);
    if (!parsed) {
      ++commands_rejected_;
      log_->warn("operator command silence (id {}) rejected: {}", c.id(), error);
      return;
    }
    for (auto& v : vehicles_) v.link->command_silence(parsed->which, parsed->on, t);
    ++commands_applied_;
    const char* which = parsed->which == SilenceDirection::kBoth       ? "both"
                        : parsed->which == SilenceDirection::kDownlink ? "downlink"
                                                                       : "uplink";
    log_->info("commanded silence {} ({}) at {}", parsed->on ? "on" : "off", which,
               core::format_duration(t));
  }

  // F Prime ComQueue style: at most one warn line per cause per simulated second, with the count.
  void report_drops(const std::string& vehicle, Direction dir, DirectionState& ds,
                    core::SimTimeNs now, bool flush) {
    for (std::size_t c = 0; c < kDropCauseCount; ++c) {
      if (ds.unreported[c] == 0) continue;
      if (!flush && ds.last_report_ns[c] != std::numeric_limits<core::SimTimeNs>::min() &&
          now - ds.last_report_ns[c] < kDropReportInterval)
        continue;
      log_->warn("{} {}: {} frame(s) dropped ({}){}", vehicle, to_string(dir), ds.unreported[c],
                 to_string(static_cast<DropCause>(c)),
                 flush ? " since the last report" : "");
      ds.unreported[c] = 0;
      ds.last_report_ns[c] = now;
    }
  }

  void publish_status(const std::string& vehicle, std::uint8_t dir, const RadioStatus& s) {
    msg::RadioStatus out;
    out.vehicle(vehicle);
    out.direction(dir);
    out.silence(s.silence_on);
    out.link_up(s.link_up);
    out.queue_bytes(clamp_u32(s.queue_bytes));
    out.queue_frames(clamp_u32(s.queue_frames));
    out.queue_capacity_bytes(clamp_u32(s.queue_capacity_bytes));
    status_out_->write(out);
  }

  void publish_stats(const std::string& vehicle, std::uint8_t dir, const LinkStats& s) {
    msg::LinkStats out;
    out.vehicle(vehicle);
    out.direction(dir);
    out.offered_frames(s.offered.frames);
    out.offered_bytes(s.offered.bytes);
    out.sent_frames(s.sent.frames);
    out.sent_bytes(s.sent.bytes);
    out.delivered_frames(s.delivered.frames);
    out.delivered_bytes(s.delivered.bytes);
    out.dropped_queue_frames(s.dropped_for(DropCause::kQueueFull).frames);
    out.dropped_loss_frames(s.dropped_for(DropCause::kLoss).frames);
    out.dropped_silence_frames(s.dropped_for(DropCause::kSilence).frames);
    out.dropped_los_frames(s.dropped_for(DropCause::kNoLineOfSight).frames);
    out.dropped_bytes(s.dropped.bytes);
    out.queued_frames(s.queued.frames);
    out.queued_bytes(s.queued.bytes);
    out.in_flight_frames(s.in_flight.frames);
    out.in_flight_bytes(s.in_flight.bytes);
    out.latency_min_ns(s.latency_min_ns);
    out.latency_mean_ns(std::llround(s.latency_mean_ns));
    out.latency_max_ns(s.latency_max_ns);
    out.rate_bps(static_cast<double>(s.rate_bps));
    out.range_m(s.range_m);
    out.silence(s.silence_on);
    out.link_up(s.line_of_sight);
    stats_out_->write(out);
  }

  std::shared_ptr<spdlog::logger> log_;
  std::string name_;
  std::string instance_;
  std::vector<VehicleLink> vehicles_;  // in the order of the scenario's vehicles: section
  std::map<std::string, std::size_t> index_;
  std::array<dds::EventInput<msg::RadioFrame>*, 2> tx_{};
  std::array<dds::Output<msg::RadioFrame>*, 2> rx_{};
  dds::Input<msg::VehicleState>* state_in_ = nullptr;
  dds::Output<msg::RadioStatus>* status_out_ = nullptr;
  dds::Output<msg::LinkStats>* stats_out_ = nullptr;
  std::string notice_;          // operator notices (dds::Federate::take_notice)
  std::array<bool, 2> was_up_{};  // per direction at the last step (notice_link_edges)
  bool edges_seen_ = false;
  std::uint64_t commands_applied_ = 0;
  std::uint64_t commands_rejected_ = 0;
  std::uint64_t frames_unknown_vehicle_ = 0;
  std::uint64_t frames_empty_ = 0;
};

}  // namespace

void register_link_federate() {
  dds::register_federate_type("link", [] { return std::make_unique<LinkFederate>(); },
                              "skyfed-link");
}

}  // namespace skyfed::link
