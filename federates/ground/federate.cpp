// The ground-station federate (issue 8; docs/ground.md "The federate" and "Pieces and how the
// federate uses them"): each step it feeds the downlink frames the link delivered (valid <= t, in
// (valid, source, seq) order, ground receive time = delivery_ns) to GroundStation, submits the
// scenario's scripted operator commands that are due, ticks the station (which signs telecommands
// and heartbeats onto RadioFrame.uplink.tx) and, at most web_update_hz times per wall second,
// pushes the state to the web page with the instructor's truth (VehicleState, LinkStats).
#include "ground/federate.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>

#include "dds/registry.h"
#include "ground/ground_config.h"
#include "ground/ground_station.h"
#include "ground/telemetry_adapter.h"
#include "ground/udp_bridge.h"
#include "ground/web_server.h"
#include "telemetry/command.h"

namespace skyfed::ground {
namespace {

constexpr std::size_t kMaxVehicleName = 63;      // RadioFrame.vehicle is string<64>
constexpr std::size_t kCommandHistory = 100000;  // kept in memory, for the statistics
constexpr double kRadToDeg = 57.29577951308232;

// `ground/<vehicle>`, or `ground` for the only entry of `vehicles:`.
std::string vehicle_of(const dds::FederateConfig& cfg) {
  if (cfg.name.find('/') != std::string::npos) {  // (instance = the name when there is no '/')
    if (cfg.instance.empty() || cfg.instance.size() > kMaxVehicleName)
      cfg.scenario.at("federates").at(cfg.name).fail("a vehicle name of 1 to 63 characters");
    return cfg.instance;
  }
  const core::ConfigNode vehicles = cfg.scenario.at("vehicles");
  const auto entries = vehicles.entries();
  if (entries.size() != 1)
    cfg.scenario.at("federates")
        .at(cfg.name)
        .fail("'ground/<vehicle>' when `vehicles:` does not have exactly one entry");
  return entries.front().first;
}

// The scenario's top-level `telemetry:` section: dictionary and key_file (paths relative to the
// scenario file); its other keys belong to the onboard side.
struct TelemetryFiles {
  telemetry::Dictionary dictionary;
  telemetry::HmacKey key;
};
std::unique_ptr<TelemetryFiles> load_telemetry_files(const core::ConfigNode& scenario) {
  const core::ConfigNode t = scenario.at("telemetry");
  if (!t.is_map()) t.fail("a mapping with dictionary and key_file");
  return std::make_unique<TelemetryFiles>(
      TelemetryFiles{telemetry::Dictionary::load_file(t.at("dictionary").as_existing_path()),
                     telemetry::HmacKey::load_file(t.at("key_file").as_existing_path())});
}

bool has_property(const telemetry::Dictionary& d, const std::string& name) {
  for (const auto& p : d.properties())
    if (p == name) return true;
  return false;
}

class GroundFederate : public dds::Federate {
 public:
  ~GroundFederate() override {
    if (web_) web_->stop();
  }

  void configure(const dds::FederateConfig& cfg, dds::Ports& ports) override {
    log_ = cfg.log;
    vehicle_ = vehicle_of(cfg);
    const auto section = cfg.scenario.find("ground");
    settings_ = load_ground_settings(
        section ? *section : core::ConfigNode::load_string("{}", cfg.scenario.file()));
    files_ = load_telemetry_files(cfg.scenario);
    const telemetry::Dictionary& dict = files_->dictionary;
    CommandDictionary commands = command_dictionary(dict);
    for (const ScriptedCommand& sc : settings_.commands) {
      std::string error;
      if (!commands.validate(OperatorCommand{sc.name, sc.args, "script"}, &error))
        sc.node->at("command").fail("a command the dictionary accepts (" + error + ")");
    }
    for (const auto& p : settings_.plots)
      if (!has_property(dict, p))
        section->at("plots").fail("telemetry parameters of the dictionary (no '" + p + "')");

    downlink_in_ = &ports.events<msg::RadioFrame>(dds::topic::kDownlinkRx);
    vehicle_in_ = &ports.input<msg::VehicleState>(dds::topic::kVehicleState);
    link_stats_in_ = &ports.events<msg::LinkStats>(dds::topic::kLinkStats);
    uplink_out_ = &ports.output<msg::RadioFrame>(dds::topic::kUplinkTx);
    if (cfg.validate_only) return;

    GroundStationConfig gc;
    gc.state.packets = packet_definitions(dict);
    gc.state.limits = limit_definitions(dict);
    gc.state.stale_factor = settings_.stale_factor;
    gc.state.los_timeout_ns = settings_.los_timeout_ns;
    gc.state.history_capacity = static_cast<std::size_t>(settings_.history_samples);
    gc.commands = commands;
    gc.commander.heartbeat_period_ns = settings_.heartbeat_period_ns;
    gc.commander.verify_timeout_ns = settings_.command_verify_timeout_ns;
    gc.commander.history_capacity = kCommandHistory;
    archive_path_ = settings_.archive_path;
    if (!cfg.run_dir.empty() && std::filesystem::path(archive_path_).is_relative())
      archive_path_ = (std::filesystem::path(cfg.run_dir) / archive_path_).string();
    gc.archive = ArchiveConfig{archive_path_, settings_.archive_batch_packets,
                               settings_.archive_batch_time_ns};
    station_.emplace(std::move(gc));
    encoder_.emplace(dict, files_->key, 1);
    station_->commander().set_sink(make_telecommand_sink(
        *encoder_, [this](std::vector<std::uint8_t> bytes) { send_uplink(std::move(bytes)); }));

    if (settings_.udp_bridge.enabled) {
      bridge_ = std::make_unique<UdpBridge>(settings_.udp_bridge, [this](const OperatorCommand& c) {
        return station_->commander().submit(c);
      });
      log_->info("ground: UDP bridge forwards to {}:{}, listens on {}:{}",
                 settings_.udp_bridge.forward.host, settings_.udp_bridge.forward.port,
                 settings_.udp_bridge.listen.host, bridge_->listen_port());
    }
    const bool realtime = cfg.federation.pacing == core::Pacing::kRealtime;
    if (settings_.web == WebMode::kOn || (settings_.web == WebMode::kAuto && realtime))
      start_web(dict, commands, cfg);
    web_interval_ =
        std::chrono::nanoseconds(static_cast<std::int64_t>(1e9 / settings_.web_update_hz));
    log_->info("ground '{}': dictionary '{}', archive {}, {} scripted commands, web {}", vehicle_,
               dict.name(), archive_path_, settings_.commands.size(), web_ ? "on" : "off");
  }

  void step(dds::StepContext& ctx) override {
    const core::SimTimeNs t = ctx.t_ns;
    step_ctx_ = &ctx;
    std::lock_guard lock(mutex_);  // the HTTP thread's alarm acknowledgements touch the state
    for (const msg::RadioFrame& f : downlink_in_->take_until(t)) {
      if (f.vehicle().to_string() != vehicle_) {
        ++frames_other_vehicle_;
        continue;
      }
      ++frames_;
      frame_bytes_ += f.payload().size();
      const FrameContents c = decode_frame(files_->dictionary, f.payload(), f.delivery_ns());
      for (const auto& p : c.packets) {
        station_->on_packet(p);
        if (bridge_) bridge_->forward(p.raw);
      }
      for (const auto& r : c.rejected) {
        station_->on_rejected_frame(r);
        ++rejected_[r.reason.substr(0, r.reason.find(':'))];
      }
    }
    for (const msg::LinkStats& s : link_stats_in_->take_until(t))
      if (s.vehicle().to_string() == vehicle_) link_stats_[s.direction() == 0 ? 0 : 1] = s;
    if (!ctx.final_step) {
      while (next_script_ < settings_.commands.size() &&
             settings_.commands[next_script_].at_ns <= t) {
        const ScriptedCommand& sc = settings_.commands[next_script_++];
        const SubmitResult r = station_->commander().submit({sc.name, sc.args, "script"});
        log_->info("ground: scripted command {} at {} (due {}): {}", sc.name,
                   core::format_duration(t), core::format_duration(sc.at_ns),
                   r.ok ? "queued as #" + std::to_string(r.command_id) : r.error);
      }
      station_->tick(t);  // sends the queue and a due heartbeat, valid at t_end
    } else {
      station_->state().tick(t);  // drain step: nothing can be sent any more
    }
    count_new_events();
    {
      const LinkStatus l = station_->state().link();
      if (l.ever_acquired && l.signal != last_signal_)
        notice_ = "t=" + core::format_duration(t) + (l.signal ? " AOS" : " LOS") + " at the ground";
      last_signal_ = l.signal;
    }
    if (web_) {
      const auto now = std::chrono::steady_clock::now();
      if (ctx.final_step || web_updates_ == 0 || now - last_web_update_ >= web_interval_) {
        last_web_update_ = now;
        ++web_updates_;
        web_->set_truth(truth(t));
        web_->update(station_->state(), station_->commander());
      }
    }
    step_ctx_ = nullptr;
  }

  bool wants_final_step() const override { return true; }
  std::string status_text() const override {
    if (!station_) return {};
    std::lock_guard lock(mutex_);  // the HTTP thread's acknowledgements touch the alarms
    const LinkStatus l = station_->state().link();
    char text[96];
    std::snprintf(text, sizeof text, "%s %.1f kbit/s, %lld pkts (%lld stored, %lld missing), %zu alarms",
                  !l.ever_acquired ? "no signal yet" : l.signal ? "AOS" : "LOS",
                  l.rx_rate_bps / 1000.0, static_cast<long long>(l.packets),
                  static_cast<long long>(l.packets_stored),
                  static_cast<long long>(l.packets_missing), station_->state().alarms().size());
    return text;
  }
  std::string take_notice() override { return std::exchange(notice_, std::string()); }

  std::string finish() override {
    std::lock_guard lock(mutex_);
    if (!station_) return "{}";
    count_new_events();
    station_->close();  // commits the open batch: a SIGINT/SIGTERM loses nothing
    if (web_) web_->update(station_->state(), station_->commander());
    nlohmann::json j;
    j["vehicle"] = vehicle_;
    j["frames"] = frames_;
    j["frame_bytes"] = frame_bytes_;
    j["frames_other_vehicle"] = frames_other_vehicle_;
    ArchiveReader reader(archive_path_);
    nlohmann::json per_apid = nlohmann::json::object();
    std::int64_t received = 0;
    for (const auto& [apid, s] : station_->state().streams()) {
      const SeqCounters& c = s.counters;
      received += c.received_realtime + c.received_stored;
      per_apid[s.definition.name.empty() ? std::to_string(apid) : s.definition.name] = {
          {"apid", apid},
          {"received_realtime", c.received_realtime},
          {"received_stored", c.received_stored},
          {"archived", reader.packet_count(apid)},
          {"duplicates", c.duplicates},
          {"gaps", c.gaps},
          {"missing", c.missing},
          {"missing_total", c.missing_total}};
    }
    j["packets"] = per_apid;
    j["packets_received"] = received;
    j["packets_archived"] = reader.packet_count();
    j["bad_frames_archived"] = reader.bad_frame_count();
    j["rejected"] = rejected_;
    j["events"] = events_by_kind_;
    const LinkStatus link = station_->state().link();
    j["los_count"] = link.los_count;
    j["aos_count"] = events_by_kind_.count("aos") ? events_by_kind_.at("aos") : 0;
    std::map<std::string, std::int64_t> cmd;
    for (const auto& h : station_->commander().history(true)) {
      const std::string who = h.heartbeat ? "heartbeats_" : "commands_";
      if (h.state != CommandState::kQueued) ++cmd[who + "sent"];  // sent, then verified
      if (h.state == CommandState::kAccepted) ++cmd[who + "accepted"];
      if (h.state == CommandState::kRejected)
        ++cmd[who + (h.detail.rfind("no echo", 0) == 0 ? "timed_out" : "refused")];
      if (h.state == CommandState::kSent) ++cmd[who + "unverified"];
    }
    cmd["scripted"] = static_cast<std::int64_t>(next_script_);
    j["commands"] = cmd;
    j["uplink_frames"] = uplink_out_->count();
    j["web_updates"] = web_updates_;
    if (web_) web_->stop();
    log_->info("ground: {} frames, {} packets archived, {} bad frames, LOS {} times", frames_,
               reader.packet_count(), reader.bad_frame_count(), link.los_count);
    return j.dump();
  }

 private:
  void start_web(const telemetry::Dictionary& dict, const CommandDictionary& commands,
                 const dds::FederateConfig& cfg) {
    WebServerConfig wc;
    wc.bind_host = settings_.http.host;
    wc.port = settings_.http.port;
    wc.asset_dir = settings_.web_assets;
    wc.history_samples = static_cast<std::size_t>(settings_.history_samples);
    wc.title = "skyfed ground station: " + vehicle_ + " (" + cfg.federation.name + ")";
    wc.default_plots = settings_.plots;
    if (wc.default_plots.empty())
      for (const char* p : {"body/altitude_m", "guidance/mode", "body/phi_rad"})
        if (has_property(dict, p)) wc.default_plots.push_back(p);
    if (has_property(dict, "body/x_m")) {  // the SPRITE dictionary's names (docs/ground.md)
      wc.track = {"body/x_m",       "body/y_m",     "body/altitude_m", "body/phi_rad",
                  "body/theta_rad", "body/psi_rad", kRadToDeg};
    }
    web_ = std::make_unique<WebServer>(wc);
    web_->set_command_dictionary(commands);
    web_->set_command_handler(
        [this](const OperatorCommand& c) { return station_->commander().submit(c); });
    web_->set_ack_handler([this](const std::string& source) {
      std::lock_guard lock(mutex_);
      if (source == "*") {
        station_->state().acknowledge_all();
        return true;
      }
      return station_->state().acknowledge(source);
    });
    web_->start();
    const std::string line = "open " + web_->url() + "  command token " + web_->token();
    std::cout << line << std::endl;
    log_->info("{}", line);
    notice_ = "ground station " + line;  // shown by skyfed run above its progress line
  }

  void send_uplink(std::vector<std::uint8_t> bytes) {
    msg::RadioFrame f;
    f.vehicle(vehicle_);
    f.frame_id(uplink_out_->count() + 1);
    f.priority(0);
    f.stored(false);
    f.offered_ns(step_ctx_ ? step_ctx_->t_end_ns : 0);
    f.delivery_ns(0);
    f.payload(std::move(bytes));
    uplink_out_->write(f);
  }

  void count_new_events() {
    const auto& events = station_->state().events();
    std::int64_t newest = last_event_id_;
    for (auto it = events.rbegin(); it != events.rend() && it->id > last_event_id_; ++it) {
      ++events_by_kind_[to_string(it->kind)];
      newest = std::max(newest, it->id);
    }
    last_event_id_ = newest;
  }

  // The instructor view: truth under the telemetry parameters' names, and the link's statistics.
  nlohmann::json truth(core::SimTimeNs t) {
    nlohmann::json j = {{"label", "TRUTH (instructor)"}};
    if (auto v = vehicle_in_->latest(vehicle_, t)) {
      j["body/x_m"] = v->position_ned_m()[0];
      j["body/y_m"] = v->position_ned_m()[1];
      j["body/altitude_m"] = v->altitude_m();
      j["body/vn_mps"] = v->velocity_ned_mps()[0];
      j["body/ve_mps"] = v->velocity_ned_mps()[1];
      j["body/vd_mps"] = v->velocity_ned_mps()[2];
      j["body/phi_rad"] = v->attitude_rad()[0];
      j["body/theta_rad"] = v->attitude_rad()[1];
      j["body/psi_rad"] = v->attitude_rad()[2];
      j["air/airspeed_mps"] = v->airspeed_mps();
    }
    for (int d = 0; d < 2; ++d) {
      if (!link_stats_[d]) continue;
      const msg::LinkStats& s = *link_stats_[d];
      const std::string p = d == 0 ? "link/downlink/" : "link/uplink/";
      j[p + "delivered_frames"] = s.delivered_frames();
      j[p + "dropped_frames"] = s.dropped_queue_frames() + s.dropped_loss_frames() +
                                s.dropped_silence_frames() + s.dropped_los_frames();
      j[p + "queued_frames"] = s.queued_frames();
      j[p + "silence"] = s.silence();
      j[p + "range_m"] = s.range_m();
    }
    return j;
  }

  std::shared_ptr<spdlog::logger> log_;
  std::string vehicle_;
  std::string notice_;  // operator notices (dds::Federate::take_notice)
  bool last_signal_ = false;
  GroundSettings settings_;
  std::unique_ptr<TelemetryFiles> files_;  // outlives station, encoder and decoded packets
  std::optional<GroundStation> station_;
  std::optional<telemetry::CommandEncoder> encoder_;
  std::unique_ptr<UdpBridge> bridge_;
  std::unique_ptr<WebServer> web_;
  std::string archive_path_;
  mutable std::mutex mutex_;
  const dds::StepContext* step_ctx_ = nullptr;
  std::size_t next_script_ = 0;
  std::optional<msg::LinkStats> link_stats_[2];
  std::chrono::nanoseconds web_interval_{100'000'000};
  std::chrono::steady_clock::time_point last_web_update_{};
  std::uint64_t web_updates_ = 0;
  std::uint64_t frames_ = 0, frame_bytes_ = 0, frames_other_vehicle_ = 0;
  std::map<std::string, std::int64_t> rejected_, events_by_kind_;
  std::int64_t last_event_id_ = 0;
  dds::EventInput<msg::RadioFrame>* downlink_in_ = nullptr;
  dds::Input<msg::VehicleState>* vehicle_in_ = nullptr;
  dds::EventInput<msg::LinkStats>* link_stats_in_ = nullptr;
  dds::Output<msg::RadioFrame>* uplink_out_ = nullptr;
};

}  // namespace

void register_ground_federate() {
  dds::register_federate_type(
      "ground", [] { return std::make_unique<GroundFederate>(); }, "skyfed-ground");
}

}  // namespace skyfed::ground
