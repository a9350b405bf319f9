# The reference crawl gait (data/gaits/crawl.yaml) walking straight up a 10
# degree slope with the friction-aware foot-force distribution (benchmark
# problem gait_crawl_slope10; a copy of data/gaits/slope10.yaml, fixed with
# the benchmark). Format: docs/gait.md. SI units (m, s, rad).
name: reference crawl on a 10 degree slope
step_length: 0.10            # m, every foot (and the body) moves this far forward per cycle
start_offset: [0.0, -0.15]   # m, body (forward, sideways) at t = 0 from its place over the home feet
gravity: moon                # optional: overrides the lander's gravity (moon, mars, earth or [gx, gy, gz])
ground:
  slope: 0.174533            # rad (10 degrees); the ground rises by tan(slope) along slope_direction
  slope_direction: 0.0       # rad, azimuth of the uphill direction from world x towards y
  friction_coefficient: 0.8  # Coulomb mu at the feet (regolith)
distribution: friction-aware # foot forces inside every stance foot's friction cone (default least-squares)
distribution_facets: 8       # facets of the pyramid inscribed in each cone
distribution_min_normal_force: 1.0  # N, every stance foot presses at least this hard
samples_per_phase: 40
static_stability: true       # the centre of mass must stay inside the support polygon
swing:
  via_points:                # fractions of the swing's duration and length; height in m above the step line
    - {time: 0.2, forward: 0.05792, height: 0.02}
    - {time: 0.4, forward: 0.31744, height: 0.05}
    - {time: 0.8, forward: 0.94208, height: 0.02}
sequence:                    # swing order; before each swing the body shifts by [forward, sideways] m
  - {leg: rear_right,  shift: [0.025,  0.30], shift_duration: 4.0, swing_duration: 8.0}
  - {leg: front_right, shift: [0.025,  0.00], shift_duration: 2.0, swing_duration: 8.0}
  - {leg: rear_left,   shift: [0.025, -0.30], shift_duration: 4.0, swing_duration: 8.0}
  - {leg: front_left,  shift: [0.025,  0.00], shift_duration: 2.0, swing_duration: 8.0}
