# Benchmark problem (docs/benchmarks.md): a fixed, versioned definition.
name: gait_crawl_vias
version: 1
description: >-
  Crawl-gait timing on level ground on the Moon with the swing via points of all four legs: the phase durations, body
  shifts and every leg's via points of data/gaits/crawl.yaml minimising the energy per metre, with
  stability, contact, leg-limit and clearance rows per phase (docs/gait.md).
lander: embedded
gravity: moon
energy: {metric: positive_work}
problem:
  type: gait_timing
  gait: ../../gaits/crawl.yaml   # relative to this file
  samples_per_phase: 4
  max_cycle_time: 60     # s
  optimise_via_points: true
dimension: 52
constraints: 4433
best_known:              # J/m, the objective as the solvers see it
  objective: 865.7264119529614
  solver: nlopt:slsqp
  seed: 2                # instance k: start and seed from derive_run_seed(1, k)
  budget: 50 (n + 1) evaluations, 40 s per run
  date: 2026-12-16
  how: >-
    best feasible run of 3 seeded starts each of ipopt and nlopt:slsqp
    (lander-gait bench data/benchmarks/gait --runs 3 --budget 50
    --max-wall-time 40 --jobs 2, 18 runs in 286 s on the shared 2-core VM);
    the best runs stopped at the time cap: a longer campaign may improve it
