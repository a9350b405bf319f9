# Two sweep points over a key of the embedded lander, in a second (tests/cli).
name: quick_sweep
problem:
  type: swing_via_points
  samples: 60
  limit_samples: 20
energy:
  metric: positive_work
solvers:
  - name: nlopt:slsqp
    max_evaluations: 20
sweeps:
  lander.legs.leg.main.sliding_part.mass: [3, 4]
