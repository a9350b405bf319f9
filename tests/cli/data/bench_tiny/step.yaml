# A small swing problem for the bench command's tests: K = 2, 40 samples.
name: step_k2
version: 1
description: Swing step of leg 1 on the Moon, K = 2 via points, 40 samples (tests).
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
best_known: {objective: 1.674529172, solver: nlopt:slsqp, seed: 1, budget: 10 (n + 1), date: 2026-12-16, how: the best of this suite's own 4 runs (lander-gait bench tests/cli/data/bench_tiny)}
