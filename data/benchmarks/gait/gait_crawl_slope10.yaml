# Benchmark problem (docs/benchmarks.md): a fixed, versioned definition.
name: gait_crawl_slope10
version: 2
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
  objective: 1108.200311354091
  solver: nlopt:ccsaq
  seed: 4                # instance k: start and seed from derive_run_seed(1, k)
  budget: 200 (n + 1) evaluations, 120 s per run
  date: 2026-12-16
  how: >-
    best feasible run (Converged, 305 evaluations) of 12 seeded starts each
    of ipopt, nlopt:slsqp and nlopt:ccsaq (nice -n 5 lander-gait bench
    data/benchmarks/gait --solvers ipopt,nlopt:slsqp,nlopt:ccsaq --runs 12
    --budget 200 --max-wall-time 120 --jobs 2, run in stages of 4 seeds with
    --resume; 144 runs of the four problems in 2560 s on the shared 2-core
    VM, load average 6.3 to 10.5); 24 of its 36 runs ended feasible, 17
    within tau = 1e-3 of this value (8 ipopt, 4 nlopt:slsqp, 5 nlopt:ccsaq).
    Version 1 had 1108.4955054655065 from 3 starts each of ipopt and
    nlopt:slsqp at 50 (n + 1), 40 s per run
