# Benchmark problem (docs/benchmarks.md): a fixed, versioned definition.
name: gait_crawl_slope10
version: 1
description: >-
  Crawl-gait timing walking straight up a 10 degree slope on the Moon with
  the friction-aware foot-force distribution (crawl_slope10.yaml: every
  stance foot's force inside its friction pyramid; with least squares the
  baseline's feet slip above about 2 degrees, hence gait_crawl_slope2): the
  phase durations and body shifts minimising the energy per metre, with
  stability, contact, leg-limit and clearance rows per phase (docs/gait.md).
  The shortest phases are longer than on level ground (1.5 s shifts, 2 s
  swings): faster phases leave no foot forces inside the cones, and the
  evaluation fails there.
lander: embedded
gravity: moon
energy: {metric: positive_work}
problem:
  type: gait_timing
  gait: crawl_slope10.yaml
  samples_per_phase: 4
  shift_duration_bounds: [1.5, 12] # s
  swing_duration_bounds: [2, 24]   # s
  max_cycle_time: 60     # s
dimension: 16
constraints: 4433
best_known:              # J/m, the objective as the solvers see it
  objective: 1108.4955054655065
  solver: nlopt:slsqp
  seed: 2                # instance k: start and seed from derive_run_seed(1, k)
  budget: 50 (n + 1) evaluations, 40 s per run
  date: 2026-12-16
  how: >-
    best feasible run of 3 seeded starts each of ipopt and nlopt:slsqp
    (lander-gait bench data/benchmarks/gait --problems gait_crawl_slope10
    --runs 3 --budget 50 --max-wall-time 40 --jobs 2, 6 runs in 83 s on the
    shared 2-core VM); SLSQP's instance 2 converged (FTOL_REACHED), instance 0
    ended 1e-7 above it, the three Ipopt runs within 2.4e-4 at the time cap;
    SLSQP's instance 1 stopped where the distribution has no solution
