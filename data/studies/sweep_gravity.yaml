# The paper step over the default study's obstacle on the Moon, Mars and
# Earth: the same lander and problem at three gravities (3 sweep points x
# 2 solvers x 2 starts = 12 runs), with 200 samples to keep it quick.
# Run it with
#   lander-gait study data/studies/sweep_gravity.yaml
# Format: docs/studies.md.
name: sweep_gravity
description: >-
  The paper's swing step of leg 1 over a 25 mm trapezoidal obstacle at lunar, Martian and
  terrestrial gravity (positive actuator work).

lander: embedded

problem:
  type: swing_via_points
  leg: 1
  via_points: 3
  duration: 100          # s
  step_length: 0.1       # m
  samples: 200
  obstacles:
    - profile: {x: [0.02, 0.04, 0.06, 0.08], h: [0, 0.025, 0.025, 0]}   # m
  clearance: 0.005       # m

energy:
  metric: positive_work

solvers:
  - name: ipopt
    starts: 2
    # The library's Ipopt defaults (dense damped BFGS, no bound relaxation):
    # 2764 objective evaluations over the 6 runs against 32130 with L-BFGS
    # (docs/optimisation.md section 9).
  - name: nlopt:slsqp
    starts: 2

seed: 1
jobs: 2

sweeps:
  gravity: [moon, mars, earth]   # 1.62, 3.71, 9.81 m/s^2
