# Benchmark problem (docs/benchmarks.md): a fixed, versioned definition.
name: gait_crawl_slope10
version: 1
description: >-
  Crawl-gait timing walking straight up a 10 degree slope on the Moon (crawl_slope10.yaml): the phase durations and body
  shifts of data/gaits/crawl.yaml minimising the energy per metre, with
  stability, contact, leg-limit and clearance rows per phase (docs/gait.md).
lander: embedded
gravity: moon
energy: {metric: positive_work}
problem:
  type: gait_timing
  gait: crawl_slope10.yaml
  samples_per_phase: 4
  max_cycle_time: 60     # s
dimension: 16
constraints: 4433
best_known: {objective: -1e9, solver: none, seed: 0, budget: none, date: 2026-12-16, how: placeholder}
