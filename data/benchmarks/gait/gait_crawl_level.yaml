# Benchmark problem (docs/benchmarks.md): a fixed, versioned definition.
name: gait_crawl_level
version: 2
description: >-
  Crawl-gait timing on level ground on the Moon: the phase durations and body
  shifts of data/gaits/crawl.yaml minimising the energy per metre, with
  stability, contact, leg-limit and clearance rows per phase (docs/gait.md).
lander: embedded
gravity: moon
energy: {metric: positive_work}
problem:
  type: gait_timing
  gait: ../../gaits/crawl.yaml   # relative to this file
  samples_per_phase: 4
  max_cycle_time: 60     # s
dimension: 16
constraints: 4433
best_known:              # J/m, the objective as the solvers see it
  objective: 1037.2993757520794
  solver: nlopt:ccsaq
  seed: 10               # instance k: start and seed from derive_run_seed(1, k)
  budget: 200 (n + 1) evaluations, 120 s per run
  date: 2026-12-16
  how: >-
    best feasible run (Converged, 180 evaluations) of 12 seeded starts each
    of ipopt, nlopt:slsqp and nlopt:ccsaq (nice -n 5 lander-gait bench
    data/benchmarks/gait --solvers ipopt,nlopt:slsqp,nlopt:ccsaq --runs 12
    --budget 200 --max-wall-time 120 --jobs 2, run in stages of 4 seeds with
    --resume; 144 runs of the four problems in 2560 s on the shared 2-core
    VM, load average 6.3 to 10.5); 36 of its 36 runs ended feasible, 31
    within tau = 1e-3 of this value (12 ipopt, 12 nlopt:slsqp, 7
    nlopt:ccsaq). Version 1's 917.7553064003919 came from an earlier program
    whose smoothed objective differed (f_0 was 1452.71, now 1650.83: the
    smoothed motoring step and the gait_timing smoothing widths changed
    since), so it no longer bounds this objective
