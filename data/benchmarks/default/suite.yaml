# The default benchmark suite (docs/benchmarks.md). Run it with
#   lander-gait bench data/benchmarks/default --jobs 2
# Budgets are objective evaluations in multiples of (n + 1); every solver
# runs from the same seeded random start per instance (seed index).
name: default
version: 2               # 2: best-known values of the current objective (problems at version 2)
description: >-
  Swing steps of leg 1 (the paper's step with 3 and 6 via points, over a box,
  on a 10 degree slope, under Earth gravity): Ipopt against NLopt's SLSQP
  (gradient-based) and COBYLA (derivative-free). Add others with --solvers,
  e.g. --solvers ipopt,nlopt:mma,nlopt:ccsaq.
problems:
  - swing_k3_moon.yaml
  - swing_k6_moon.yaml
  - swing_box_moon.yaml
  - swing_slope10_moon.yaml
  - swing_k3_earth.yaml
solvers:
  - ipopt
  - nlopt:slsqp
  - name: nlopt:cobyla
    options: {initial_step: 0.01}
runs: 15
budgets: [50]            # x (n + 1): 400 evaluations for n = 7
max_wall_time: 30        # s per run
feasibility_tolerance: 1e-6
seed: 1
