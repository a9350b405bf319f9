# A key-path sweep next to a named axis: the step duration (the swing
# problem's own axis, start times scale with it) against the mass of the
# main struts' sliding parts, a key of the embedded reference lander
# (3 x 2 sweep points x 1 solver = 6 runs, seconds). Writes plots/sweep.png:
# the best energy against the duration, one line per mass.
# Run it with
#   lander-gait study data/studies/sweep_key_paths.yaml
# Format: docs/studies.md ("sweeps").
name: sweep_key_paths
description: >-
  The paper's swing step of leg 1 over a 30 mm ridge for three step durations and two
  masses of the main struts' sliding parts (positive actuator work).

lander: embedded

problem:
  type: swing_via_points
  samples: 100
  limit_samples: 20
  obstacles:
    - profile: {x: [0.01, 0.05, 0.09], h: [0, 0.03, 0]}   # m, step frame
  clearance: 0.005       # m

energy:
  metric: positive_work

solvers:
  - name: nlopt:slsqp
    max_evaluations: 400

sweeps:
  duration: [80, 100, 120]                          # s
  lander.legs.leg.main.sliding_part.mass: [3, 6]    # kg (the file says 3)
