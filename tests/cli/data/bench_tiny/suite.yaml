# The bench command's test suite: one small problem, two NLopt solvers, 2 runs.
name: tiny
version: 1
problems: [step.yaml]
solvers: [nlopt:slsqp, nlopt:cobyla]
runs: 2
budgets: [10]
max_wall_time: 0
