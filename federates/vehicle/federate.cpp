// The vehicle federate: scenario section, environment and demand inputs, truth and navigation
// outputs around Vehicle::advance_to (federate.h; issue 3 item 5; docs/dynamics.md
// "The vehicle federate").
#include "vehicle/federate.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "dds/registry.h"
#include "telemetry/command.h"
#include "vehicle/dynamics/scripted_forces.h"
#ifdef SKYFED_HAVE_SPRITE
#include "vehicle/models/sprite/register.h"
#endif

namespace skyfed::vehicle {
namespace {

const char* const kDemandNames[4] = {"demand/roll_rad", "demand/pitch_rad", "demand/heading_rad",
                                     "demand/altitude_m"};
const char* const kSensorNames[5] = {"sensors/roll_rad", "sensors/pitch_rad",
                                     "sensors/heading_rad", "sensors/yaw_rate_rps",
                                     "sensors/altitude_m"};

void put(std::array<double, 3>& dst, const Eigen::Vector3d& v) { dst = {v[0], v[1], v[2]}; }

constexpr std::size_t kMaxFramePayloadBytes = 4096;  // RadioFrame.payload is sequence<octet, 4096>

}  // namespace

void VehicleFederate::UsedSamples::see(const msg::SampleHeader& h) {
  if (distinct > 0 && h.seq() == seq && h.source().to_string() == source) return;
  ++distinct;
  seq = h.seq();
  source = h.source().to_string();
}

void VehicleFederate::configure(const dds::FederateConfig& cfg, dds::Ports& ports) {
  register_dynamics_components();
#ifdef SKYFED_HAVE_SPRITE
  sprite::register_sprite_components();
#endif
  name_ = cfg.instance;
  if (name_.empty())
    cfg.scenario.at("federates").at(cfg.name).fail("a vehicle federate named vehicle/<vehicle name>");
  const core::ConfigNode vehicles = cfg.scenario.at("vehicles");
  if (!vehicles.is_map()) vehicles.fail("a mapping of vehicle names to {model, initial}");
  const core::ConfigNode section = vehicles.at(name_);
  if (!section.is_map()) section.fail("a mapping {model, initial}");
  section.allow_only({"model", "initial"});
  model_ = section.at("model").as_existing_path();
  vehicle_ = Vehicle::load(model_);  // ConfigError naming the model file's line and key
  if (auto initial = section.find("initial")) vehicle_->set_initial(*initial);

  PropertyRegistry& props = vehicle_->properties();
  for (std::size_t i = 0; i < demand_.size(); ++i) {
    const PropertyRegistry::Entry* e = props.find(kDemandNames[i]);
    demand_[i] = e ? e->writable : nullptr;
  }
  for (std::size_t i = 0; i < sensed_.size(); ++i) {
    const PropertyRegistry::Entry* e = props.find(kSensorNames[i]);
    sensed_[i] = e ? e->value : nullptr;
  }
  altitude_m_ = props.at("body/altitude_m").value;
  if (auto t = cfg.scenario.find("telemetry")) configure_telemetry(cfg, *t, ports);

  environment_in_ = &ports.input<msg::EnvironmentSample>(dds::topic::kEnvironmentSample);
  demand_in_ = &ports.input<msg::GuidanceDemand>(dds::topic::kGuidanceDemand);
  state_out_ = &ports.output<msg::VehicleState>(dds::topic::kVehicleState);
  nav_out_ = &ports.output<msg::NavSolution>(dds::topic::kNavSolution);
  if (cfg.log)
    cfg.log->info("vehicle '{}': model {} ('{}'), {} components, {} states, demand inputs {}, "
                  "sensed channels {}",
                  name_, model_, vehicle_->name(), vehicle_->component_count(),
                  vehicle_->state().size(),
                  std::count_if(demand_.begin(), demand_.end(), [](auto* p) { return p; }),
                  std::count_if(sensed_.begin(), sensed_.end(), [](auto* p) { return p; }));
}

void VehicleFederate::configure_telemetry(const dds::FederateConfig& cfg,
                                          const core::ConfigNode& section, dds::Ports& ports) {
  // Other keys of `telemetry:` belong to other federates (guidance, ground): only ours are read.
  if (!section.is_map()) section.fail("a mapping with dictionary and key_file");
  const std::string dictionary_path = section.at("dictionary").as_existing_path();
  dictionary_.emplace(telemetry::Dictionary::load_file(dictionary_path));
  for (const telemetry::PacketSpec& p : dictionary_->packets())
    if (p.packet_bytes() > kMaxFramePayloadBytes)
      section.at("dictionary")
          .fail("a dictionary whose packets fit one RadioFrame (4096 octets; '" + p.name +
                "' has " + std::to_string(p.packet_bytes()) + ")");
  telemetry::HmacKey key = telemetry::HmacKey::load_file(section.at("key_file").as_existing_path());
  const OnboardConfig config = OnboardConfig::parse(cfg.scenario, section.find("onboard"));
  onboard_ = std::make_unique<OnboardTelemetry>(*dictionary_, dictionary_path, std::move(key),
                                                config, vehicle_->properties());
  radio_in_ = &ports.events<msg::RadioStatus>(dds::topic::kRadioStatus);
  uplink_in_ = &ports.events<msg::RadioFrame>(dds::topic::kUplinkRx);
  guidance_in_ = &ports.input<msg::GuidanceStatus>(dds::topic::kGuidanceStatus);
  downlink_out_ = &ports.output<msg::RadioFrame>(dds::topic::kDownlinkTx);
  if (cfg.log)
    cfg.log->info("vehicle '{}': onboard telemetry from {} ({} packets), downlink {} bit/s, "
                  "playback share {}, store {} B",
                  name_, dictionary_path, dictionary_->packets().size(), config.downlink_rate_bps,
                  config.playback_share, config.store_capacity_bytes);
}

void VehicleFederate::read_telemetry_inputs(core::SimTimeNs t) {
  // RadioStatus carries both directions under one key: the latest downlink report counts.
  std::optional<msg::RadioStatus> status;
  for (msg::RadioStatus& s : radio_in_->take_until(t))
    if (s.direction() == 0 && s.vehicle().to_string() == name_) status = std::move(s);
  if (status) {
    RadioStatusView v;
    v.valid_ns = status->header().valid_ns();
    v.silence = status->silence();
    v.link_up = status->link_up();
    v.queue_bytes = status->queue_bytes();
    v.queue_capacity_bytes = status->queue_capacity_bytes();
    onboard_->set_radio_status(v);
  }
  if (auto g = guidance_in_->latest(name_, t)) {
    GuidanceView v;
    v.mode = g->mode();
    v.waypoint = g->waypoint();
    v.cross_track_m = g->cross_track_m();
    v.distance_to_go_m = g->distance_to_go_m();
    v.time_since_uplink_s = g->time_since_uplink_s();
    v.last_command_counter = g->last_command_counter();
    v.last_command_opcode = g->last_command_opcode();
    onboard_->set_guidance_status(v);
  }
  for (const msg::RadioFrame& f : uplink_in_->take_until(t)) {
    if (f.vehicle().to_string() != name_) continue;
    ++uplink_frames_;
    onboard_->receive_uplink(t, f.payload());
  }
}

void VehicleFederate::write_downlink(std::vector<DownlinkFrame> frames) {
  for (DownlinkFrame& d : frames) {
    msg::RadioFrame f;
    f.vehicle(name_);
    f.frame_id(++frame_id_);
    f.priority(d.priority);
    f.stored(d.stored);
    f.offered_ns(d.at_ns);
    f.delivery_ns(0);
    f.payload(std::move(d.payload));
    downlink_out_->write(f, d.at_ns);
  }
}

void VehicleFederate::apply_environment(const msg::EnvironmentSample& s) {
  const auto& w = s.wind_ned_mps();
  const auto& tl = s.turbulence_linear_body_mps();
  const auto& ta = s.turbulence_angular_body_rps();
  // Linear turbulence is in body axes: into earth axes with the attitude at the step start.
  const Eigen::Vector3d turbulence_ned =
      vehicle_->body().dcm_body_from_ned.transpose() * Eigen::Vector3d(tl[0], tl[1], tl[2]);
  const Eigen::Vector3d wind = Eigen::Vector3d(w[0], w[1], w[2]) + turbulence_ned;
  const std::array<double, 7> env{wind[0], wind[1], wind[2], s.density_kgpm3(),
                                  ta[0],   ta[1],   ta[2]};
  if (applied_environment_ && *applied_environment_ == env) return;
  applied_environment_ = env;
  vehicle_->set_environment(wind, s.density_kgpm3(), Eigen::Vector3d(ta[0], ta[1], ta[2]));
}

void VehicleFederate::step(dds::StepContext& ctx) {
  ++steps_;
  if (auto env = environment_in_->latest(name_, ctx.t_ns)) {
    environment_used_.see(env->header());
    apply_environment(*env);
  }  // else: the vehicle's defaults, 1.225 kg/m^3 and calm, still hold
  if (auto d = demand_in_->latest(name_, ctx.t_ns)) {
    demand_used_.see(d->header());
    const double values[4] = {d->roll_rad(), d->pitch_rad(), d->heading_rad(), d->altitude_m()};
    for (std::size_t i = 0; i < demand_.size(); ++i)
      if (demand_[i]) *demand_[i] = values[i];
  }
  if (onboard_) {
    read_telemetry_inputs(ctx.t_ns);
    // Every packet on its exact grid: the vehicle lands on each sample instant in (t, t_end].
    core::SimTimeNs last = ctx.t_ns;
    for (core::SimTimeNs s; (s = onboard_->next_sample_ns()) <= ctx.t_end_ns; last = s) {
      vehicle_->advance_to(s);
      write_downlink(onboard_->process(s));
    }
    vehicle_->advance_to(ctx.t_end_ns);
    if (last != ctx.t_end_ns) write_downlink(onboard_->process(ctx.t_end_ns));  // playback
  } else {
    vehicle_->advance_to(ctx.t_end_ns);
  }
  publish();
}

void VehicleFederate::publish() {
  const BodyState& b = vehicle_->body();
  msg::VehicleState s;
  s.vehicle(name_);
  put(s.position_ned_m(), b.position_ned_m);
  put(s.velocity_ned_mps(), b.velocity_ned_mps);
  put(s.velocity_body_mps(), b.velocity_body_mps);
  s.attitude_quat() = {b.attitude.w(), b.attitude.x(), b.attitude.y(), b.attitude.z()};
  put(s.attitude_rad(), b.attitude_rad);
  put(s.rates_body_rps(), b.rates_body_rps);
  s.altitude_m(*altitude_m_);
  s.airspeed_mps(b.airspeed_mps);
  s.alpha_rad(b.alpha_rad);
  s.beta_rad(b.beta_rad);
  state_out_->write(s);

  auto sensed = [&](std::size_t i, double truth) { return sensed_[i] ? *sensed_[i] : truth; };
  msg::NavSolution n;
  n.vehicle(name_);
  put(n.position_ned_m(), b.position_ned_m);
  put(n.velocity_ned_mps(), b.velocity_ned_mps);
  n.attitude_rad() = {sensed(0, b.attitude_rad[0]), sensed(1, b.attitude_rad[1]),
                      sensed(2, b.attitude_rad[2])};
  n.yaw_rate_rps(sensed(3, b.rates_body_rps[2]));
  n.altitude_m(sensed(4, *altitude_m_));
  n.valid(true);
  nav_out_->write(n);
}

std::string VehicleFederate::finish() {
  nlohmann::json j;
  j["vehicle"] = name_;
  j["model"] = model_;
  if (!vehicle_) return j.dump();
  const IntegratorStats& st = vehicle_->integrator().stats();
  j["t_s"] = core::to_seconds(vehicle_->time_ns());
  j["steps"] = steps_;
  j["environment_samples_used"] = environment_used_.distinct;
  j["demand_samples_used"] = demand_used_.distinct;
  j["nav_from_sensors"] =
      std::count_if(sensed_.begin(), sensed_.end(), [](const double* p) { return p != nullptr; });
  j["integrator"] = {{"accepted_steps", st.accepted_steps},
                     {"rejected_steps", st.rejected_steps},
                     {"forced_accepts", st.forced_accepts},
                     {"min_step_ns", st.min_step_used_ns},
                     {"max_step_ns", st.max_step_used_ns},
                     {"max_error_ratio", st.max_error_ratio}};
  if (onboard_) {
    nlohmann::json o;
    o["frames_live"] = onboard_->frames_live();
    o["frames_playback"] = onboard_->frames_playback();
    o["bytes_played_back"] = onboard_->bytes_played_back();
    o["store_packets"] = onboard_->store_packets();
    o["store_bytes"] = onboard_->store_bytes();
    o["commands_accepted"] = onboard_->commands_accepted();
    o["commands_rejected"] = onboard_->commands_rejected();
    o["rejections"] = onboard_->rejections();
    o["uplink_frames"] = uplink_frames_;
    o["other_consumer_packets"] = onboard_->other_consumer_packets();
    o["last_command_counter"] = onboard_->last_command_counter();
    nlohmann::json apids = nlohmann::json::object();
    for (const auto& [apid, n] : onboard_->counts()) {
      char name[8];
      std::snprintf(name, sizeof name, "0x%03X", apid);
      apids[name] = {{"generated", n.generated},     {"offered_live", n.offered_live},
                     {"stored", n.stored},           {"played_back", n.played_back},
                     {"dropped_store", n.dropped_store}, {"cleared", n.cleared}};
    }
    o["apids"] = apids;
    j["onboard"] = o;
  }
  return j.dump();
}

void register_vehicle_federate() {
  dds::register_federate_type(
      "vehicle", [] { return std::make_unique<VehicleFederate>(); }, "skyfed-vehicle");
}

}  // namespace skyfed::vehicle
