# SPRITE telemetry and command dictionary (format: docs/telemetry.md "Dictionary format").
# Field values are engineering units; integer wire types carry engineering = offset + scale*raw.
# Property names are those the SPRITE vehicle registers (body/, air/, sensors/, fcs/), guidance's
# status (guidance/) and the onboard telemetry side (tm/); the vehicle checks they exist at start.
name: sprite
description: SPRITE coaxial twin-rotor helicopter, downlink ~5.6 kbit/s before link overhead

telemetry:
  packets:
    - name: nav
      apid: 0x010
      period: 100ms
      priority: 1
      description: position, earth-axes velocity, attitude and body rates (thesis §2 conventions)
      fields:
        - {property: body/x_m, type: f32, unit: m}
        - {property: body/y_m, type: f32, unit: m}
        - property: body/altitude_m
          type: i16
          unit: m
          scale: 0.05           # ±1638 m in 5 cm steps
          limits: {alarm_low: -2.0, warning_high: 120.0, alarm_high: 150.0, persistence_count: 3}
        - {property: body/vn_mps, type: i16, unit: m/s, scale: 0.01}
        - {property: body/ve_mps, type: i16, unit: m/s, scale: 0.01}
        - {property: body/vd_mps, type: i16, unit: m/s, scale: 0.01}
        - property: body/phi_rad
          type: i16
          unit: rad
          scale: 1.0e-4         # ±3.2767 rad covers ±pi
          limits: {alarm_low: -0.6, warning_low: -0.35, warning_high: 0.35, alarm_high: 0.6,
                   persistence_count: 3}
        - property: body/theta_rad
          type: i16
          unit: rad
          scale: 1.0e-4
          limits: {alarm_low: -0.6, warning_low: -0.35, warning_high: 0.35, alarm_high: 0.6,
                   persistence_count: 3}
        - {property: body/psi_rad, type: i16, unit: rad, scale: 1.0e-4}
        - {property: body/p_rps, type: i16, unit: rad/s, scale: 1.0e-3}
        - {property: body/q_rps, type: i16, unit: rad/s, scale: 1.0e-3}
        - {property: body/r_rps, type: i16, unit: rad/s, scale: 1.0e-3}

    - name: air
      apid: 0x011
      period: 200ms
      priority: 2
      description: air data and body velocity; sensed altitude
      fields:
        - property: air/airspeed_mps
          type: u16
          unit: m/s
          scale: 0.01
          limits: {warning_high: 20.0, alarm_high: 25.0, persistence_count: 5}
        - {property: air/alpha_rad, type: i16, unit: rad, scale: 1.0e-4}
        - {property: air/beta_rad, type: i16, unit: rad, scale: 1.0e-4}
        - {property: body/u_mps, type: i16, unit: m/s, scale: 0.01}
        - {property: body/v_mps, type: i16, unit: m/s, scale: 0.01}
        - {property: body/w_mps, type: i16, unit: m/s, scale: 0.01}
        - {property: sensors/altitude_m, type: i16, unit: m, scale: 0.05}

    - name: fcs
      apid: 0x013
      period: 500ms
      priority: 3
      description: onboard analog control loop servo voltages (thesis §2.12)
      fields:
        - {property: fcs/roll/servo_v, type: i16, unit: V, scale: 1.0e-3}
        - {property: fcs/pitch/servo_v, type: i16, unit: V, scale: 1.0e-3}
        # SPRITE names its yaw and collective loops after what they hold: heading, altitude.
        - {name: fcs/yaw/servo_v, property: fcs/heading/servo_v, type: i16, unit: V, scale: 1.0e-3}
        - {name: fcs/collective/servo_v, property: fcs/altitude/servo_v, type: i16, unit: V,
           scale: 1.0e-3}

    - name: guidance
      apid: 0x020
      period: 500ms
      priority: 1
      description: guidance mode and progress along the plan
      fields:
        - {property: guidance/mode, type: u8, unit: "-"}
        - {property: guidance/waypoint, type: i16, unit: "-"}    # -1: no active waypoint
        - property: guidance/cross_track_m
          type: i16
          unit: m
          scale: 0.01
          limits: {alarm_low: -25.0, warning_low: -10.0, warning_high: 10.0, alarm_high: 25.0,
                   persistence_count: 4}
        - {property: guidance/distance_to_go_m, type: f32, unit: m}
        - property: guidance/time_since_uplink_s
          type: u16
          unit: s
          scale: 0.1
          limits: {warning_high: 10.0, alarm_high: 20.0}

    - name: onboard
      apid: 0x030
      period: 1s
      priority: 2
      description: onboard telemetry side - last command executed, store-and-forward backlog
      fields:
        - {property: tm/last_command_opcode, type: u16, unit: "-"}
        - {property: tm/last_command_counter, type: u32, unit: "-"}
        - property: tm/stored_packets
          type: u32
          unit: "-"
          limits: {warning_high: 2000, alarm_high: 8000}

commands:
  apids: {vehicle: 0x060, guidance: 0x061}
  list:
    # Guidance (opcodes as federates/guidance/types.h Opcode).
    - {name: heartbeat, opcode: 0, consumer: guidance, description: proves the uplink}
    - name: goto_waypoint
      opcode: 1
      consumer: guidance
      arguments:
        - {name: index, type: u16, min: 0, max: 1023}
    - {name: hold_here, opcode: 2, consumer: guidance}
    - {name: resume, opcode: 3, consumer: guidance}
    - {name: return_home, opcode: 4, consumer: guidance}
    - {name: land, opcode: 5, consumer: guidance}
    - name: replace_plan
      opcode: 6
      consumer: guidance
      description: upload a new plan (record order as guidance kWaypointArgs)
      repeated:
        name: waypoints
        max_count: 32
        fields:
          - {name: north_m, type: f32, unit: m, min: -50000, max: 50000}
          - {name: east_m, type: f32, unit: m, min: -50000, max: 50000}
          - {name: altitude_m, type: i16, unit: m, scale: 0.1, min: -100, max: 3000}
          - {name: speed_mps, type: u16, unit: m/s, scale: 0.01, min: 0, max: 25}
          - {name: hold_s, type: f32, unit: s, min: -1, max: 86400}   # negative: hold forever
          - {name: turn, type: u8, min: 0, max: 1}                    # 0 fly_by, 1 fly_over
          - {name: acceptance_radius_m, type: u16, unit: m, scale: 0.1, min: 0.5, max: 500}
    - name: set_speed
      opcode: 7
      consumer: guidance
      arguments:
        - {name: speed_mps, type: u16, unit: m/s, scale: 0.01, min: 0, max: 25}
    - {name: takeoff, opcode: 8, consumer: guidance}

    # Vehicle (onboard telemetry side).
    - name: set_telemetry_rate
      opcode: 0x100
      consumer: vehicle
      description: new period of one telemetry packet; 0 stops it
      arguments:
        - {name: apid, type: u16, min: 0, max: 2046}
        - {name: period_ms, type: u32, unit: ms, min: 0, max: 600000}
    - name: playback_stored
      opcode: 0x101
      consumer: vehicle
      description: downlink stored packets (flag 'stored' set), oldest first; 0 means all
      arguments:
        - {name: max_packets, type: u32, min: 0, max: 1000000}
    - {name: clear_store, opcode: 0x102, consumer: vehicle}
