#!/usr/bin/env bash
# The main job: install, build, then the default study on the embedded
# reference lander (the seed's swing step optimised with Ipopt and SLSQP).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
./build/problems/lander-gait study data/studies/default.yaml --output results/default
echo
sed -n '/^## Results/,/^## Seed reference/p' results/default/summary.md | sed '$d'
echo "Full summary, runs, trajectories and plots: results/default/"
