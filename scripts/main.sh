#!/usr/bin/env bash
# The main job on the embedded reference lander: install, build, run.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
mkdir -p results
./build/problems/lander-gait forces --trajectory seed --output results/seed_step_forces.csv
