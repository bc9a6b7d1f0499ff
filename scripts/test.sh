#!/usr/bin/env bash
# The test command (README.md): installs what is missing, builds, runs every
# test label that gates a change.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
GATING_LABELS="unit reference verification report benchmark-published liggghts-plugin"
cd build
ctest --output-on-failure -j"$(nproc)" -L "^(${GATING_LABELS// /|})\$"
