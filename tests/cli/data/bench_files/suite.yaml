# A suite whose problems name their own files (a lander file, a gait file):
# the campaign copies them into inputs/ with their SHA-256 (tests/cli/paper_tests.cmake).
name: files
version: 1
problems: [step_lander.yaml, gait_tiny.yaml]
solvers: [nlopt:cobyla]
runs: 1
budgets: [1]
max_wall_time: 0
