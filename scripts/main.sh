#!/usr/bin/env bash
# The main job (README.md): installs what is missing, builds, runs every case
# in cases/ with every native tangential model and prints the table of results.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
./build/bin/demv suite --out runs/suite cases/*.yaml
