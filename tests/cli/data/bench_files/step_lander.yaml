# A small swing problem on a lander file (tests): K = 2, 40 samples.
name: step_lander
version: 1
description: Swing step of leg 1 of the reference lander file on the Moon, K = 2 via points, 40 samples (tests).
lander: ../../../../data/reference_lander.yaml
gravity: moon
energy: {metric: positive_work}
problem:
  type: swing_via_points
  leg: 1
  via_points: 2
  duration: 100
  step_length: 0.1
  samples: 40
  limit_samples: 10
dimension: 5
constraints: 279
best_known: {objective: 1.674529172, solver: nlopt:slsqp, seed: 1, budget: 10 (n + 1), date: 2026-12-16, how: as tests/cli/data/bench_tiny/step.yaml (the same problem)}
