# The gait_timing study's problem (data/studies/gait_timing.yaml) with 4
# samples per phase, solved by Ipopt and two constrained NLopt algorithms
# from three starts each (run 0 from the baseline, runs 1-2 seeded random
# points in the bounds): do they reach the same optimum to 1e-4?
# docs/gait-timing.md, "Results". 90 s CPU (7 min wall on two busy shared cores).
name: gait_timing_solvers
description: >-
  Crawl-gait timing of the reference lander on the Moon (4 samples per phase):
  Ipopt, NLopt SLSQP and NLopt CCSAQ from three seeded starts each.

lander: embedded

problem:
  type: gait_timing
  gait: ../gaits/crawl.yaml        # relative to this file
  objective: per_metre
  samples_per_phase: 4             # the main job's 10 takes 2.5 times as long per run
  shift_forward_range: 0.005       # m, every shift phase moves the body (gait_timing.yaml)
  shift_duration_bounds: [0.1, 12] # s
  swing_duration_bounds: [1, 24]   # s
  baseline_phase_duration: 5       # s
  max_cycle_time: 60               # s
  min_stability_margin: 0.05       # m
  min_normal_force: 5              # N
  min_friction_margin: 0           # N
  clearance: 0.01                  # m at mid-swing

energy:
  metric: electrical

solvers:
  - name: ipopt
    starts: 3
    max_evaluations: 3000
    ipopt: {hessian_approximation: dense-bfgs, numeric_options: {bound_relax_factor: 0.0}}
  - name: nlopt:slsqp
    starts: 3
  # Conservative convex separable quadratic approximations (Svanberg's CCSA):
  # gradient-based with native inequality rows.
  - name: nlopt:ccsaq
    starts: 3
    max_evaluations: 3000

seed: 1
jobs: 2
