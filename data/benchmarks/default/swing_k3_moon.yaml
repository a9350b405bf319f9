# Benchmark problem (docs/benchmarks.md): a fixed, versioned definition.
# Raise 'version' whenever anything below changes: records of another
# version no longer count on resume.
name: swing_k3_moon
version: 1
description: >-
  The paper's swing step of leg 1 on the Moon: 0.1 m forward in 100 s, K = 3 via points (times and heights), 200 samples, positive actuator work; stroke, Hooke-angle, force and power limits and ground clearance.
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
dimension: 7
constraints: 1399
best_known:              # J, the objective as the solvers see it (smoothed positive work)
  objective: 1.6398738901325007
  solver: ipopt
  seed: 8                # instance k: start and seed from derive_run_seed(1, k)
  budget: 1000 (n + 1) evaluations, 20 s per run
  date: 2026-12-16
  how: >-
    best feasible run of a campaign of 10 seeded random starts each of ipopt,
    nlopt:slsqp and nlopt:cobyla (lander-gait bench data/benchmarks/default
    --solvers ipopt,nlopt:slsqp,nlopt:cobyla --runs 10 --budget 1000
    --max-wall-time 20 --jobs 2; 143 of its 150 runs finished within the
    10-minute limit, the last 7 COBYLA runs on swing_k3_earth did not)
