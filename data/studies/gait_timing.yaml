# The reference lander's crawl on the Moon, level ground: phase durations and
# body shifts for the least electrical energy per metre, against the baseline
# gait (every phase 5 s, the gait file's shifts). docs/gait-timing.md.
name: gait_timing
description: >-
  Crawl-gait timing of the reference lander on the Moon: electrical energy per
  metre, statically stable (margin 5 cm), no slipping or pulling foot, leg limits.

lander: embedded

problem:
  type: gait_timing
  gait: ../gaits/crawl.yaml        # relative to this file; its gravity gives way to the study's lander
  objective: per_metre             # or per_cycle
  samples_per_phase: 10            # per phase; the gait file's 40 for the final figures
  # Every shift phase moves the body: the forward shifts stay within 25 +- 5 mm
  # (the closing fourth 25 +- 15 mm), so no shift phase is empty and its best
  # duration is a trade-off, not the shortest allowed. The feet's friction cone,
  # not the 0.1 s bound, stops a fast shift (docs/gait-timing.md, "Results").
  shift_forward_range: 0.005       # m
  shift_duration_bounds: [0.1, 12] # s
  swing_duration_bounds: [1, 24]   # s
  baseline_phase_duration: 5       # s, every phase of the baseline
  max_cycle_time: 60               # s
  min_stability_margin: 0.05       # m
  min_normal_force: 5              # N
  min_friction_margin: 0           # N
  clearance: 0.01                  # m at mid-swing

energy:
  metric: electrical

solvers:
  # Dense damped BFGS without bound relaxation (as data/studies/default.yaml):
  # Ipopt converges and agrees with SLSQP (docs/gait-timing.md, "Results"). The
  # budget only guards the main job's time.
  - name: ipopt
    starts: 1
    max_evaluations: 2000
    ipopt: {hessian_approximation: dense-bfgs, numeric_options: {bound_relax_factor: 0.0}}
  # SLSQP with the default screening (rows within 0.1 of their scale) ends
  # RoundoffLimited and infeasible here (a friction row of shift 4 joins late);
  # with the rows within 0.3 in from the start it ends feasible.
  - name: nlopt:slsqp
    starts: 1
    screening: {near: 0.3}

seed: 1
jobs: 2
