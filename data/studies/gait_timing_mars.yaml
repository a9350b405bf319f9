# The reference lander's crawl on Mars (3.71 m/s^2) against its own baseline
# (every phase 5 s, the gait file's shifts), level ground, electrical energy
# per metre; the Moon point beside it for comparison. docs/gait-timing.md,
# "Mars and a 10 degree slope".
name: gait_timing_mars
description: >-
  Crawl-gait timing of the reference lander on Mars and on the Moon, each
  against its own baseline: electrical energy per metre.

lander: embedded

problem:
  type: gait_timing
  gait: ../gaits/crawl.yaml        # its gravity gives way to the study's (swept) gravity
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

energy:
  metric: electrical

solvers:
  - name: nlopt:slsqp
    starts: 1
    max_evaluations: 300
    screening: {near: 0.3}         # as the main job (with the default 0.1 SLSQP may end infeasible)

sweeps:
  gravity: [moon, mars]

seed: 1
jobs: 1
