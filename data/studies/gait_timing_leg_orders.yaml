# Every distinct crawl order of the reference lander's four legs (up to the
# cycle's rotation: 6 orders), each against its own baseline (the order's
# gait, every phase 5 s): Moon, level ground, electrical energy per metre.
# The summary's "Best over the sweep" table is the leg-order table with the
# best order. docs/gait-timing.md, "Leg orders".
name: gait_timing_leg_orders
description: >-
  Crawl-gait timing of the reference lander for every distinct leg order:
  electrical energy per metre, the best order.

lander: embedded

problem:
  type: gait_timing
  gait: ../gaits/crawl.yaml
  objective: per_metre
  samples_per_phase: 4             # cheap; 10 for the main job's figures
  # The main job's formulation: every shift phase moves the body (forward
  # shifts 25 +- 5 mm), shifts from 0.1 s (docs/gait-timing.md, "Results").
  shift_forward_range: 0.005       # m
  shift_duration_bounds: [0.1, 12] # s
  swing_duration_bounds: [1, 24]   # s
  baseline_phase_duration: 5       # s
  max_cycle_time: 60               # s
  min_stability_margin: 0.05       # m
  min_normal_force: 5              # N
  min_friction_margin: 0           # N
  leg_order: all                   # every distinct order: sweeps 'leg_order' over 1..6

energy:
  metric: electrical

solvers:
  - name: nlopt:slsqp
    starts: 3                      # run 0 from each order's baseline, two seeded random starts
    max_evaluations: 300
    screening: {near: 0.3}         # as the main job (with the default 0.1 SLSQP may end infeasible)

seed: 1
jobs: 1
