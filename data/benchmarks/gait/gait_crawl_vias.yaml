# Benchmark problem (docs/benchmarks.md): a fixed, versioned definition.
name: gait_crawl_vias
version: 2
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
  objective: 901.9613493987125
  solver: nlopt:slsqp
  seed: 9                # instance k: start and seed from derive_run_seed(1, k)
  budget: 200 (n + 1) evaluations, 120 s per run
  date: 2026-12-16
  how: >-
    best feasible run (MaxTime, 1686 evaluations) of 12 seeded starts each
    of ipopt, nlopt:slsqp and nlopt:ccsaq (nice -n 5 lander-gait bench
    data/benchmarks/gait --solvers ipopt,nlopt:slsqp,nlopt:ccsaq --runs 12
    --budget 200 --max-wall-time 120 --jobs 2, run in stages of 4 seeds with
    --resume; 144 runs of the four problems in 2560 s on the shared 2-core
    VM, load average 6.3 to 10.5); 9 of its 36 runs ended feasible, 2 within
    tau = 1e-3 of this value (2 nlopt:slsqp). Version 1's 865.7264119529614
    came from an earlier program whose smoothed objective differed (f_0 was
    1452.71, now 1650.83: the smoothed motoring step and the gait_timing
    smoothing widths changed since), so it no longer bounds this objective
