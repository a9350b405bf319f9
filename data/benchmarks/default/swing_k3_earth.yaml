# Benchmark problem (docs/benchmarks.md): a fixed, versioned definition.
# Raise 'version' whenever anything below changes: records of another
# version no longer count on resume.
name: swing_k3_earth
version: 1
description: >-
  The seed's swing step of leg 1 under Earth gravity (9.81 m/s^2, a ground test of the lander), K = 3 via points, 200 samples.
lander: embedded
gravity: earth
energy: {metric: positive_work}
problem:
  type: swing_via_points
  leg: 1
  duration: 100          # s
  step_length: 0.1       # m
  via_points: 3
  samples: 200
dimension: 7
constraints: 1399
best_known:
  objective: -1e9
  solver: none
  seed: 0
  budget: none
  date: 2026-12-16
  how: placeholder
