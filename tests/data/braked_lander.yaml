# The reference lander (data/reference_lander.yaml) with a holding brake on
# every drive that carries the load at zero current below 0.2 mm/s, for the
# tests of the brake's smoothing width (tests/problems/study_hostile_input_test.cpp).
name: reference-lunar-lander-braked
gravity: moon                 # preset (moon 1.62, mars 3.71, earth 9.81 m/s^2) or [gx, gy, gz]
frame_tilt: 0.36651914291880922   # rad, paper's theta0 = 21 deg: X0 points outward and 21 deg below horizontal
limits:
  max_condition_number: 200   # of the actuator Jacobian db/dp
  min_hooke_cos: 0.1          # cos(theta_b) below this counts as Hooke gimbal lock
body:
  top_half_width: 0.70
  bottom_half_width: 0.40
  height: 0.78
  mass_properties:
    mass: 320.0
    com: [0.0, 0.0, 0.0]
    inertia: [48.5, 48.5, 64.5]
legs:
  placement: symmetric        # leg 1 given; legs 2..4 follow by the body's 4-fold symmetry
  first_azimuth: 0.78539816339744831   # rad (45 deg): leg 1 is front left, body x is forward
  mount_position: [0.388908729652601, 0.388908729652601, 0.0]   # U1 of leg 1 in the body frame
  names: [front_left, rear_left, rear_right, front_right]
  leg:
    home_foot: [1.36362196595156, -0.761928562251342, 0]   # standing foot in O0: 1.0 m outward, 1.2 m below U1
    main:
      fixed_length: 1.0       # B1
      stroke: [0.25, 0.85]    # b1
      force_limit: 2000.0
      power_limit: 400.0
      actuator:               # ball screw + DC motor (docs/energy.md)
        friction: {coulomb: 15.0, static_force: 22.0, stribeck_velocity: 0.002, stribeck_exponent: 2.0, viscous: 150.0, load_coefficient: 0.05}
        drive: {lead: 0.004, gear_ratio: 5.0, efficiency_forward: 0.9, efficiency_backward: 0.8, torque_constant: 0.05,
                resistance: 0.5, no_load_current: 0.15, holding_brake: true, brake_speed: 2.0e-4, regeneration_efficiency: 0.0}
      fixed_part:             # link 1: outer tube, motor and ball screw
        mass: 6.0
        com: [0.5, 0.0, 0.0]
        inertia: [0.012, 0.51, 0.51]
      sliding_part:           # link 2: inner tube and foot pad; frame origin at the foot
        mass: 3.0
        com: [-0.25, 0.0, 0.0]
        inertia: [0.006, 0.17, 0.17]
      hooke:                  # U1: its base frame is O0
        first_angle_limits: [-1.4, 0.6]
        second_angle_limits: [-0.9, 0.9]
        force_offset: 0.03    # c
        cross:
          mass: 0.5
          com: [0.0, 0.0, 0.0]
          inertia: [3.0e-4, 3.0e-4, 4.0e-4]
    aux_left:
      fixed_length: 0.60      # B2
      stroke: [0.10, 0.55]    # b2
      force_limit: 1500.0
      power_limit: 300.0
      actuator:
        friction: {coulomb: 10.0, static_force: 15.0, stribeck_velocity: 0.002, stribeck_exponent: 2.0, viscous: 100.0, load_coefficient: 0.05}
        drive: {lead: 0.003, gear_ratio: 5.0, efficiency_forward: 0.9, efficiency_backward: 0.8, torque_constant: 0.04,
                resistance: 0.7, no_load_current: 0.1, holding_brake: true, brake_speed: 2.0e-4, regeneration_efficiency: 0.0}
      ball: [0.0, -0.06, -0.04]   # S2 in O3
      fixed_part:
        mass: 2.5
        com: [0.3, 0.0, 0.0]
        inertia: [0.003, 0.076, 0.076]
      sliding_part:           # link 4, frame origin at the ball S2
        mass: 1.2
        com: [-0.2, 0.0, 0.0]
        inertia: [0.001, 0.017, 0.017]
      hooke:
        position: [0, -0.3, 0.3]   # U2 in O0
        rotation: [[0.933657080504595, 0.252477314659495, 0.254046573694603], [-0.243619829436019, 0.967602813959494, -0.0662885595199849], [-0.262552537083917, 0, 0.964917698703261]]   # columns: x, y, z of U2's base frame in O0
        first_angle_limits: [-0.8, 0.8]
        second_angle_limits: [-0.8, 0.8]
        force_offset: 0.02
        cross:
          mass: 0.3
          com: [0.0, 0.0, 0.0]
          inertia: [1.5e-4, 1.5e-4, 2.0e-4]
    aux_right:
      fixed_length: 0.60      # B3
      stroke: [0.10, 0.55]    # b3
      force_limit: 1500.0
      power_limit: 300.0
      actuator:
        friction: {coulomb: 10.0, static_force: 15.0, stribeck_velocity: 0.002, stribeck_exponent: 2.0, viscous: 100.0, load_coefficient: 0.05}
        drive: {lead: 0.003, gear_ratio: 5.0, efficiency_forward: 0.9, efficiency_backward: 0.8, torque_constant: 0.04,
                resistance: 0.7, no_load_current: 0.1, holding_brake: true, brake_speed: 2.0e-4, regeneration_efficiency: 0.0}
      ball: [0.0, 0.06, -0.04]    # S3 in O3
      fixed_part:
        mass: 2.5
        com: [0.3, 0.0, 0.0]
        inertia: [0.003, 0.076, 0.076]
      sliding_part:
        mass: 1.2
        com: [-0.2, 0.0, 0.0]
        inertia: [0.001, 0.017, 0.017]
      hooke:
        position: [0, -0.3, -0.3]   # U3 in O0
        rotation: [[0.933657080504595, 0.252477314659495, -0.254046573694603], [-0.243619829436019, 0.967602813959494, 0.0662885595199849], [0.262552537083917, 0, 0.964917698703261]]
        first_angle_limits: [-0.8, 0.8]
        second_angle_limits: [-0.8, 0.8]
        force_offset: 0.02
        cross:
          mass: 0.3
          com: [0.0, 0.0, 0.0]
          inertia: [1.5e-4, 1.5e-4, 2.0e-4]
