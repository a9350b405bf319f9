# Fuzz seed (fuzz/gait_fuzzer.cpp): the crawl on a 5 degree slope under Mars
# gravity given as a vector, with distribution weights and no stability check.
name: slope on mars
step_length: 0.08
start_offset: [0.0, -0.15]
gravity: [0.0, 0.0, -3.71]
ground: {slope: 0.087, slope_direction: 0.5, friction_coefficient: 0.9}
samples_per_phase: 12
static_stability: false
distribution_weights:
  front_left: [1.0, 2.0, 2.0]
  rear_right: [0.5, 1.0, 1.0]
swing:
  via_points:
    - {time: 0.5, forward: 0.5, height: 0.04}
sequence:
  - {leg: rear_right,  shift: [0.02,  0.30], shift_duration: 3.0, swing_duration: 6.0}
  - {leg: front_right, shift: [0.02,  0.00], shift_duration: 1.5, swing_duration: 6.0}
  - {leg: rear_left,   shift: [0.02, -0.30], shift_duration: 3.0, swing_duration: 6.0}
  - {leg: front_left,  shift: [0.02,  0.00], shift_duration: 1.5, swing_duration: 6.0}
