// Guidance mode machine, commands, lost-link procedure and demand generation (guidance.md
// "Modes", "Commands", "Lost link"; thesis §2.12 control modes).
#include "guidance/guidance.h"

#include <algorithm>
#include <cmath>

namespace skyfed::guidance {
namespace {

Eigen::Vector2d horizontal(const NavSolution& nav) {
  return {nav.position_ned_m.x(), nav.position_ned_m.y()};
}

}  // namespace

Guidance::Guidance(GuidanceConfig config)
    : config_(std::move(config)),
      waypoints_(config_.plan.mission.waypoints),
      velocity_loop_(config_.gains, config_.limits) {
  reset(0);
}

void Guidance::reset(core::SimTimeNs t_ns) {
  waypoints_ = config_.plan.mission.waypoints;
  velocity_loop_.reset();
  act_ = Activity{};
  act_.mode = config_.plan.kind == Plan::Kind::demand_table ? Mode::demand_table : Mode::idle;
  before_lost_ = act_;
  phase_ = LostLinkPhase::none;
  phase_started_ns_ = t_ns;
  last_t_ns_ = t_ns;
  last_uplink_ns_ = t_ns;
  started_ = false;
  initialized_ = false;
  has_counter_ = false;
  last_counter_ = 0;
  speed_override_mps_ = 0.0;
  altitude_demand_m_ = 0.0;
  altitude_trim_m_ = 0.0;
  heading_demand_rad_ = 0.0;
  target_ne_.setZero();
  demand_ = Demand{};
  status_ = Status{};
  status_.mode = act_.mode;
}

bool Guidance::airborne() const {
  return act_.mode != Mode::idle && act_.mode != Mode::landed && act_.mode != Mode::demand_table;
}

double Guidance::leg_speed(int wp) const {
  if (speed_override_mps_ > 0.0) return speed_override_mps_;
  if (wp >= 0 && wp < static_cast<int>(waypoints_.size())) return waypoints_[wp].speed_mps;
  return config_.plan.mission.home.return_speed_mps;
}

void Guidance::note_reject(const Command& c, RejectReason r) {
  ++status_.commands_rejected;
  status_.last_rejected_opcode = c.opcode;
  status_.last_rejected_counter = c.counter;
  status_.last_rejected_reason = r;
}

void Guidance::save_resume_point() {
  if (act_.mode == Mode::takeoff) {
    act_.resume_mode = Mode::takeoff;
    act_.resume_wp = act_.after_takeoff_wp;
  } else if (act_.mode == Mode::waypoint) {
    act_.resume_mode = Mode::waypoint;
    act_.resume_wp = act_.wp;
  }
}

void Guidance::begin_takeoff(const NavSolution& nav, int next_wp) {
  act_.mode = Mode::takeoff;
  act_.point = horizontal(nav);
  act_.heading_rad = heading_demand_rad_;
  act_.after_takeoff_wp = next_wp;
  act_.resume_mode = Mode::idle;
  started_ = true;
}

void Guidance::begin_waypoint(int index, const Eigen::Vector2d& from) {
  act_.mode = Mode::waypoint;
  act_.wp = index;
  act_.leg_from = from;
  act_.holding_at_wp = false;
  act_.resume_mode = Mode::idle;
}

void Guidance::begin_hold(const Eigen::Vector2d& point, double heading_rad, double altitude_m) {
  act_.mode = Mode::hold;
  act_.point = point;
  act_.heading_rad = heading_rad;
  act_.altitude_m = altitude_m;
}

void Guidance::begin_return_home(const NavSolution& nav) {
  act_.mode = Mode::return_home;
  act_.leg_from = horizontal(nav);
  act_.heading_rad = heading_demand_rad_;
}

void Guidance::begin_land(const Eigen::Vector2d& point) {
  act_.mode = Mode::land;
  act_.point = point;
  act_.heading_rad = heading_demand_rad_;
}

void Guidance::begin_landed() {
  act_.mode = Mode::landed;
  phase_ = LostLinkPhase::none;
  velocity_loop_.reset();
}

void Guidance::enter_lost_link(core::SimTimeNs t_ns, const NavSolution& nav) {
  before_lost_ = act_;
  save_resume_point();
  phase_ = LostLinkPhase::hold;
  phase_started_ns_ = t_ns;
  begin_hold(horizontal(nav), heading_demand_rad_, nav.altitude_m);
}

void Guidance::leave_lost_link(const NavSolution& nav) {
  phase_ = LostLinkPhase::none;
  if (config_.lost_link.on_uplink == OnUplink::resume) {
    act_ = before_lost_;
    if (act_.mode == Mode::waypoint || act_.mode == Mode::return_home)
      act_.leg_from = horizontal(nav);
  } else {
    begin_hold(horizontal(nav), heading_demand_rad_, nav.altitude_m);
  }
}

void Guidance::advance_after_waypoint(core::SimTimeNs /*t_ns*/) {
  const int n = static_cast<int>(waypoints_.size());
  if (act_.wp + 1 < n) {
    begin_waypoint(act_.wp + 1, waypoints_[act_.wp].ne());
    return;
  }
  const Waypoint& last = waypoints_[act_.wp];
  act_.resume_mode = Mode::idle;  // mission complete: nothing to resume
  switch (config_.plan.mission.finish) {
    case Finish::return_home:
      act_.mode = Mode::return_home;
      act_.leg_from = last.ne();
      break;
    case Finish::hold:
      begin_hold(last.ne(), last.has_heading ? last.heading_rad : heading_demand_rad_,
                 last.altitude_m);
      break;
    case Finish::land:
      begin_land(last.ne());
      break;
  }
}

void Guidance::at_home(AtHome rule) {
  const Home& home = config_.plan.mission.home;
  if (rule == AtHome::land) {
    begin_land(home.ne());
    if (phase_ != LostLinkPhase::none) phase_ = LostLinkPhase::land;
  } else {
    begin_hold(home.ne(), heading_demand_rad_, home.return_altitude_m);
    if (phase_ != LostLinkPhase::none) phase_ = LostLinkPhase::at_home_hold;
  }
}

RejectReason Guidance::handle_command(core::SimTimeNs t_ns, const Command& c,
                                      const NavSolution& nav) {
  if (has_counter_ && c.counter <= last_counter_) {
    note_reject(c, RejectReason::stale_counter);
    return RejectReason::stale_counter;
  }
  has_counter_ = true;
  last_counter_ = c.counter;
  last_uplink_ns_ = t_ns;
  if (phase_ != LostLinkPhase::none) leave_lost_link(nav);

  auto reject = [&](RejectReason r) {
    note_reject(c, r);
    return r;
  };
  auto one_number = [&](double* out) {
    if (c.args.size() != 1 || !std::isfinite(c.args[0])) return false;
    *out = c.args[0];
    return true;
  };
  const Mode mode = act_.mode;
  const bool on_ground = mode == Mode::idle || mode == Mode::landed;
  const Eigen::Vector2d here = horizontal(nav);

  if (mode == Mode::demand_table) {
    if (c.opcode != Opcode::heartbeat) return reject(RejectReason::not_allowed_in_mode);
    ++status_.commands_accepted;
    return RejectReason::none;
  }

  switch (c.opcode) {
    case Opcode::heartbeat:
      break;
    case Opcode::goto_waypoint: {
      double v = 0;
      if (!one_number(&v) || v != std::floor(v)) return reject(RejectReason::bad_arguments);
      if (v < 0 || v >= static_cast<double>(waypoints_.size()))
        return reject(RejectReason::bad_index);
      const int index = static_cast<int>(v);
      if (on_ground) {
        begin_takeoff(nav, index);
      } else if (mode == Mode::takeoff) {
        act_.after_takeoff_wp = index;
      } else {
        begin_waypoint(index, here);
      }
      break;
    }
    case Opcode::hold_here:
      if (on_ground) return reject(RejectReason::not_allowed_in_mode);
      save_resume_point();
      begin_hold(here, heading_demand_rad_, nav.altitude_m);
      break;
    case Opcode::resume:
      if (on_ground || mode == Mode::takeoff || mode == Mode::waypoint)
        return reject(RejectReason::not_allowed_in_mode);
      if (act_.resume_mode == Mode::idle) return reject(RejectReason::nothing_to_resume);
      if (act_.resume_mode == Mode::takeoff) {
        const int next = act_.resume_wp;
        begin_takeoff(nav, next);
      } else {
        begin_waypoint(act_.resume_wp, here);
      }
      break;
    case Opcode::return_home:
      if (on_ground || mode == Mode::return_home) return reject(RejectReason::not_allowed_in_mode);
      save_resume_point();
      begin_return_home(nav);
      break;
    case Opcode::land:
      if (on_ground || mode == Mode::land) return reject(RejectReason::not_allowed_in_mode);
      save_resume_point();
      begin_land(here);
      break;
    case Opcode::replace_plan: {
      std::string why;
      std::vector<Waypoint> plan = decode_waypoints(c.args, config_.limits, &why);
      if (plan.empty()) return reject(RejectReason::bad_plan);
      waypoints_ = std::move(plan);
      speed_override_mps_ = 0.0;
      if (mode == Mode::waypoint) {
        begin_waypoint(0, here);
      } else if (mode == Mode::takeoff) {
        act_.after_takeoff_wp = 0;
      } else if (!on_ground) {
        act_.resume_mode = Mode::waypoint;
        act_.resume_wp = 0;
      }
      break;
    }
    case Opcode::set_speed: {
      double v = 0;
      if (!one_number(&v)) return reject(RejectReason::bad_arguments);
      if (v < config_.limits.min_speed_mps || v > config_.limits.max_speed_mps)
        return reject(RejectReason::speed_out_of_range);
      speed_override_mps_ = v;
      break;
    }
    case Opcode::takeoff:
      if (!on_ground) return reject(RejectReason::not_allowed_in_mode);
      begin_takeoff(nav, 0);
      break;
    default:
      return reject(RejectReason::unknown_opcode);
  }
  ++status_.commands_accepted;
  return RejectReason::none;
}

void Guidance::step_transitions(core::SimTimeNs t_ns, const NavSolution& nav) {
  const Mission& mission = config_.plan.mission;
  const LostLinkConfig& ll = config_.lost_link;
  const Eigen::Vector2d here = horizontal(nav);

  if (act_.mode == Mode::idle && mission.auto_start && !started_ && t_ns >= mission.start_at_ns)
    begin_takeoff(nav, 0);

  const bool may_lose_link = act_.mode == Mode::takeoff || act_.mode == Mode::waypoint ||
                             act_.mode == Mode::hold || act_.mode == Mode::return_home;
  if (ll.enabled && phase_ == LostLinkPhase::none && may_lose_link &&
      t_ns - last_uplink_ns_ >= ll.timeout_ns)
    enter_lost_link(t_ns, nav);

  if (phase_ == LostLinkPhase::hold && t_ns - phase_started_ns_ >= ll.hold_ns) {
    if (ll.then == LostLinkThen::return_home) {
      phase_ = LostLinkPhase::return_home;
      begin_return_home(nav);
    } else if (ll.then == LostLinkThen::land) {
      phase_ = LostLinkPhase::land;
      begin_land(here);
    }  // hold: keep holding until the uplink returns
  }

  switch (act_.mode) {
    case Mode::takeoff:
      if (std::abs(nav.altitude_m - mission.takeoff_altitude_m) <=
          config_.gains.altitude_tolerance_m)
        begin_waypoint(act_.after_takeoff_wp, here);
      break;
    case Mode::waypoint: {
      const Waypoint& wp = waypoints_[act_.wp];
      if (act_.holding_at_wp) {
        if (wp.hold_ns != kForever && t_ns >= act_.hold_until_ns) advance_after_waypoint(t_ns);
        break;
      }
      const bool has_next = act_.wp + 1 < static_cast<int>(waypoints_.size());
      const Eigen::Vector2d next = has_next ? waypoints_[act_.wp + 1].ne() : wp.ne();
      const TurnMode turn = wp.hold_ns > 0 ? TurnMode::fly_over : wp.turn;
      double anticipation_m = 0.0;
      if (turn == TurnMode::fly_by && has_next)
        anticipation_m = turn_anticipation_m(leg_speed(act_.wp), config_.gains.turn_accel_mps2,
                                             turn_angle_rad(act_.leg_from, wp.ne(), next));
      if (waypoint_reached(turn, wp.acceptance_radius_m, anticipation_m, act_.leg_from, wp.ne(),
                           has_next ? &next : nullptr, here)) {
        if (wp.hold_ns > 0) {
          act_.holding_at_wp = true;
          act_.hold_until_ns = wp.hold_ns == kForever ? kForever : t_ns + wp.hold_ns;
          act_.heading_rad = wp.has_heading ? wrap_pi(wp.heading_rad) : heading_demand_rad_;
        } else {
          advance_after_waypoint(t_ns);
        }
      }
      break;
    }
    case Mode::return_home:
      if ((here - mission.home.ne()).norm() <= mission.home.acceptance_radius_m)
        at_home(phase_ != LostLinkPhase::none ? ll.at_home : mission.at_home);
      break;
    case Mode::land:
      if (nav.altitude_m <= mission.home.ground_altitude_m + config_.gains.touchdown_height_m)
        begin_landed();
      break;
    default:
      break;
  }
}

void Guidance::compute_demand(const NavSolution& nav, double dt_s) {
  const Limits& lim = config_.limits;
  const Mission& mission = config_.plan.mission;
  const Eigen::Vector2d here = horizontal(nav);
  const Eigen::Vector2d vel(nav.velocity_ned_mps.x(), nav.velocity_ned_mps.y());

  enum class Kind { level, station, track } kind = Kind::level;
  Eigen::Vector2d from = here, to = here;
  double speed = 0.0, altitude_target = altitude_demand_m_, heading_target = heading_demand_rad_;
  bool stop_at_end = true;

  switch (act_.mode) {
    case Mode::idle:
      altitude_target = act_.altitude_m;
      break;
    case Mode::landed:
      altitude_target = mission.home.ground_altitude_m;
      break;
    case Mode::takeoff:
      kind = Kind::station;
      to = act_.point;
      speed = leg_speed(act_.after_takeoff_wp);
      altitude_target = mission.takeoff_altitude_m;
      heading_target = act_.heading_rad;
      break;
    case Mode::waypoint: {
      const Waypoint& wp = waypoints_[act_.wp];
      altitude_target = wp.altitude_m;
      speed = leg_speed(act_.wp);
      to = wp.ne();
      if (act_.holding_at_wp) {
        kind = Kind::station;
        heading_target = act_.heading_rad;
      } else {
        kind = Kind::track;
        from = act_.leg_from;
        stop_at_end = wp.turn == TurnMode::fly_over || wp.hold_ns > 0;
      }
      break;
    }
    case Mode::hold:
      kind = Kind::station;
      to = act_.point;
      speed = leg_speed(-1);
      altitude_target = act_.altitude_m;
      heading_target = act_.heading_rad;
      break;
    case Mode::return_home:
      kind = Kind::track;
      from = act_.leg_from;
      to = mission.home.ne();
      speed = leg_speed(-1);
      altitude_target = mission.home.return_altitude_m;
      break;
    case Mode::land:
      kind = Kind::station;
      to = act_.point;
      speed = leg_speed(-1);
      altitude_target = mission.home.ground_altitude_m;
      heading_target = act_.heading_rad;
      break;
    default:
      break;
  }
  target_ne_ = to;

  double roll = 0.0, pitch = 0.0;
  status_.cross_track_m = 0.0;
  status_.along_track_m = 0.0;
  status_.distance_to_go_m = (to - here).norm();
  if (kind == Kind::level) {
    velocity_loop_.reset();
    status_.distance_to_go_m = 0.0;
  } else {
    Eigen::Vector2d v_demand;
    if (kind == Kind::track) {
      const LegGeometry g = leg_geometry(from, to, here);
      v_demand = track_velocity_demand(g, speed, stop_at_end, config_.gains, lim);
      status_.cross_track_m = g.cross_track_m;
      status_.along_track_m = g.along_track_m;
      if (config_.heading_along_track && g.leg_length_m >= 1.0)
        heading_target = g.course_rad;
      else
        heading_target = act_.heading_rad;
    } else {
      v_demand = station_velocity_demand(to, here, speed, config_.gains, lim);
    }
    const auto tilt = velocity_loop_.update(v_demand, vel, nav.heading_rad, dt_s);
    roll = tilt.roll_rad;
    pitch = tilt.pitch_rad;
  }
  status_.speed_demand_mps = kind == Kind::level ? 0.0 : speed;
  status_.time_to_go_s = speed > 0.0 ? status_.distance_to_go_m / speed : 0.0;

  altitude_demand_m_ = std::clamp(rate_limit(altitude_demand_m_, altitude_target,
                                             lim.climb_rate_mps, lim.descent_rate_mps, dt_s),
                                  lim.min_altitude_m, lim.max_altitude_m);
  // Altitude trim (integral action): airborne only, and only once the profile has arrived (a
  // ramp's tracking lag is not a steady error); frozen on the ground, bounded (anti-windup).
  const bool airborne_loop = kind != Kind::level;
  const double target_clamped = std::clamp(altitude_target, lim.min_altitude_m, lim.max_altitude_m);
  if (airborne_loop && std::abs(altitude_demand_m_ - target_clamped) < 1e-9) {
    const Gains& g = config_.gains;
    altitude_trim_m_ = std::clamp(
        altitude_trim_m_ + g.altitude_integral_gain_ps * (altitude_demand_m_ - nav.altitude_m) * dt_s,
        -g.altitude_trim_limit_m, g.altitude_trim_limit_m);
  }
  heading_demand_rad_ =
      heading_rate_limit(heading_demand_rad_, heading_target, lim.heading_rate_rps, dt_s);
  demand_ = {roll, pitch, heading_demand_rad_, altitude_demand_m_ + altitude_trim_m_};
}

Demand Guidance::update(core::SimTimeNs t_ns, const NavSolution& nav) {
  double dt_s = 0.0;
  if (!initialized_) {
    initialized_ = true;
    altitude_demand_m_ =
        std::clamp(nav.altitude_m, config_.limits.min_altitude_m, config_.limits.max_altitude_m);
    heading_demand_rad_ = wrap_pi(nav.heading_rad);
    act_.altitude_m = altitude_demand_m_;
    act_.heading_rad = heading_demand_rad_;
  } else {
    dt_s = core::to_seconds(std::max<core::SimTimeNs>(0, t_ns - last_t_ns_));
  }
  last_t_ns_ = t_ns;

  if (act_.mode == Mode::demand_table) {
    demand_ = config_.plan.table.at(t_ns);
  } else {
    step_transitions(t_ns, nav);
    compute_demand(nav, dt_s);
  }
  status_.mode = phase_ != LostLinkPhase::none ? Mode::lost_link : act_.mode;
  status_.lost_link_phase = phase_;
  status_.active_waypoint = act_.mode == Mode::waypoint ? act_.wp : -1;
  status_.holding_at_waypoint = act_.mode == Mode::waypoint && act_.holding_at_wp;
  status_.time_since_uplink_s = core::to_seconds(t_ns - last_uplink_ns_);
  return demand_;
}

}  // namespace skyfed::guidance
