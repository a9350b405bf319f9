# The whole gait problem of the reference lander's crawl on the Moon, level
# ground: the main job's phase durations and body shifts (data/studies/
# gait_timing.yaml) plus the swing via points of all four legs (time, forward
# place and height of each of the three, per leg: 36 more variables), for the
# least electrical energy per metre against the baseline gait (every phase 5 s,
# the gait file's shifts and via points). docs/gait-timing.md, "The whole problem".
name: gait_timing_whole
description: >-
  Crawl-gait timing and every leg's swing via points of the reference lander on
  the Moon: electrical energy per metre, statically stable (margin 5 cm), no
  slipping or pulling foot, leg limits, swing clearance.

lander: embedded

problem:
  type: gait_timing
  gait: ../gaits/crawl.yaml        # relative to this file; its gravity gives way to the study's lander
  objective: per_metre
  samples_per_phase: 10            # 1.5 min; 40 (8 min) for the figure to quote: coarse grids flatter free via points (docs)
  # The main job's formulation: every shift phase moves the body (forward
  # shifts 25 +- 5 mm), shifts from 0.1 s (docs/gait-timing.md, "Results").
  shift_forward_range: 0.005       # m
  shift_duration_bounds: [0.1, 12] # s
  swing_duration_bounds: [1, 24]   # s
  baseline_phase_duration: 5       # s, every phase of the baseline
  optimise_via_points: true        # every leg's via points as variables
  max_cycle_time: 60               # s
  min_stability_margin: 0.05       # m
  min_normal_force: 5              # N
  min_friction_margin: 0           # N
  clearance: 0.01                  # m at mid-swing

energy:
  metric: electrical

solvers:
  # As the main job: dense damped BFGS without bound relaxation; SLSQP with the
  # rows within 0.3 of their scale screened in from the start.
  - name: ipopt
    starts: 1
    max_evaluations: 2000
    ipopt: {hessian_approximation: dense-bfgs, numeric_options: {bound_relax_factor: 0.0}}
  - name: nlopt:slsqp
    starts: 1
    screening: {near: 0.3}

seed: 1
jobs: 2
