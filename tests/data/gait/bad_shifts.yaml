# Fuzz seed: a gait the reader refuses (the sideways shifts do not add up to 0).
name: bad shifts
step_length: 0.1
swing: {via_points: [{time: 0.3, forward: 0.2, height: 0.03}, {time: 0.7, forward: 0.8, height: 0.03}]}
sequence:
  - {leg: rear_right,  shift: [0.025,  0.30], shift_duration: 4.0, swing_duration: 8.0}
  - {leg: front_right, shift: [0.025,  0.10], shift_duration: 2.0, swing_duration: 8.0}
  - {leg: rear_left,   shift: [0.025, -0.30], shift_duration: 4.0, swing_duration: 8.0}
  - {leg: front_left,  shift: [0.025,  0.00], shift_duration: 2.0, swing_duration: 8.0}
