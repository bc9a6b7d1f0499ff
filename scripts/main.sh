#!/usr/bin/env bash
# The main job (README.md): installs what is missing, builds, runs every case
# in cases/ with every native tangential model (the table of results), then the
# verification suite with the reference codes and its report:
# reports/latest/index.html and reports/latest/report.md.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
./build/bin/demv suite --out runs/suite cases/*.yaml
./build/bin/harness report
