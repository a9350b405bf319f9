# A problem type nobody registered (tests/cli).
name: unknown_problem_type
problem:
  type: walking
solvers: [nlopt:slsqp]
