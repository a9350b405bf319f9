# Benchmark problem (docs/benchmarks.md): a fixed, versioned definition.
# Raise 'version' whenever anything below changes: records of another
# version no longer count on resume.
name: swing_box_moon
version: 2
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
  objective: 2.190924555717288
  solver: ipopt
  seed: 4                # instance k: start and seed from derive_run_seed(1, k)
  budget: 50 (n + 1) evaluations, 30 s per run
  date: 2026-12-16
  how: >-
    best feasible run of the default campaign, 15 seeded random starts each
    of ipopt, nlopt:slsqp and nlopt:cobyla (lander-gait bench --jobs 2 -o DIR
    --no-plots: 225 runs in 239 s on the shared 2-core VM, load average 4 to
    7). Version 1's 2.188273259643587 came from an earlier program whose
    smoothed objective differed (f_0 was 2.72999, now 2.72117: the default
    smoothing widths changed since), so it no longer bounds this objective
