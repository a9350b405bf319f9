# Another quick study, with another solver label (tests/cli: stale files).
name: quick_other
problem:
  type: swing_via_points
  samples: 60
  limit_samples: 20
energy:
  metric: positive_work
solvers:
  - name: nlopt:slsqp
    label: other_label
    max_evaluations: 20
plots: false
