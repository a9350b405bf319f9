# Benchmark problem (docs/benchmarks.md): a fixed, versioned definition.
# Raise 'version' whenever anything below changes: records of another
# version no longer count on resume.
name: swing_slope10_moon
version: 1
description: >-
  The paper's swing step of leg 1 on a 10 degree slope on the Moon: the lander stands with its body parallel to the ground, so in its frame gravity (1.62 m/s^2) leans 10 degrees towards world -x (downhill); K = 3 via points, 200 samples.
lander: embedded
gravity: [-0.281309, 0.0, -1.595386]   # m/s^2: 1.62 (-sin 10 deg, 0, -cos 10 deg)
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
  objective: 1.794228454910117
  solver: nlopt:slsqp
  seed: 2                # instance k: start and seed from derive_run_seed(1, k)
  budget: 1000 (n + 1) evaluations, 20 s per run
  date: 2026-12-16
  how: >-
    best feasible run of a campaign of 10 seeded random starts each of ipopt,
    nlopt:slsqp and nlopt:cobyla (lander-gait bench data/benchmarks/default
    --solvers ipopt,nlopt:slsqp,nlopt:cobyla --runs 10 --budget 1000
    --max-wall-time 20 --jobs 2; 143 of its 150 runs finished within the
    10-minute limit, the last 7 COBYLA runs on swing_k3_earth did not)
