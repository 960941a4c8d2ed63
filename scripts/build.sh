#!/usr/bin/env bash
# Configures and builds RA-Nav Bench in build/ (Release, -O2 -ffp-contract=off).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build build -j "$jobs"
