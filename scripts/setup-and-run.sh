#!/usr/bin/env bash
# The README's main command: installs what is missing, builds build/ranav,
# reproduces the paper's experiments into results/paper/ (REPORT.md) and runs
# every shipped scenario with every planner.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh -DRANAV_BUILD_TESTS=OFF
jobs=$(nproc 2>/dev/null || echo 2)
build/ranav reproduce --jobs "$jobs" --out results/paper
scenarios=$(ls scenarios/sample_*.json scenarios/scene*.json | paste -sd, -)
build/ranav bench --scenarios "$scenarios" --planners straight,astar,dstar,ego,ranav-rastar,ranav \
  --trials 10 --jobs "$jobs" --out results/runs/shipped
