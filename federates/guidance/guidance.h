// The onboard guidance model (guidance.md): mode machine, uplink commands, lost-link procedure
// and outer loops, turning the sensed navigation solution into SPRITE FCS demands (thesis §2.12
// control modes: hover, waypoint navigation, remote hover; §1.1 studies (f), (k), (l); §2.14).
// Pure and deterministic: time is integer ns, no clocks, no DDS. Call order per guidance step
// at time t: handle_command(t, ...) for every uplink command valid at t in (time, sequence)
// order, then update(t, nav).
#pragma once
#include <vector>

#include "guidance/geometry.h"
#include "guidance/outer_loop.h"
#include "guidance/plan.h"
#include "guidance/types.h"

namespace skyfed::guidance {

class Guidance {
 public:
  explicit Guidance(GuidanceConfig config);

  // Start of a run at t_ns: idle (mission) or demand_table; the uplink clock starts at t_ns.
  void reset(core::SimTimeNs t_ns);

  // Applies one uplink command; returns RejectReason::none when accepted. Rejections are also
  // reported in status() (last_rejected_*). Any command with a fresh counter proves the uplink.
  RejectReason handle_command(core::SimTimeNs t_ns, const Command& command, const NavSolution& nav);

  // Advances to t_ns (non-decreasing) and returns the demand for the flight-control system.
  Demand update(core::SimTimeNs t_ns, const NavSolution& nav);

  const Status& status() const { return status_; }
  const Demand& demand() const { return demand_; }
  const GuidanceConfig& config() const { return config_; }
  const std::vector<Waypoint>& waypoints() const { return waypoints_; }
  // The horizontal point being flown to or held (north, east [m]); for plots and tests.
  const Eigen::Vector2d& target_ne() const { return target_ne_; }

 private:
  // What the vehicle is doing; snapshotted on lost-link entry so `resume` can restore it.
  struct Activity {
    Mode mode = Mode::idle;
    int wp = -1;                                         // waypoint mode: active waypoint
    int after_takeoff_wp = 0;                            // takeoff: the waypoint to fly next
    Eigen::Vector2d leg_from = Eigen::Vector2d::Zero();  // start of the current leg
    Eigen::Vector2d point = Eigen::Vector2d::Zero();     // hold / land / takeoff point
    double heading_rad = 0.0;                            // held heading (stations, climbs)
    double altitude_m = 0.0;                             // hold altitude
    bool holding_at_wp = false;
    core::SimTimeNs hold_until_ns = 0;
    Mode resume_mode = Mode::idle;  // takeoff or waypoint, idle: none
    int resume_wp = 0;
    bool mission_done = false;
  };

  bool airborne() const;
  void note_reject(const Command& c, RejectReason r);
  void save_resume_point();
  void begin_takeoff(const NavSolution& nav, int next_wp);
  void begin_waypoint(int index, const Eigen::Vector2d& from);
  void begin_hold(const Eigen::Vector2d& point, double heading_rad, double altitude_m);
  void begin_return_home(const NavSolution& nav);
  void begin_land(const Eigen::Vector2d& point);
  void begin_landed();
  void enter_lost_link(core::SimTimeNs t_ns, const NavSolution& nav);
  void leave_lost_link(const NavSolution& nav);
  void advance_after_waypoint(core::SimTimeNs t_ns);
  void at_home(AtHome rule);
  void step_transitions(core::SimTimeNs t_ns, const NavSolution& nav);
  void compute_demand(const NavSolution& nav, double dt_s);
  double leg_speed(int wp) const;

  GuidanceConfig config_;
  std::vector<Waypoint> waypoints_;
  VelocityLoop velocity_loop_;
  Activity act_;
  Activity before_lost_;
  LostLinkPhase phase_ = LostLinkPhase::none;
  core::SimTimeNs phase_started_ns_ = 0;
  core::SimTimeNs last_t_ns_ = 0;
  core::SimTimeNs last_uplink_ns_ = 0;
  bool started_ = false;      // mission auto start done (or a take-off was commanded)
  bool initialized_ = false;  // first update seen
  bool has_counter_ = false;
  std::uint32_t last_counter_ = 0;
  double speed_override_mps_ = 0.0;  // 0: none
  double altitude_demand_m_ = 0.0;  // the altitude profile (rate limited, within limits)
  double altitude_trim_m_ = 0.0;    // integral trim added to it (Gains::altitude_integral_*)
  double heading_demand_rad_ = 0.0;
  Eigen::Vector2d target_ne_ = Eigen::Vector2d::Zero();
  Demand demand_;
  Status status_;
};

}  // namespace skyfed::guidance
