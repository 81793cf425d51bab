// Plan and guidance-configuration parsing (guidance.md "Plan format"; thesis §1.3 item 5).
// Every value goes through core::ConfigNode so a bad one reports file:line:col: key: expected.
#include "guidance/plan.h"

#include <cmath>
#include <optional>
#include <sstream>

namespace skyfed::guidance {
namespace {

using core::ConfigNode;
using core::SimTimeNs;

std::string num(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// An angle written as <base>_rad or <base>_deg (exactly one of them), in [min_rad, max_rad].
std::optional<double> find_angle(const ConfigNode& node, const std::string& base, double min_rad,
                                 double max_rad) {
  auto rad = node.find(base + "_rad");
  auto deg = node.find(base + "_deg");
  if (rad && deg) deg->fail("only one of " + base + "_rad and " + base + "_deg");
  if (rad) return rad->as_double(min_rad, max_rad);
  if (deg) return deg->as_double(min_rad / kDegToRad, max_rad / kDegToRad) * kDegToRad;
  return std::nullopt;
}

double require_angle(const ConfigNode& node, const std::string& base, double min_rad,
                     double max_rad) {
  auto v = find_angle(node, base, min_rad, max_rad);
  if (!v) node.fail("a mapping with " + base + "_rad or " + base + "_deg");
  return *v;
}

// Angle limits are written in degrees (max_bank_deg) or radians (max_bank_rad).
double limit_angle(const ConfigNode& node, const std::string& base, double fallback) {
  return find_angle(node, base, 0.5 * kDegToRad, 45.0 * kDegToRad).value_or(fallback);
}

SimTimeNs hold_of(const ConfigNode& wp_node, SimTimeNs fallback) {
  auto hold = wp_node.find("hold");
  if (!hold) return fallback;
  if (hold->is_scalar() && hold->as_string() == "forever") return kForever;
  return hold->as_duration(0, 24 * 3600 * core::kNsPerS);
}

TurnMode turn_of(const ConfigNode& node, TurnMode fallback) {
  auto t = node.find("turn");
  if (!t) return fallback;
  return t->as_enum({"fly_by", "fly_over"}) == "fly_by" ? TurnMode::fly_by : TurnMode::fly_over;
}

Home parse_home(const ConfigNode& node, const Limits& limits, double takeoff_altitude_m,
                double speed_mps) {
  node.allow_only({"north_m", "east_m", "ground_altitude_m", "return_altitude_m",
                   "acceptance_radius_m", "return_speed_mps"});
  Home h;
  h.north_m = node.get_double("north_m", 0.0, -1e6, 1e6);
  h.east_m = node.get_double("east_m", 0.0, -1e6, 1e6);
  h.ground_altitude_m = node.get_double("ground_altitude_m", limits.min_altitude_m,
                                        limits.min_altitude_m, limits.max_altitude_m);
  h.return_altitude_m = node.get_double("return_altitude_m", takeoff_altitude_m,
                                        limits.min_altitude_m, limits.max_altitude_m);
  h.acceptance_radius_m = node.get_double("acceptance_radius_m", 3.0, 0.1, 1000.0);
  h.return_speed_mps =
      node.get_double("return_speed_mps", speed_mps, limits.min_speed_mps, limits.max_speed_mps);
  return h;
}

struct Takeoff {
  double altitude_m;
  bool auto_start;
  SimTimeNs at_ns;
};

Takeoff parse_takeoff(const ConfigNode& node, const Limits& limits) {
  node.allow_only({"altitude_m", "at"});
  Takeoff t{};
  t.altitude_m = node.at("altitude_m").as_double(limits.min_altitude_m, limits.max_altitude_m);
  if (auto at = node.find("at")) {
    t.auto_start = true;
    t.at_ns = at->as_duration();
  }
  return t;
}

struct WaypointDefaults {
  double altitude_m;
  double speed_mps;
  double acceptance_radius_m;
  TurnMode turn;
};

Waypoint parse_waypoint(const ConfigNode& node, const WaypointDefaults& d, const Limits& limits) {
  node.allow_only({"north_m", "east_m", "altitude_m", "speed_mps", "hold", "turn",
                   "acceptance_radius_m", "heading_deg", "heading_rad"});
  Waypoint wp;
  wp.north_m = node.at("north_m").as_double(-1e6, 1e6);
  wp.east_m = node.at("east_m").as_double(-1e6, 1e6);
  wp.altitude_m =
      node.get_double("altitude_m", d.altitude_m, limits.min_altitude_m, limits.max_altitude_m);
  wp.speed_mps =
      node.get_double("speed_mps", d.speed_mps, limits.min_speed_mps, limits.max_speed_mps);
  wp.hold_ns = hold_of(node, 0);
  wp.turn = turn_of(node, d.turn);
  wp.acceptance_radius_m =
      node.get_double("acceptance_radius_m", d.acceptance_radius_m, 0.1, 1000.0);
  if (auto h = find_angle(node, "heading", -2.0 * kPi, 2.0 * kPi)) {
    wp.has_heading = true;
    wp.heading_rad = *h;
  }
  return wp;
}

Mission parse_mission(const ConfigNode& node, const Limits& limits) {
  node.allow_only({"home", "takeoff", "speed_mps", "acceptance_radius_m", "turn", "waypoints",
                   "finish", "at_home"});
  Mission m;
  const Takeoff t = parse_takeoff(node.at("takeoff"), limits);
  m.takeoff_altitude_m = t.altitude_m;
  m.auto_start = t.auto_start;
  m.start_at_ns = t.at_ns;
  WaypointDefaults d{};
  d.altitude_m = t.altitude_m;
  const double fallback_speed = std::min(5.0, limits.max_speed_mps);
  d.speed_mps =
      node.get_double("speed_mps", fallback_speed, limits.min_speed_mps, limits.max_speed_mps);
  m.home = parse_home(node.at("home"), limits, t.altitude_m, d.speed_mps);
  if (m.takeoff_altitude_m < m.home.ground_altitude_m)
    node.at("takeoff")
        .at("altitude_m")
        .fail("a take-off altitude at or above home.ground_altitude_m");
  d.acceptance_radius_m = node.get_double("acceptance_radius_m", 5.0, 0.1, 1000.0);
  d.turn = turn_of(node, TurnMode::fly_by);
  const ConfigNode list = node.at("waypoints");
  if (!list.is_sequence() || list.size() == 0) list.fail("a non-empty list of waypoints");
  for (const auto& item : list.items()) m.waypoints.push_back(parse_waypoint(item, d, limits));
  if (auto f = node.find("finish")) {
    const std::string v = f->as_enum({"return_home", "hold", "land"});
    m.finish = v == "return_home" ? Finish::return_home : v == "hold" ? Finish::hold : Finish::land;
  }
  if (auto a = node.find("at_home"))
    m.at_home = a->as_enum({"land", "hold"}) == "land" ? AtHome::land : AtHome::hold;
  return m;
}

// Remote hover: take off at home, fly to the point, hold it forever at the given heading.
Mission parse_station_keep(const ConfigNode& node, const Limits& limits) {
  node.allow_only({"home", "takeoff", "speed_mps", "point"});
  Mission m;
  const Takeoff t = parse_takeoff(node.at("takeoff"), limits);
  m.takeoff_altitude_m = t.altitude_m;
  m.auto_start = t.auto_start;
  m.start_at_ns = t.at_ns;
  const double speed_mps = node.get_double("speed_mps", std::min(5.0, limits.max_speed_mps),
                                           limits.min_speed_mps, limits.max_speed_mps);
  m.home = parse_home(node.at("home"), limits, t.altitude_m, speed_mps);
  const ConfigNode p = node.at("point");
  p.allow_only(
      {"north_m", "east_m", "altitude_m", "heading_deg", "heading_rad", "acceptance_radius_m"});
  Waypoint wp;
  wp.north_m = p.at("north_m").as_double(-1e6, 1e6);
  wp.east_m = p.at("east_m").as_double(-1e6, 1e6);
  wp.altitude_m =
      p.get_double("altitude_m", t.altitude_m, limits.min_altitude_m, limits.max_altitude_m);
  wp.speed_mps = speed_mps;
  wp.turn = TurnMode::fly_over;
  wp.acceptance_radius_m = p.get_double("acceptance_radius_m", 2.0, 0.1, 1000.0);
  wp.hold_ns = kForever;
  wp.has_heading = true;
  wp.heading_rad = require_angle(p, "heading", -2.0 * kPi, 2.0 * kPi);
  m.waypoints.push_back(wp);
  m.finish = Finish::hold;
  return m;
}

DemandTable parse_table(const ConfigNode& list, const Limits& limits) {
  if (!list.is_sequence() || list.size() == 0) list.fail("a non-empty list of demand rows");
  DemandTable table;
  for (const auto& row_node : list.items()) {
    row_node.allow_only({"at", "roll_rad", "roll_deg", "pitch_rad", "pitch_deg", "heading_rad",
                         "heading_deg", "altitude_m", "interp"});
    DemandRow row;
    const ConfigNode at = row_node.at("at");
    row.at_ns = at.as_duration();
    if (table.rows.empty() && row.at_ns != 0) at.fail("0s for the first row");
    if (!table.rows.empty() && row.at_ns <= table.rows.back().at_ns)
      at.fail("a time after the previous row's " + core::format_duration(table.rows.back().at_ns));
    row.demand.roll_rad =
        require_angle(row_node, "roll", -limits.max_bank_rad, limits.max_bank_rad);
    row.demand.pitch_rad =
        require_angle(row_node, "pitch", -limits.max_pitch_rad, limits.max_pitch_rad);
    row.demand.heading_rad = require_angle(row_node, "heading", -2.0 * kPi, 2.0 * kPi);
    row.demand.altitude_m =
        row_node.at("altitude_m").as_double(limits.min_altitude_m, limits.max_altitude_m);
    row.interp =
        row_node.at("interp").as_enum({"step", "linear"}) == "step" ? Interp::step : Interp::linear;
    table.rows.push_back(row);
  }
  return table;
}

}  // namespace

Demand DemandTable::at(core::SimTimeNs t_ns) const {
  if (rows.empty()) return {};
  if (t_ns <= rows.front().at_ns) return rows.front().demand;
  std::size_t i = 0;
  while (i + 1 < rows.size() && rows[i + 1].at_ns <= t_ns) ++i;
  const DemandRow& a = rows[i];
  if (i + 1 == rows.size() || a.interp == Interp::step || t_ns == a.at_ns) return a.demand;
  const DemandRow& b = rows[i + 1];
  const double f = static_cast<double>(t_ns - a.at_ns) / static_cast<double>(b.at_ns - a.at_ns);
  auto lerp = [f](double x, double y) { return x + f * (y - x); };
  return {lerp(a.demand.roll_rad, b.demand.roll_rad), lerp(a.demand.pitch_rad, b.demand.pitch_rad),
          lerp(a.demand.heading_rad, b.demand.heading_rad),
          lerp(a.demand.altitude_m, b.demand.altitude_m)};
}

Limits parse_limits(const ConfigNode& node) {
  node.allow_only({"max_bank_deg", "max_bank_rad", "max_pitch_deg", "max_pitch_rad",
                   "min_altitude_m", "max_altitude_m", "min_speed_mps", "max_speed_mps",
                   "climb_rate_mps", "descent_rate_mps", "heading_rate_deg_s",
                   "heading_rate_rad_s"});
  Limits l;
  l.max_bank_rad = limit_angle(node, "max_bank", l.max_bank_rad);
  l.max_pitch_rad = limit_angle(node, "max_pitch", l.max_pitch_rad);
  l.min_altitude_m = node.get_double("min_altitude_m", l.min_altitude_m, -1000.0, 10000.0);
  l.max_altitude_m = node.get_double("max_altitude_m", l.max_altitude_m, -1000.0, 10000.0);
  if (l.max_altitude_m <= l.min_altitude_m)
    node.at("max_altitude_m").fail("a value above min_altitude_m");
  l.min_speed_mps = node.get_double("min_speed_mps", l.min_speed_mps, 0.1, 100.0);
  l.max_speed_mps = node.get_double("max_speed_mps", l.max_speed_mps, 0.1, 100.0);
  if (l.max_speed_mps < l.min_speed_mps)
    node.at("max_speed_mps").fail("a value at or above min_speed_mps");
  l.climb_rate_mps = node.get_double("climb_rate_mps", l.climb_rate_mps, 0.05, 20.0);
  l.descent_rate_mps = node.get_double("descent_rate_mps", l.descent_rate_mps, 0.05, 20.0);
  auto rad = node.find("heading_rate_rad_s");
  auto deg = node.find("heading_rate_deg_s");
  if (rad && deg) deg->fail("only one of heading_rate_rad_s and heading_rate_deg_s");
  if (rad) l.heading_rate_rps = rad->as_double(0.01, 10.0);
  if (deg) l.heading_rate_rps = deg->as_double(0.5, 600.0) * kDegToRad;
  return l;
}

Gains parse_gains(const ConfigNode& node) {
  node.allow_only({"position_gain_ps", "cross_track_gain_ps", "velocity_gain_ps",
                   "velocity_integral_gain_ps2", "integral_limit_mps2", "decel_mps2",
                   "turn_accel_mps2", "altitude_tolerance_m", "touchdown_height_m",
                   "altitude_integral_gain_ps", "altitude_trim_limit_m"});
  Gains g;
  g.position_gain_ps = node.get_double("position_gain_ps", g.position_gain_ps, 0.0, 10.0);
  g.cross_track_gain_ps = node.get_double("cross_track_gain_ps", g.cross_track_gain_ps, 0.0, 10.0);
  g.velocity_gain_ps = node.get_double("velocity_gain_ps", g.velocity_gain_ps, 0.0, 20.0);
  g.velocity_integral_gain_ps2 =
      node.get_double("velocity_integral_gain_ps2", g.velocity_integral_gain_ps2, 0.0, 20.0);
  g.integral_limit_mps2 = node.get_double("integral_limit_mps2", g.integral_limit_mps2, 0.0, 10.0);
  g.decel_mps2 = node.get_double("decel_mps2", g.decel_mps2, 0.05, 10.0);
  g.turn_accel_mps2 = node.get_double("turn_accel_mps2", g.turn_accel_mps2, 0.05, 10.0);
  g.altitude_tolerance_m =
      node.get_double("altitude_tolerance_m", g.altitude_tolerance_m, 0.01, 100.0);
  g.touchdown_height_m = node.get_double("touchdown_height_m", g.touchdown_height_m, 0.0, 100.0);
  g.altitude_integral_gain_ps =
      node.get_double("altitude_integral_gain_ps", g.altitude_integral_gain_ps, 0.0, 10.0);
  g.altitude_trim_limit_m =
      node.get_double("altitude_trim_limit_m", g.altitude_trim_limit_m, 0.0, 20.0);
  return g;
}

LostLinkConfig parse_lost_link(const ConfigNode& node) {
  node.allow_only({"enabled", "timeout", "hold", "then", "at_home", "on_uplink"});
  LostLinkConfig c;
  c.enabled = node.get_bool("enabled", true);
  c.timeout_ns = node.get_duration("timeout", c.timeout_ns, core::kNsPerMs);
  c.hold_ns = node.get_duration("hold", c.hold_ns);
  if (auto t = node.find("then")) {
    const std::string v = t->as_enum({"return_home", "land", "hold"});
    c.then = v == "return_home" ? LostLinkThen::return_home
             : v == "land"      ? LostLinkThen::land
                                : LostLinkThen::hold;
  }
  if (auto a = node.find("at_home"))
    c.at_home = a->as_enum({"land", "hold"}) == "land" ? AtHome::land : AtHome::hold;
  if (auto u = node.find("on_uplink"))
    c.on_uplink = u->as_enum({"resume", "hold"}) == "resume" ? OnUplink::resume : OnUplink::hold;
  return c;
}

GuidanceConfig parse_guidance_config(const ConfigNode& section) {
  // end_run belongs to the federate (it asks the orchestrator to end the run; federate.cpp).
  section.allow_only({"plan", "limits", "gains", "lost_link", "heading", "end_run"});
  GuidanceConfig c;
  if (auto l = section.find("limits")) c.limits = parse_limits(*l);
  if (auto g = section.find("gains")) c.gains = parse_gains(*g);
  if (auto ll = section.find("lost_link")) c.lost_link = parse_lost_link(*ll);
  if (auto h = section.find("heading"))
    c.heading_along_track = h->as_enum({"along_track", "hold"}) == "along_track";
  if (auto p = section.find("plan")) c.plan = load_plan_file(p->as_existing_path(), c.limits);
  return c;
}

Plan parse_plan(const ConfigNode& root, const Limits& limits) {
  root.allow_only({"mission", "station_keep", "demand_table"});
  int kinds = 0;
  for (const char* k : {"mission", "station_keep", "demand_table"}) kinds += root.has(k) ? 1 : 0;
  if (kinds != 1) root.fail("exactly one of mission, station_keep, demand_table");
  Plan plan;
  if (auto m = root.find("mission")) {
    plan.kind = Plan::Kind::mission;
    plan.mission = parse_mission(*m, limits);
  } else if (auto s = root.find("station_keep")) {
    plan.kind = Plan::Kind::mission;
    plan.mission = parse_station_keep(*s, limits);
  } else {
    plan.kind = Plan::Kind::demand_table;
    plan.table = parse_table(root.at("demand_table"), limits);
  }
  return plan;
}

Plan load_plan_file(const std::string& path, const Limits& limits) {
  return parse_plan(ConfigNode::load_file(path), limits);
}

std::string check_waypoint(const Waypoint& wp, const Limits& limits) {
  auto finite = [](double v) { return std::isfinite(v); };
  if (!finite(wp.north_m) || !finite(wp.east_m) || std::abs(wp.north_m) > 1e6 ||
      std::abs(wp.east_m) > 1e6)
    return "north_m/east_m finite within ±1e6";
  if (!finite(wp.altitude_m) || wp.altitude_m < limits.min_altitude_m ||
      wp.altitude_m > limits.max_altitude_m)
    return "altitude_m in [" + num(limits.min_altitude_m) + ", " + num(limits.max_altitude_m) + "]";
  if (!finite(wp.speed_mps) || wp.speed_mps < limits.min_speed_mps ||
      wp.speed_mps > limits.max_speed_mps)
    return "speed_mps in [" + num(limits.min_speed_mps) + ", " + num(limits.max_speed_mps) + "]";
  if (!finite(wp.acceptance_radius_m) || wp.acceptance_radius_m < 0.1)
    return "acceptance_radius_m at least 0.1";
  if (wp.hold_ns < 0) return "hold not negative";
  return {};
}

std::vector<Waypoint> decode_waypoints(const std::vector<double>& args, const Limits& limits,
                                       std::string* why) {
  std::vector<Waypoint> out;
  auto fail = [&](const std::string& w) {
    if (why) *why = w;
    return std::vector<Waypoint>{};
  };
  if (args.empty() || args.size() % kWaypointArgs != 0)
    return fail("a non-empty multiple of " + std::to_string(kWaypointArgs) + " numbers");
  for (std::size_t i = 0; i < args.size(); i += kWaypointArgs) {
    for (std::size_t k = 0; k < kWaypointArgs; ++k)
      if (!std::isfinite(args[i + k])) return fail("finite numbers");
    Waypoint wp;
    wp.north_m = args[i];
    wp.east_m = args[i + 1];
    wp.altitude_m = args[i + 2];
    wp.speed_mps = args[i + 3];
    const double hold_s = args[i + 4];
    if (hold_s > 24.0 * 3600.0) return fail("hold_s at most one day (negative: forever)");
    wp.hold_ns = hold_s < 0 ? kForever : core::from_seconds(hold_s);
    if (args[i + 5] == 0.0) {
      wp.turn = TurnMode::fly_by;
    } else if (args[i + 5] == 1.0) {
      wp.turn = TurnMode::fly_over;
    } else {
      return fail("turn 0 (fly_by) or 1 (fly_over) in waypoint " +
                  std::to_string(i / kWaypointArgs));
    }
    wp.acceptance_radius_m = args[i + 6];
    const std::string bad = check_waypoint(wp, limits);
    if (!bad.empty()) return fail(bad + " in waypoint " + std::to_string(i / kWaypointArgs));
    out.push_back(wp);
  }
  return out;
}

std::vector<double> encode_waypoints(const std::vector<Waypoint>& waypoints) {
  std::vector<double> args;
  for (const auto& wp : waypoints) {
    const double hold_s = wp.hold_ns == kForever ? -1.0 : core::to_seconds(wp.hold_ns);
    args.insert(args.end(), {wp.north_m, wp.east_m, wp.altitude_m, wp.speed_mps, hold_s,
                             wp.turn == TurnMode::fly_by ? 0.0 : 1.0, wp.acceptance_radius_m});
  }
  return args;
}

}  // namespace skyfed::guidance
