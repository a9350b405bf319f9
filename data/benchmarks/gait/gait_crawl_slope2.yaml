# Benchmark problem (docs/benchmarks.md): a fixed, versioned definition.
name: gait_crawl_slope2
version: 1
description: >-
  Crawl-gait timing walking straight up a 2 degree slope on the Moon (crawl_slope2.yaml; at 5 and 10 degrees the force distribution lets stance feet of the baseline slip, so the contact rows cannot all hold): the phase durations and body
  shifts of data/gaits/crawl.yaml minimising the energy per metre, with
  stability, contact, leg-limit and clearance rows per phase (docs/gait.md).
lander: embedded
gravity: moon
energy: {metric: positive_work}
problem:
  type: gait_timing
  gait: crawl_slope2.yaml
  samples_per_phase: 4
  max_cycle_time: 60     # s
dimension: 16
constraints: 4433
best_known:              # J/m, the objective as the solvers see it
  objective: 929.6404057232741
  solver: nlopt:slsqp
  seed: 2                # instance k: start and seed from derive_run_seed(1, k)
  budget: 50 (n + 1) evaluations, 40 s per run
  date: 2026-12-16
  how: >-
    best feasible run of 3 seeded starts each of ipopt and nlopt:slsqp
    (lander-gait bench data/benchmarks/gait --problems gait_crawl_slope2
    --runs 3 --budget 50 --max-wall-time 40 --jobs 2, 6 runs in 109 s on the
    shared 2-core VM); a longer campaign may improve it
