# Fuzz seed: few keys, earth gravity by name, no via points.
name: minimal
step_length: 0.1
start_offset: [0.0, -0.15]
gravity: earth
swing: {via_points: []}
sequence:
  - {leg: rear_right,  shift: [0.025,  0.30], shift_duration: 4.0, swing_duration: 8.0}
  - {leg: front_right, shift: [0.025,  0.00], shift_duration: 2.0, swing_duration: 8.0}
  - {leg: rear_left,   shift: [0.025, -0.30], shift_duration: 4.0, swing_duration: 8.0}
  - {leg: front_left,  shift: [0.025,  0.00], shift_duration: 2.0, swing_duration: 8.0}
