# The default mission (README "A first run", docs/quickstart.md; issue 9). SPRITE takes off from
# the ground station's site, climbs to 30 m and flies a survey of three 200 m lanes at 10 m/s in a
# 5 m/s wind with light Dryden turbulence and one discrete gust. At 60 s a scheduled 30 s radio
# silence (both directions) cuts the link: the onboard recorder stores the telemetry, guidance
# enters the lost-link procedure after 15 s without an uplink (hold 10 s, then return home) and
# resumes the survey when the ground's heartbeats get through again at 90 s; the stored packets
# are played back at 30 % of the 19.2 kbit/s downlink. The mission ends with return home and a
# landing; guidance then ends the run (outcome "completed").
# Federates are separate processes; `skyfed run --realtime` is the rehearsal with the web ground
# station (address and command token printed at start).
name: sprite-survey
seed: 42
federation:
  domain: 17
  step: 10ms
  duration: 6min            # upper bound; the run ends when guidance reports "landed"
  pacing: afap
  on_federate_loss: abort
  profile: local
federates:
  vehicle/sprite-1: {period: 1}
  environment: {period: 1}
  guidance/sprite-1: {period: 5}
  link: {period: 1}
  ground: {period: 1}
  recorder: {period: 1}
vehicles:
  sprite-1:
    model: ../vehicles/sprite.yaml
    initial: {position_ned_m: [0, 0, 0], attitude_deg: [0, 0, 0], velocity_body_mps: [0, 0, 0]}
environment:
  atmosphere: {model: isa1976}
  wind: {steady_ned_mps: [5, 0, 0]}
  gusts: [{at: 40s, shape: one_minus_cosine, duration: 2s, velocity_ned_mps: [0, 3, 0]}]
  turbulence: {model: dryden, intensity: light, span_m: 1.6}
guidance:
  plan: ../plans/sprite_survey.yaml
  lost_link: {enabled: true, timeout: 15s, hold: 10s, then: return_home, at_home: hold,
              on_uplink: resume}
  end_run: landed
telemetry:
  dictionary: ../telemetry/sprite.yaml
  key_file: ../keys/demo.key
  onboard: {playback_share: 0.3, store_capacity_bytes: 262144}
link:
  ground_station: {position_ned_m: [0, 0, -2], max_range_m: 5000}
  downlink: {rate_bps: 19200, overhead_bytes: 12, latency: 2ms, jitter: 1ms, queue_bytes: 16384}
  uplink: {rate_bps: 2400, overhead_bytes: 12, latency: 2ms, queue_bytes: 2048}
  silence: [{from: 60s, for: 30s, direction: both}]
ground:
  heartbeat_period: 1s
