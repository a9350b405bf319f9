# Benchmark problem (docs/benchmarks.md): a fixed, versioned definition.
# Raise 'version' whenever anything below changes: records of another
# version no longer count on resume.
name: swing_k6_moon
version: 1
description: >-
  The seed's swing step of leg 1 on the Moon with K = 6 via points (times and heights), 200 samples, positive actuator work.
lander: embedded
gravity: moon
energy: {metric: positive_work}
problem:
  type: swing_via_points
  leg: 1
  duration: 100          # s
  step_length: 0.1       # m
  via_points: 6
  samples: 200
dimension: 13
constraints: 1399
best_known:
  objective: -1e9
  solver: none
  seed: 0
  budget: none
  date: 2026-12-16
  how: placeholder
