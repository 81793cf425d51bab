// "telemetry_source/<vehicle>": a stand-in for the vehicle's onboard telemetry side, for the ground
// federate's tests (docs/ground.md "The federate"): encodes the dictionary's packets (scenario
// `telemetry:` section) with skyfed_telemetry's TelemetryEncoder from a synthetic signal, one
// packet per RadioFrame.downlink.tx frame, and echoes authenticated uplink commands.
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>

#include "core/rng.h"
#include "dds/registry.h"
#include "telemetry/command.h"
#include "testfed/testfed.h"

namespace skyfed::testfed {
namespace {

// Frame ids: APID in the high 32 bits, the packet's index in its stream (0, 1, ...) below, so a
// test can tell from the recorder which packet a lost frame carried. Injected frames use 0xFFFF.
constexpr std::uint64_t kInjectedTag = 0xFFFF;
std::uint64_t frame_id(std::uint64_t tag, std::uint64_t n) { return (tag << 32) | n; }

// Settings, in `testing: {telemetry_source/<vehicle>: {...}}`:
//   packets: [nav, onboard]    names of dictionary packets (default: all); packet n (from 1) of
//                              a packet with period P has onboard time n*P and is offered then
//   until: 10s                 no packet at or after this time (default: never)
//   inject: [{at: 2s, kind: garbage, bytes: 40}, {at: 3s, kind: truncated, packet: nav}]
//                              garbage: seeded random bytes with version bits 111 (bad_version);
//                              truncated: the first half of a packet (bad_length), from an
//                              encoder of its own so the stream's sequence counts have no gap
//   echo_commands: true        authenticate RadioFrame.uplink.rx telecommands (CommandReceiver)
//                              and echo the last accepted counter and opcode in tm/*
// Signal (engineering units, t in s): with a NavSolution of the vehicle valid at the step start
// (e.g. from guidance_point_mass) body/x_m, y_m, altitude_m, phi/theta/psi_rad and vn/ve/vd_mps
// are its values, else body/x_m = 40 sin(0.15 t), body/y_m = 40 (1 - cos(0.15 t)),
// body/altitude_m = 20 + 2 sin(0.5 t); guidance/* from the latest GuidanceStatus when there is
// one; tm/last_command_* = the echo; every other field i of a packet 0.1 (1 + sin(t + i)) (small
// and non-negative: inside every SPRITE wire range).
class TelemetrySource : public dds::Federate {
 public:
  void configure(const dds::FederateConfig& cfg, dds::Ports& ports) override {
    vehicle_ = cfg.instance;
    if (vehicle_.empty() || vehicle_.size() > 63)
      cfg.scenario.at("federates").at(cfg.name).fail("'telemetry_source/<vehicle>'");
    const core::ConfigNode t = cfg.scenario.at("telemetry");
    dictionary_.emplace(telemetry::Dictionary::load_file(t.at("dictionary").as_existing_path()));
    encoder_.emplace(*dictionary_);
    spare_encoder_.emplace(*dictionary_);
    const auto testing = cfg.scenario.find("testing");
    const auto s = testing ? testing->find(cfg.name) : std::nullopt;
    bool echo = true;
    if (s) {
      s->allow_only({"packets", "until", "inject", "echo_commands"});
      if (auto p = s->find("packets")) {
        for (const auto& name : p->items()) {
          const telemetry::PacketSpec* spec = dictionary_->find_packet(name.as_string());
          if (!spec) name.fail("a packet name of the dictionary");
          streams_.push_back({spec});
        }
      }
      until_ns_ = s->get_duration("until", until_ns_, 1);
      if (auto inj = s->find("inject")) {
        for (const auto& i : inj->items()) {
          i.allow_only({"at", "kind", "bytes", "packet"});
          Injection x;
          x.at_ns = i.at("at").as_duration(1);
          x.truncated = i.at("kind").as_enum({"garbage", "truncated"}) == "truncated";
          x.bytes = static_cast<std::size_t>(i.get_int("bytes", 40, 1, 4096));
          const std::string packet = i.get_string("packet", dictionary_->packets().front().name);
          x.spec = dictionary_->find_packet(packet);
          if (!x.spec) i.at("packet").fail("a packet name of the dictionary");
          injections_.emplace(x.at_ns, x);
        }
      }
      echo = s->get_bool("echo_commands", true);
    }
    if (streams_.empty())
      for (const auto& spec : dictionary_->packets()) streams_.push_back({&spec});
    garbage_rng_.emplace(cfg.federation.seed, "telemetry_source/" + vehicle_ + "/garbage");
    if (echo) {
      receiver_.emplace(*dictionary_,
                        telemetry::HmacKey::load_file(t.at("key_file").as_existing_path()));
      uplink_in_ = &ports.events<msg::RadioFrame>(dds::topic::kUplinkRx);
    }
    nav_in_ = &ports.input<msg::NavSolution>(dds::topic::kNavSolution);
    status_in_ = &ports.input<msg::GuidanceStatus>(dds::topic::kGuidanceStatus);
    out_ = &ports.output<msg::RadioFrame>(dds::topic::kDownlinkTx);
  }

  void step(dds::StepContext& ctx) override {
    if (uplink_in_) {
      for (const msg::RadioFrame& f : uplink_in_->take_until(ctx.t_ns)) {
        if (f.vehicle().to_string() != vehicle_) continue;
        for (const auto packet : telemetry::split_packets(f.payload()).packets) {
          const auto r = receiver_->receive(packet);
          if (!r.ok()) {
            ++commands_rejected_;
            continue;
          }
          ++commands_accepted_;
          last_opcode_ = r.value->opcode();
        }
      }
    }
    nav_ = nav_in_->latest(vehicle_, ctx.t_ns);
    status_ = status_in_->latest(vehicle_, ctx.t_ns);
    // Every packet instant in (t, t_end], merged in time order (ties: stream order), then the
    // injections due in the same interval.
    std::multimap<core::SimTimeNs, std::size_t> due;
    for (std::size_t i = 0; i < streams_.size(); ++i) {
      Stream& s = streams_[i];
      for (;;) {
        const core::SimTimeNs at = static_cast<core::SimTimeNs>(s.sent + 1) * s.spec->period_ns;
        if (at > ctx.t_end_ns || at >= until_ns_) break;
        if (at > ctx.t_ns) due.emplace(at, i);
        ++s.sent;
      }
    }
    for (const auto& [at, i] : due) {
      Stream& s = streams_[i];
      const std::vector<double> values = signal(*s.spec, at);
      send(encoder_->encode(*s.spec, values, at), at, frame_id(s.spec->apid, s.sent_frames++),
           s.spec->priority);
    }
    for (auto it = injections_.upper_bound(ctx.t_ns);
         it != injections_.end() && it->first <= ctx.t_end_ns; ++it) {
      const Injection& x = it->second;
      std::vector<std::uint8_t> bytes;
      if (x.truncated) {
        bytes = spare_encoder_->encode(*x.spec, signal(*x.spec, x.at_ns), x.at_ns);
        bytes.resize(bytes.size() / 2);
        ++truncated_;
      } else {
        bytes.resize(x.bytes);
        for (auto& b : bytes) b = static_cast<std::uint8_t>(garbage_rng_->next_u64() & 0xff);
        bytes[0] = static_cast<std::uint8_t>(0xE0 | (bytes[0] & 0x1F));  // version 111
        ++garbage_;
      }
      send(std::move(bytes), x.at_ns, frame_id(kInjectedTag, injected_++), 0);
    }
  }

  std::string finish() override {
    std::ostringstream j;
    j << "{\"vehicle\": \"" << vehicle_ << "\", \"packets\": {";
    for (std::size_t i = 0; i < streams_.size(); ++i)
      j << (i ? ", " : "") << "\"" << streams_[i].spec->name << "\": " << streams_[i].sent_frames;
    j << "}, \"garbage_frames\": " << garbage_ << ", \"truncated_frames\": " << truncated_
      << ", \"commands_accepted\": " << commands_accepted_
      << ", \"commands_rejected\": " << commands_rejected_ << "}";
    return j.str();
  }

 private:
  struct Stream {
    const telemetry::PacketSpec* spec = nullptr;
    std::uint64_t sent = 0;         // instants passed
    std::uint64_t sent_frames = 0;  // frames written
  };
  struct Injection {
    core::SimTimeNs at_ns = 0;
    bool truncated = false;
    std::size_t bytes = 0;
    const telemetry::PacketSpec* spec = nullptr;
  };

  std::vector<double> signal(const telemetry::PacketSpec& spec, core::SimTimeNs at) const {
    const double t = core::to_seconds(at);
    std::vector<double> v;
    for (std::size_t i = 0; i < spec.fields.size(); ++i) {
      const std::string& p = spec.fields[i].property;
      if (auto x = from_inputs(p)) {
        v.push_back(*x);
      } else if (p == "body/x_m") {
        v.push_back(40.0 * std::sin(0.15 * t));
      } else if (p == "body/y_m") {
        v.push_back(40.0 * (1.0 - std::cos(0.15 * t)));
      } else if (p == "body/altitude_m") {
        v.push_back(20.0 + 2.0 * std::sin(0.5 * t));
      } else if (p == "tm/last_command_counter") {
        v.push_back(receiver_ ? static_cast<double>(receiver_->last_counter()) : 0.0);
      } else if (p == "tm/last_command_opcode") {
        v.push_back(static_cast<double>(last_opcode_));
      } else {
        v.push_back(0.1 * (1.0 + std::sin(t + static_cast<double>(i))));
      }
    }
    return v;
  }

  std::optional<double> from_inputs(const std::string& p) const {
    if (nav_ && nav_->valid()) {
      const auto& n = *nav_;
      if (p == "body/x_m") return n.position_ned_m()[0];
      if (p == "body/y_m") return n.position_ned_m()[1];
      if (p == "body/altitude_m") return n.altitude_m();
      if (p == "body/vn_mps") return n.velocity_ned_mps()[0];
      if (p == "body/ve_mps") return n.velocity_ned_mps()[1];
      if (p == "body/vd_mps") return n.velocity_ned_mps()[2];
      if (p == "body/phi_rad") return n.attitude_rad()[0];
      if (p == "body/theta_rad") return n.attitude_rad()[1];
      if (p == "body/psi_rad") return std::remainder(n.attitude_rad()[2], 2.0 * M_PI);  // (-pi, pi]
    }
    if (status_) {
      const auto& g = *status_;
      if (p == "guidance/mode") return g.mode();
      if (p == "guidance/waypoint") return g.waypoint();
      if (p == "guidance/cross_track_m") return g.cross_track_m();
      if (p == "guidance/distance_to_go_m") return g.distance_to_go_m();
      if (p == "guidance/time_since_uplink_s") return g.time_since_uplink_s();
    }
    return std::nullopt;
  }

  void send(std::vector<std::uint8_t> bytes, core::SimTimeNs at, std::uint64_t id, int priority) {
    msg::RadioFrame f;
    f.vehicle(vehicle_);
    f.frame_id(id);
    f.priority(static_cast<std::uint8_t>(priority));
    f.stored(false);
    f.offered_ns(at);
    f.delivery_ns(0);
    f.payload(std::move(bytes));
    out_->write(f, at);
  }

  std::string vehicle_;
  std::optional<telemetry::Dictionary> dictionary_;  // outlives the encoders and the receiver
  std::optional<telemetry::TelemetryEncoder> encoder_, spare_encoder_;
  std::optional<telemetry::CommandReceiver> receiver_;
  std::optional<core::Rng> garbage_rng_;
  std::vector<Stream> streams_;
  std::multimap<core::SimTimeNs, Injection> injections_;
  core::SimTimeNs until_ns_ = std::numeric_limits<core::SimTimeNs>::max();
  std::uint64_t injected_ = 0, garbage_ = 0, truncated_ = 0;
  std::uint64_t commands_accepted_ = 0, commands_rejected_ = 0;
  std::uint16_t last_opcode_ = 0;
  std::optional<msg::NavSolution> nav_;
  std::optional<msg::GuidanceStatus> status_;
  dds::Input<msg::NavSolution>* nav_in_ = nullptr;
  dds::Input<msg::GuidanceStatus>* status_in_ = nullptr;
  dds::EventInput<msg::RadioFrame>* uplink_in_ = nullptr;
  dds::Output<msg::RadioFrame>* out_ = nullptr;
};

}  // namespace

void register_telemetry_source() {
  dds::register_federate_type(
      "telemetry_source", [] { return std::make_unique<TelemetrySource>(); }, "skyfed-testfed");
}

}  // namespace skyfed::testfed
