#!/usr/bin/env bash
# The main job: install, build, then the default gait-timing study on the
# embedded reference lander (a walking lander's crawl cycle on the Moon:
# phase durations and body shifts for the least electrical energy per metre,
# against the baseline gait with every phase 5 s). docs/gait-timing.md.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
./build/problems/lander-gait study data/studies/gait_timing.yaml --output results/gait_timing
echo
sed -n '/^## Results/,$p' results/gait_timing/summary.md
echo "Full summary, runs, gait series and plots: results/gait_timing/"
