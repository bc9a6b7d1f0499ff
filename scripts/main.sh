#!/usr/bin/env bash
# The main job (README.md): installs what is missing, builds, runs every case
# in cases/ with every native tangential model (the table of results), then the
# verification suite with the reference codes and its report:
# reports/latest/index.html and reports/latest/report.md.
# Before the report it runs a small work-precision sweep (one case, three
# models, every code) and a small stability study (cases/stability/quick.yaml,
# native), so the report always has those sections; with DEMV_FULL=1 the full
# sweeps and the whole stability study instead (about 30 minutes more).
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
else
  ./build/bin/harness sweep cases/oblique_binary_45.yaml --codes native,liggghts,lammps \
    --models proposed,liggghts_history,lammps_mindlin --points 8 --repeats 1
  ./build/bin/harness stability --families cases/stability/quick.yaml --codes native
fi
./build/bin/harness report
