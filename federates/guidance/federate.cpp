// The guidance federate (issue 7 items 1, 3, 4; docs/guidance.md "The federate"): each step it
// reads its vehicle's NavSolution (latest valid at t) and uplink RadioFrames (valid <= t),
// authenticates the telecommands (telemetry::CommandReceiver), feeds the accepted guidance ones
// to guidance::Guidance and publishes GuidanceDemand and GuidanceStatus valid at t_end.
// Also the test stand-ins "guidance_point_mass" and "guidance_uplink_stub".
#include "guidance/federate.h"

#include <algorithm>
#include <map>
#include <optional>
#include <cstdio>
#include <sstream>
#include <utility>
#include <string>

#include "dds/registry.h"
#include "guidance/guidance.h"
#include "guidance/plan.h"
#include "guidance/point_mass.h"
#include "telemetry/command.h"
#include "telemetry/dictionary.h"
#include "telemetry/packet.h"

namespace skyfed::guidance {
namespace {

constexpr std::size_t kMaxVehicleName = 63;    // string<64>
constexpr std::size_t kMaxRejectionText = 159;  // GuidanceStatus.last_rejection is string<160>
constexpr std::size_t kMaxPayloadBytes = 4096;  // RadioFrame.payload

std::string vehicle_of(const dds::FederateConfig& cfg) {
  if (cfg.instance.empty() || cfg.instance.size() > kMaxVehicleName)
    cfg.scenario.at("federates").at(cfg.name).fail(
        "a federate name '" + cfg.type + "/<vehicle>' with a vehicle name of 1 to 63 characters");
  return cfg.instance;
}

// The scenario's top-level `telemetry: {dictionary: <path>, key_file: <path>}` (other keys are
// other federates' business), paths relative to the scenario file.
struct TelemetryFiles {
  telemetry::Dictionary dictionary;
  telemetry::HmacKey key;
};
TelemetryFiles load_telemetry(const core::ConfigNode& scenario) {
  const core::ConfigNode t = scenario.at("telemetry");
  if (!t.is_map()) t.fail("a mapping with dictionary and key_file");
  telemetry::Dictionary dictionary =
      telemetry::Dictionary::load_file(t.at("dictionary").as_existing_path());
  telemetry::HmacKey key = telemetry::HmacKey::load_file(t.at("key_file").as_existing_path());
  return {std::move(dictionary), std::move(key)};
}

NavSolution to_model(const msg::NavSolution& m) {
  NavSolution n;
  for (int i = 0; i < 3; ++i) {
    n.position_ned_m[i] = m.position_ned_m()[i];
    n.velocity_ned_mps[i] = m.velocity_ned_mps()[i];
    n.attitude_rad[i] = m.attitude_rad()[i];
  }
  n.heading_rad = m.attitude_rad()[2];
  n.altitude_m = m.altitude_m();
  return n;
}

std::uint16_t apid_of(std::span<const std::uint8_t> packet) {
  return packet.size() < 2 ? 0 : static_cast<std::uint16_t>(((packet[0] & 0x07) << 8) | packet[1]);
}

std::string fmt_time(core::SimTimeNs t) { return core::format_duration(t); }

class GuidanceFederate : public dds::Federate {
 public:
  void configure(const dds::FederateConfig& cfg, dds::Ports& ports) override {
    log_ = cfg.log;
    vehicle_ = vehicle_of(cfg);
    const core::ConfigNode section = cfg.scenario.at("guidance");
    section.at("plan");  // required here: the federate has no other way to get a plan
    GuidanceConfig config = parse_guidance_config(section);
    // end_run: landed -> the run ends (outcome "completed") once the vehicle has landed.
    if (auto e = section.find("end_run")) end_run_when_landed_ = e->as_enum({"never", "landed"}) == "landed";
    start_ = start_demand(config.plan);
    is_table_ = config.plan.kind == Plan::Kind::demand_table;
    table_ = config.plan.table;
    guidance_.emplace(std::move(config));
    files_.emplace(load_telemetry(cfg.scenario));
    receiver_.emplace(files_->dictionary, files_->key);

    nav_in_ = &ports.input<msg::NavSolution>(dds::topic::kNavSolution);
    uplink_in_ = &ports.events<msg::RadioFrame>(dds::topic::kUplinkRx);
    demand_out_ = &ports.output<msg::GuidanceDemand>(dds::topic::kGuidanceDemand);
    status_out_ = &ports.output<msg::GuidanceStatus>(dds::topic::kGuidanceStatus);
  }

  void step(dds::StepContext& ctx) override {
    const core::SimTimeNs t = ctx.t_ns;
    if (!started_) {
      guidance_->reset(t);
      started_ = true;
    }
    ++steps_;
    std::optional<NavSolution> nav;
    if (auto m = nav_in_->latest(vehicle_, t); m && m->valid()) nav = to_model(*m);
    if (nav) last_nav_ = *nav;

    for (const msg::RadioFrame& f : uplink_in_->take_until(t)) {
      if (f.vehicle().to_string() != vehicle_) continue;
      ++frames_;
      handle_frame(t, f);
    }

    Demand demand;
    msg::GuidanceStatus s;
    if (nav) {
      demand = guidance_->update(t, *nav);
      const Status& st = guidance_->status();
      s.mode(static_cast<std::int32_t>(st.mode));
      s.mode_name(std::string(to_string(st.mode)));
      s.waypoint(st.active_waypoint);
      s.cross_track_m(st.cross_track_m);
      s.along_track_m(st.along_track_m);
      s.distance_to_go_m(st.distance_to_go_m);
      s.time_to_go_s(st.time_to_go_s);
      s.time_since_uplink_s(st.time_since_uplink_s);
    } else {
      // No navigation solution yet: hold the plan's start, report idle (docs "The federate").
      ++steps_without_nav_;
      demand = is_table_ ? table_.at(t) : start_;
      s.mode(static_cast<std::int32_t>(Mode::idle));
      s.mode_name(std::string(to_string(Mode::idle)));
      s.waypoint(-1);
      s.time_since_uplink_s(core::to_seconds(t - last_accepted_ns_.value_or(0)));
    }
    s.vehicle(vehicle_);
    s.last_rejection(last_rejection_);
    s.last_command_counter(last_command_counter_);  // echoed by the vehicle's onboard telemetry
    s.last_command_opcode(last_command_opcode_);
    if (s.mode_name().to_string() != last_mode_ && !last_mode_.empty()) {
      // A phase change is news for the operator (skyfed run prints it above the progress line).
      notice_ = "t=" + fmt_time(t) + " " + last_mode_ + " -> " + s.mode_name().to_string();
      if (s.waypoint() >= 0) notice_ += " (waypoint " + std::to_string(s.waypoint()) + ")";
    }
    last_mode_ = s.mode_name().to_string();

    msg::GuidanceDemand d;
    d.vehicle(vehicle_);
    d.roll_rad(demand.roll_rad);
    d.pitch_rad(demand.pitch_rad);
    d.heading_rad(demand.heading_rad);
    d.altitude_m(demand.altitude_m);
    demand_out_->write(d);
    status_out_->write(s);
    last_status_ = std::move(s);
  }

  std::string status_text() const override {
    if (last_mode_.empty()) return {};
    const msg::GuidanceStatus& s = last_status_;
    char text[96];
    std::snprintf(text, sizeof text, "%s wp %d, %.0f m to go, xte %.1f m, uplink %.0f s ago",
                  last_mode_.c_str(), s.waypoint(), s.distance_to_go_m(), s.cross_track_m(),
                  s.time_since_uplink_s());
    return text;
  }
  std::string take_notice() override { return std::exchange(notice_, std::string()); }
  std::string end_request() const override {
    return end_run_when_landed_ && last_mode_ == "landed" ? "mission complete: landed" : "";
  }

  std::string finish() override {
    std::ostringstream j;
    j << "{\"vehicle\": \"" << vehicle_ << "\", \"steps\": " << steps_
      << ", \"steps_without_nav\": " << steps_without_nav_ << ", \"frames\": " << frames_
      << ", \"packets\": " << packets_ << ", \"other_consumer_packets\": " << other_consumer_
      << ", \"accepted\": " << accepted_ << ", \"rejected\": " << rejected_ << ", \"rejections\": {";
    bool first = true;
    for (const auto& [why, n] : rejections_) {
      j << (first ? "" : ", ") << "\"" << why << "\": " << n;
      first = false;
    }
    j << "}, \"final_mode\": \"" << last_mode_ << "\"}";
    return j.str();
  }

 private:
  static Demand start_demand(const Plan& plan) {
    Demand d;
    d.altitude_m = plan.mission.home.ground_altitude_m;
    return d;
  }

  void reject(core::SimTimeNs t, const std::string& reason, const std::string& what) {
    ++rejected_;
    ++rejections_[reason];
    std::string text = fmt_time(t) + " " + what + ": " + reason;
    if (text.size() > kMaxRejectionText) text.resize(kMaxRejectionText);
    last_rejection_ = text;
    if (log_) log_->info("guidance '{}': uplink rejected at {}: {}", vehicle_, fmt_time(t), text);
  }

  void handle_frame(core::SimTimeNs t, const msg::RadioFrame& f) {
    const auto& payload = f.payload();
    const telemetry::SplitResult split = telemetry::split_packets(payload);
    if (!split.ok())
      reject(t, std::string(telemetry::to_string(split.rejection)),
             "frame " + std::to_string(f.frame_id()) + " @" + std::to_string(split.error_offset));
    for (const auto packet : split.packets) {
      ++packets_;
      const auto consumer = files_->dictionary.consumer_of_apid(apid_of(packet));
      if (consumer != telemetry::Consumer::kGuidance) {
        ++other_consumer_;  // the vehicle's commands (or telemetry) are not guidance's business
        continue;
      }
      const telemetry::Result<telemetry::Telecommand> r = receiver_->receive(packet);
      if (!r.ok()) {
        reject(t, std::string(telemetry::to_string(r.rejection)),
               "frame " + std::to_string(f.frame_id()));
        continue;
      }
      const telemetry::Telecommand& tc = *r.value;
      Command c;
      c.opcode = static_cast<Opcode>(tc.opcode());
      c.counter = tc.counter;
      c.args = tc.arguments;
      for (const auto& rec : tc.records) c.args.insert(c.args.end(), rec.begin(), rec.end());
      const RejectReason why = guidance_->handle_command(t, c, last_nav_);
      if (why != RejectReason::none) {
        reject(t, std::string(to_string(why)),
               std::string(to_string(c.opcode)) + " #" + std::to_string(c.counter));
        continue;
      }
      ++accepted_;
      last_accepted_ns_ = t;
      last_command_counter_ = tc.counter;
      last_command_opcode_ = tc.opcode();
    }
  }

  std::shared_ptr<spdlog::logger> log_;
  std::string vehicle_;
  std::optional<Guidance> guidance_;
  std::optional<TelemetryFiles> files_;
  std::optional<telemetry::CommandReceiver> receiver_;
  Demand start_;
  bool is_table_ = false;
  DemandTable table_;
  NavSolution last_nav_;
  bool started_ = false;
  std::optional<core::SimTimeNs> last_accepted_ns_;
  std::uint32_t last_command_counter_ = 0;  // of the last accepted command (0: none yet)
  std::uint16_t last_command_opcode_ = 0;
  std::string last_rejection_;
  std::string last_mode_;
  std::string notice_;
  msg::GuidanceStatus last_status_;  // the last one published (status_text)
  bool end_run_when_landed_ = false;
  std::uint64_t steps_ = 0, steps_without_nav_ = 0, frames_ = 0, packets_ = 0;
  std::uint64_t other_consumer_ = 0, accepted_ = 0, rejected_ = 0;
  std::map<std::string, std::uint64_t> rejections_;
  dds::Input<msg::NavSolution>* nav_in_ = nullptr;
  dds::EventInput<msg::RadioFrame>* uplink_in_ = nullptr;
  dds::Output<msg::GuidanceDemand>* demand_out_ = nullptr;
  dds::Output<msg::GuidanceStatus>* status_out_ = nullptr;
};

// ---- Test stand-ins ----

// `testing: {<federate name>: {...}}` of the scenario, if any.
std::optional<core::ConfigNode> testing_section(const dds::FederateConfig& cfg) {
  if (auto testing = cfg.scenario.find("testing")) return testing->find(cfg.name);
  return std::nullopt;
}

// "guidance_point_mass/<vehicle>": guidance::PointMass driven by the vehicle's GuidanceDemand
// (latest valid at t; none yet: hold attitude level, heading and altitude as they are),
// publishing a perfect NavSolution valid at t_end. Settings:
//   start_north_east_altitude_m: [0, 0, 0]   heading_deg: 0   wind_ne_mps: [0, 0]
class PointMassFederate : public dds::Federate {
 public:
  void configure(const dds::FederateConfig& cfg, dds::Ports& ports) override {
    vehicle_ = vehicle_of(cfg);
    Eigen::Vector3d start = Eigen::Vector3d::Zero();
    double heading_deg = 0.0;
    if (auto s = testing_section(cfg)) {
      s->allow_only({"start_north_east_altitude_m", "heading_deg", "wind_ne_mps"});
      if (auto p = s->find("start_north_east_altitude_m")) start = p->as_vec3();
      heading_deg = s->get_double("heading_deg", 0.0, -360.0, 360.0);
      if (auto w = s->find("wind_ne_mps")) {
        const auto v = w->as_doubles(2);
        wind_ne_mps_ = {v[0], v[1]};
      }
    }
    mass_.reset(start, heading_deg * kDegToRad);
    demand_in_ = &ports.input<msg::GuidanceDemand>(dds::topic::kGuidanceDemand);
    nav_out_ = &ports.output<msg::NavSolution>(dds::topic::kNavSolution);
  }

  void step(dds::StepContext& ctx) override {
    Demand d;
    if (auto m = demand_in_->latest(vehicle_, ctx.t_ns)) {
      d = {m->roll_rad(), m->pitch_rad(), m->heading_rad(), m->altitude_m()};
    } else {
      d.heading_rad = mass_.heading_rad();
      d.altitude_m = mass_.altitude_m();
    }
    mass_.step(d, wind_ne_mps_, core::to_seconds(ctx.t_end_ns - ctx.t_ns));
    const NavSolution n = mass_.nav();
    msg::NavSolution m;
    m.vehicle(vehicle_);
    for (int i = 0; i < 3; ++i) {
      m.position_ned_m()[i] = n.position_ned_m[i];
      m.velocity_ned_mps()[i] = n.velocity_ned_mps[i];
      m.attitude_rad()[i] = n.attitude_rad[i];
    }
    m.attitude_rad()[2] = n.heading_rad;
    m.yaw_rate_rps(0.0);
    m.altitude_m(n.altitude_m);
    m.valid(true);
    nav_out_->write(m);
  }

 private:
  std::string vehicle_;
  PointMass mass_;
  Eigen::Vector2d wind_ne_mps_ = Eigen::Vector2d::Zero();
  dds::Input<msg::GuidanceDemand>* demand_in_ = nullptr;
  dds::Output<msg::NavSolution>* nav_out_ = nullptr;
};

// "guidance_uplink_stub/<vehicle>": signs scripted telecommands with the scenario's telemetry
// dictionary and key and publishes each as one RadioFrame.uplink.rx frame valid (delivered) at
// its time. Settings:
//   commands: [{at: 5s, command: hold_here, args: [..], records: [[..], ..],
//               tamper: false,    # flip the last HMAC octet (fails authentication)
//               replay: false}]   # re-send the previous frame's bytes instead (stale counter)
//   heartbeat_period: 1s          # also a heartbeat at every multiple of it (after a scripted
//                                 # command at the same instant); counters follow time order
//   publish: rx                   # rx: delivered at its time; tx: handed to the radio at its
//                                 # time (RadioFrame.uplink.tx, the link federate delivers it)
class UplinkStub : public dds::Federate {
 public:
  void configure(const dds::FederateConfig& cfg, dds::Ports& ports) override {
    vehicle_ = vehicle_of(cfg);
    files_.emplace(load_telemetry(cfg.scenario));
    telemetry::CommandEncoder encoder(files_->dictionary, files_->key);
    auto s = testing_section(cfg);
    if (!s) cfg.scenario.at("testing").at(cfg.name);  // fails: the script is required
    s->allow_only({"commands", "heartbeat_period", "publish"});
    const bool tx = s->find("publish") && s->at("publish").as_enum({"rx", "tx"}) == "tx";
    // Scripted commands (nullopt: a heartbeat) merged in time order before signing.
    std::vector<std::pair<core::SimTimeNs, std::optional<core::ConfigNode>>> script;
    core::SimTimeNs last_at = 0;
    if (auto commands = s->find("commands"))
      for (const auto& c : commands->items()) {
        const core::SimTimeNs at = c.at("at").as_duration(1);
        if (at < last_at) c.at("at").fail("times in non-decreasing order");
        script.emplace_back(last_at = at, c);
      }
    if (auto hb = s->find("heartbeat_period")) {
      const core::SimTimeNs period = hb->as_duration(1);
      for (core::SimTimeNs at = period; at <= cfg.federation.duration_ns; at += period)
        script.emplace_back(at, std::nullopt);
      std::stable_sort(script.begin(), script.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; });
    }
    for (const auto& [at, entry] : script) {
      Scripted e;
      e.at_ns = at;
      if (!entry) {
        auto encoded = encoder.encode("heartbeat", {}, {});
        if (!encoded.ok()) s->at("heartbeat_period").fail("a dictionary with a heartbeat command");
        e.payload = *encoded.value;
        frames_.push_back(std::move(e));
        continue;
      }
      const core::ConfigNode& c = *entry;
      c.allow_only({"at", "command", "args", "records", "tamper", "replay"});
      if (c.get_bool("replay", false)) {
        if (frames_.empty()) c.at("replay").fail("a replay after at least one command");
        e.payload = frames_.back().payload;
      } else {
        std::vector<double> args;
        if (auto a = c.find("args")) args = a->as_doubles();
        std::vector<std::vector<double>> records;
        if (auto r = c.find("records"))
          for (const auto& rec : r->items()) records.push_back(rec.as_doubles());
        auto encoded = encoder.encode(c.at("command").as_string(), args, records);
        if (!encoded.ok())
          c.at("command").fail("a command the dictionary encodes (" +
                               std::string(telemetry::to_string(encoded.rejection)) + ": " +
                               encoded.detail + ")");
        e.payload = *encoded.value;
        if (c.get_bool("tamper", false)) e.payload.back() ^= 0x01;
      }
      if (e.payload.size() > kMaxPayloadBytes) c.fail("a command that fits one 4096-octet frame");
      frames_.push_back(std::move(e));
    }
    out_ = &ports.output<msg::RadioFrame>(tx ? dds::topic::kUplinkTx : dds::topic::kUplinkRx);
  }

  void step(dds::StepContext& ctx) override {
    while (next_ < frames_.size() && frames_[next_].at_ns <= ctx.t_end_ns) {
      const Scripted& e = frames_[next_++];
      if (e.at_ns <= ctx.t_ns) continue;  // before this federate's first step: cannot be sent
      msg::RadioFrame f;
      f.vehicle(vehicle_);
      f.frame_id(next_);
      f.priority(0);
      f.stored(false);
      f.offered_ns(e.at_ns);
      f.delivery_ns(e.at_ns);
      f.payload(std::vector<std::uint8_t>(e.payload.begin(), e.payload.end()));
      out_->write(f, e.at_ns);
      ++sent_;
    }
  }

  std::string finish() override { return "{\"frames_sent\": " + std::to_string(sent_) + "}"; }

 private:
  struct Scripted {
    core::SimTimeNs at_ns = 0;
    std::vector<std::uint8_t> payload;
  };
  std::string vehicle_;
  std::optional<TelemetryFiles> files_;
  std::vector<Scripted> frames_;
  std::size_t next_ = 0;
  std::uint64_t sent_ = 0;
  dds::Output<msg::RadioFrame>* out_ = nullptr;
};

}  // namespace

void register_guidance_federate() {
  dds::register_federate_type("guidance", [] { return std::make_unique<GuidanceFederate>(); },
                              "skyfed-guidance");
  dds::register_federate_type("guidance_point_mass",
                              [] { return std::make_unique<PointMassFederate>(); },
                              "skyfed-guidance");
  dds::register_federate_type("guidance_uplink_stub",
                              [] { return std::make_unique<UplinkStub>(); }, "skyfed-guidance");
}

}  // namespace skyfed::guidance
