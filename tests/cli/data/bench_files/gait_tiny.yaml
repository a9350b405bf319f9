# A small gait-timing problem on the reference crawl gait file (tests).
name: gait_tiny
version: 1
description: Crawl-gait timing of data/gaits/crawl.yaml on the Moon, 2 samples per phase (tests).
lander: embedded
gravity: moon
energy: {metric: positive_work}
problem:
  type: gait_timing
  gait: ../../../../data/gaits/crawl.yaml   # relative to this file
  samples_per_phase: 2
  max_cycle_time: 60     # s
dimension: 16
constraints: 2657
best_known: {objective: 1, solver: none, seed: 0, budget: none, date: 2026-12-16, how: a bound below f_0 for the tests (not optimised)}
