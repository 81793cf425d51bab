# The default mission's plan (deploy/scenarios/sprite-survey.yaml; issue 9): take off from the
# ground station's site to 30 m, three 200 m survey lanes 40 m apart at 10 m/s with fly-over
# turns, then home at 30 m and land (guidance.md "Plan format"; thesis §1.1 studies (f), (k), (l),
# §2.12 "waypoint navigation beyond visual range").
mission:
  home: {north_m: 0, east_m: 0, ground_altitude_m: 0, return_altitude_m: 30}
  takeoff: {altitude_m: 30, at: 0s}
  speed_mps: 10
  acceptance_radius_m: 5
  turn: fly_over
  waypoints:
    - {north_m: 200, east_m: 0}
    - {north_m: 200, east_m: 40}
    - {north_m: 0, east_m: 40}
    - {north_m: 0, east_m: 80}
    - {north_m: 200, east_m: 80}
  finish: return_home
  at_home: land
