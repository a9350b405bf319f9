# The reference lander's crawl straight up a 10 degree slope (data/gaits/slope10.yaml:
# friction-aware foot forces, which the least-squares distribution breaks by
# letting the feet slip above about 2 degrees) on the Moon, against its own
# baseline (every phase 5 s, the gait file's shifts), electrical energy per
# metre. docs/gait-timing.md, "Mars and a 10 degree slope".
name: gait_timing_slope10
description: >-
  Crawl-gait timing of the reference lander up a 10 degree slope on the Moon
  (friction-aware foot forces) against its own baseline: electrical energy per metre.

lander: embedded

problem:
  type: gait_timing
  gait: ../gaits/slope10.yaml
  objective: per_metre
  samples_per_phase: 4             # cheap; 10 for the main job's figures
  shift_forward_range: 0.005       # m, as the main job (every shift phase moves the body)
  # Longer shortest phases than on level ground: with [0.5, 12] and [1, 24] s
  # SLSQP's first step reaches phases so fast that no foot forces inside the
  # friction cones exist, and the evaluation fails (docs/gait-timing.md).
  shift_duration_bounds: [1.5, 12] # s
  swing_duration_bounds: [2, 24]   # s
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

seed: 1
jobs: 1
