# One problem, many algorithms: Ipopt, the gradient-based SLSQP, the
# derivative-free COBYLA and the global DIRECT-L (every variable of the swing
# problem has finite bounds; a global algorithm also needs an evaluation
# budget). One start each, from the paper's own via points, so the
# summary compares what each algorithm makes of the same start. Run it with
#   lander-gait study data/studies/compare_solvers.yaml
# Format: docs/studies.md.
name: compare_solvers
description: >-
  The paper's swing step over a 25 mm trapezoidal obstacle (200 samples): gradient-based,
  derivative-free and global algorithms from the same start.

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
  - name: nlopt:slsqp          # gradient-based, equality and inequality rows natively
  - name: nlopt:cobyla         # derivative-free, constraints natively
    max_evaluations: 5000
  - name: nlopt:direct_l       # global (DIRECT-L), constraints through AUGLAG
    max_evaluations: 20000

seed: 1
jobs: 2
agreement_tolerance: 1e-3
