# Benchmark problem (docs/benchmarks.md): a fixed, versioned definition.
# Raise 'version' whenever anything below changes: records of another
# version no longer count on resume.
name: swing_box_moon
version: 1
description: >-
  The paper's swing step of leg 1 on the Moon over a 30 mm box obstacle between 30 and 70 mm of the step (5 mm clearance), K = 3 via points, 200 samples.
lander: embedded
gravity: moon
energy: {metric: positive_work}
problem:
  type: swing_via_points
  leg: 1
  duration: 100          # s
  step_length: 0.1       # m
  via_points: 3
  samples: 200
  obstacles:
    - box: [0.03, 0.07, 0.03]   # m: x_start, x_end, height (step frame)
  clearance: 0.005       # m
dimension: 7
constraints: 1399
best_known:              # J, the objective as the solvers see it (smoothed positive work)
  objective: 2.188273259643587
  solver: ipopt
  seed: 7                # instance k: start and seed from derive_run_seed(1, k)
  budget: 1000 (n + 1) evaluations, 20 s per run
  date: 2026-12-16
  how: >-
    best feasible run of a campaign of 10 seeded random starts each of ipopt,
    nlopt:slsqp and nlopt:cobyla (lander-gait bench data/benchmarks/default
    --solvers ipopt,nlopt:slsqp,nlopt:cobyla --runs 10 --budget 1000
    --max-wall-time 20 --jobs 2; 143 of its 150 runs finished within the
    10-minute limit, the last 7 COBYLA runs on swing_k3_earth did not)
