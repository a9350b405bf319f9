# The trade-off of energy per metre against cycle time for the reference
# lander's crawl on the Moon, level ground, electrical metric: the cycle time
# is fixed (an equality) at each sweep point, and SLSQP finds the best phase
# durations and body shifts for it. The summary's "Best over the sweep" table
# gives each point's energy and its split (holding, friction, motion), and
# plots/sweep.png the curve. docs/gait-timing.md, "Energy against cycle time".
name: gait_timing_cycle_time
description: >-
  Crawl-gait energy per metre against a fixed cycle time (reference lander,
  Moon, level ground, electrical): the curve and its interior minimum.

lander: embedded

problem:
  type: gait_timing
  gait: ../gaits/crawl.yaml
  objective: per_metre
  samples_per_phase: 4             # cheap; the free optimum moves by 0.5 s from 4 to 10 samples
  # The main job's formulation: every shift phase moves the body (forward
  # shifts 25 +- 5 mm), shifts from 0.1 s (docs/gait-timing.md, "Results").
  shift_forward_range: 0.005       # m
  shift_duration_bounds: [0.1, 12] # s
  swing_duration_bounds: [1, 24]   # s
  baseline_phase_duration: 5       # s: one baseline (40 s cycle) for every point
  cycle_time: 12                   # s, swept below
  min_stability_margin: 0.05       # m
  min_normal_force: 5              # N
  min_friction_margin: 0           # N

energy:
  metric: electrical

solvers:
  - name: nlopt:slsqp
    starts: 1
    max_evaluations: 300
    screening: {near: 0.3}         # as the main job (with the default 0.1 SLSQP may end infeasible)

sweeps:
  problem.cycle_time: [7, 8, 10, 12, 14, 18, 24, 32]

seed: 1
jobs: 1
