# A key-path sweep with a value the strict reader refuses at sweep point 2 (tests/cli).
name: bad_key_path
problem:
  type: swing_via_points
  samples: 60
  limit_samples: 20
solvers:
  - name: nlopt:slsqp
    max_evaluations: 5
plots: false
sweeps:
  problem.samples: [60, 2]
