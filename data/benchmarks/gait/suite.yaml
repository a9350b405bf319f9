# The crawl-gait benchmark suite (docs/benchmarks.md): the timing problem of
# issue 12 on level ground, on a 2 degree slope (least-squares foot forces),
# on a 10 degree slope (friction-aware foot forces; version 2 added it), and
# with the swing via points of all four legs. A gait run takes tens of seconds (a swing run
# about one), so it is a suite of its own:
#   lander-gait bench data/benchmarks/gait --jobs 2
name: gait
version: 3               # 3: best-known values from a 144-run campaign (problems at version 2)
description: >-
  Crawl-gait timing of the reference lander (level, 2 and 10 degree slopes,
  with every leg's swing via points): Ipopt against NLopt's SLSQP.
problems:
  - gait_crawl_level.yaml
  - gait_crawl_slope2.yaml
  - gait_crawl_slope10.yaml
  - gait_crawl_vias.yaml
solvers:
  - ipopt
  - nlopt:slsqp
runs: 15
budgets: [10]            # x (n + 1)
max_wall_time: 60        # s per run
feasibility_tolerance: 1e-6
seed: 1
