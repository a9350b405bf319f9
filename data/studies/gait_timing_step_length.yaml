# The main job's problem (data/studies/gait_timing.yaml) with the step length
# as a variable too, 4 samples per phase: does the lander walk on a longer or
# a shorter step than its gait file's 0.1 m, and what stops it?
# docs/gait-timing.md, "The step length as a variable".
name: gait_timing_step_length
description: >-
  Crawl-gait timing and step length of the reference lander on the Moon:
  electrical energy per metre, statically stable (margin 5 cm), no slipping or
  pulling foot, leg limits.

lander: embedded

problem:
  type: gait_timing
  gait: ../gaits/crawl.yaml
  objective: per_metre
  samples_per_phase: 4
  optimise_step_length: true
  step_length_bounds: [0.05, 0.6]   # m, around the gait file's 0.1 m
  shift_forward_range: 0.005        # m: forward shifts 1-3 within 25 +- 5 mm; the closing fourth takes the rest of the step
  shift_duration_bounds: [0.1, 12]  # s
  swing_duration_bounds: [1, 24]    # s
  baseline_phase_duration: 5        # s
  max_cycle_time: 60                # s
  min_stability_margin: 0.05        # m
  min_normal_force: 5               # N
  min_friction_margin: 0            # N
  clearance: 0.01                   # m at mid-swing

energy:
  metric: electrical

solvers:
  - name: ipopt
    starts: 1
    max_evaluations: 2000
    ipopt: {hessian_approximation: dense-bfgs, numeric_options: {bound_relax_factor: 0.0}}
  - name: nlopt:slsqp
    starts: 1
    screening: {near: 0.3}

seed: 1
jobs: 2
