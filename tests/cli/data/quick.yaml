# A study that runs in a fraction of a second (tests/cli).
name: quick
problem:
  type: swing_via_points
  samples: 60
  limit_samples: 20
energy:
  metric: positive_work
solvers:
  - name: nlopt:slsqp
    max_evaluations: 20
plots: false
