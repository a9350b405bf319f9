name: fuzz_seed
lander: ../reference_lander.yaml
problem:
  type: swing_via_points
  leg: 2
  via_points: 2
  duration: 40
  optimise_duration: true
  duration_bounds: [30, 60]
  step_length: 0.08
  samples: 50
  obstacles:
    - box: [0.02, 0.05, 0.01]
    - profile: {x: [0.01, 0.05, 0.09], h: [0, 0.03, 0]}
  start:
    - {time: 10, forward: 0.02, height: 0.04}
    - {time: 30, forward: 0.06, height: 0.04}
energy:
  metric: electrical
  smoothing: {enabled: true, power: 1e-3, velocity: 1e-4, force: 1e-6}
solvers:
  - ipopt
  - name: nlopt:slsqp
    label: slsqp
    starts: 2
    seed: 3
    max_evaluations: 100
sweeps:
  gravity: [moon, 2.5, [0, 0, -3.71]]
  step_length: [0.05, 0.1]
  obstacle_height: [0.01]
  duration: [50, 80]
