#!/usr/bin/env bash
# The test command (README.md): installs what is missing, builds, runs every
# test label that gates a change, then the same C++ code built with
# AddressSanitizer + UndefinedBehaviorSanitizer (scripts/sanitize.sh, build-asan/)
# over the `unit` label (scripts/sanitize.sh alone: `unit` and `verification`). DEMV_SANITIZE=0 skips the
# sanitizer step (it is part of CI: .ci/run calls this script).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
GATING_LABELS="unit reference verification report benchmark-published liggghts-plugin"
(cd build && ctest --output-on-failure -j"$(nproc)" -L "^(${GATING_LABELS// /|})\$")
if [ "${DEMV_SANITIZE:-1}" != 0 ]; then
  t0=$(date +%s)
  # the unit label keeps CI within 30 minutes; `bash scripts/sanitize.sh address` alone adds verification.
  # The threaded stepper's bit test runs for one model under the sanitizers (it is one template for every
  # model; the gating run above checks all three): the other two took 146 s of its 285 s of tests (2 cores: 2 x 285 s)
  SANITIZE_LABELS="${SANITIZE_LABELS:-^unit\$}" \
    SANITIZE_EXCLUDE="${SANITIZE_EXCLUDE-ThreadsGiveTheSameBits.AtEveryStep/.(liggghts_history|lammps_mindlin_rescale_force).}" \
    bash scripts/sanitize.sh address
  echo "test: the ASan/UBSan build and its tests took $(( $(date +%s) - t0 )) s"
fi
