#!/usr/bin/env bash
# The main job (README.md): installs what is missing, builds, runs every case
# in cases/ with every native tangential model (the table of results), then the
# verification suite with the reference codes and its report:
# reports/latest/index.html and reports/latest/report.md.
# With DEMV_FULL=1 it first runs the work-precision sweeps and the stability
# study (about 30 minutes more) so that the report has those sections too.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
./build/bin/demv suite --out runs/suite cases/*.yaml
# the Chung & Ooi (2011) families with every native model (runs/families; about 3 minutes on 2 idle cores)
./build/bin/harness family cases/chung_ooi/*.yaml --codes native --jobs 2 --out runs/families
if [ "${DEMV_FULL:-0}" = "1" ]; then
  ./build/bin/harness sweep cases/oblique_binary_45.yaml --codes native,liggghts,lammps
  ./build/bin/harness sweep cases/oblique_wall_30.yaml --codes native,liggghts,lammps
  ./build/bin/harness stability --codes native,liggghts,lammps
fi
./build/bin/harness report
