# The default study: the paper's swing step (K = 3 via points, 100 s, 400
# samples) over a 30 mm ridge, minimising the positive actuator work
# with Ipopt and NLopt SLSQP, 3 starts each. Run it with
#   lander-gait study data/studies/default.yaml
# (its run time: docs/studies.md, "Measured"). Format: docs/studies.md.
name: default
description: >-
  The paper's swing step of leg 1 over a 30 mm ridge; Ipopt against SLSQP.

lander: embedded

problem:
  type: swing_via_points
  leg: 1                 # 1..4
  via_points: 3          # K
  duration: 100          # s
  step_length: 0.1       # m
  samples: 400
  obstacles:
    - profile: {x: [0.01, 0.05, 0.09], h: [0, 0.03, 0]}   # m, step frame: a ridge under the step
  clearance: 0.005       # m, above the obstacle

energy:
  metric: positive_work

solvers:
  - name: ipopt
    starts: 3
    # The library's Ipopt defaults: dense damped BFGS through eval_h for these
    # 7 variables (677 objective evaluations over the 3 starts against 1352
    # with L-BFGS) and no bound relaxation (with Ipopt's own 1e-8 the solvers
    # disagree at 1e-4): docs/optimisation.md section 9.
  - name: nlopt:slsqp
    starts: 3

seed: 1
jobs: 2
