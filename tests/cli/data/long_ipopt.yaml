# Long enough that a signal always lands mid-run: Ipopt in forked workers
# (tests/cli/signal_test.sh).
name: long_ipopt
problem:
  type: swing_via_points
  samples: 400
energy:
  metric: electrical
solvers:
  - name: ipopt
    starts: 40
jobs: 2
plots: false
