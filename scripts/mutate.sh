#!/usr/bin/env bash
# Mutation testing: the suite's power to see wrong physics. Seeds each bug of
# scripts/mutants.txt, one at a time, into a scratch copy of the committed tree
# (a git worktree under $DEMV_MUTANT_DIR, default /tmp/demv-mutants), rebuilds,
# and runs the gates (below, cheapest first): the oracles alone, then the stored
# baselines. A mutant is killed by the first gate that fails; ctest stops at
# its first failing test. Prints a table and the score,
# and writes it to $DEMV_MUTANT_DIR/mutants.csv.
#   bash scripts/mutate.sh [ID ...]        (default: every mutant; IDs run in the order given)
# Minutes per mutant: a kernel header rebuilds the engine's instantiations.
set -uo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
root=${DEMV_MUTANT_DIR:-/tmp/demv-mutants}
work="$root/work"
mkdir -p "$root"
rev=$(git rev-parse HEAD)
# the scratch worktree stays between runs (an interrupted run resumes with an incremental build);
# `git worktree remove --force $work` removes it
if git -C "$work" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  git -C "$work" reset --quiet --hard && git -C "$work" checkout --quiet --detach "$rev" \
    || { echo "mutate: cannot bring $work to $rev" >&2; exit 2; }
else
  rm -rf "$work"
  git worktree prune
  git worktree add --detach "$work" "$rev" >/dev/null || { echo "mutate: cannot create the scratch worktree" >&2; exit 2; }
fi
trap 'git -C "$work" reset --quiet --hard' EXIT  # no mutant left behind
# -O1: a mutant rebuilds most of the code, in about two thirds of the time of -O3; no benchmarks
cmake -S "$work" -B "$work/build" -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-O1 -DNDEBUG" \
  -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON -DDEMV_CASE_TESTS=OFF > "$root/configure.log" 2>&1 \
  || { tail -20 "$root/configure.log"; exit 2; }
cmake --build "$work/build" -j"$(nproc)" > "$root/build.log" 2>&1 || { tail -20 "$root/build.log"; exit 2; }
export DEMV_BUILD_DIR="$work/build" DEMV_REFERENCE_CACHE="$root/reference-cache"

# the gates, cheapest first; prints the first that fails (empty: the mutant survives)
#   oracles  : `harness verify --no-baseline` on every case (its analytical oracles
#              and the cross-code replicas, liggghts:proposed included), with demv
#              and the plugin alone rebuilt; then the C++ tests are built and the
#              C++ unit tests run; the plugin against native proposed and its own
#              ledger (label liggghts-plugin); the Chung & Ooi theory (benchmark-published)
#   baselines: `harness verify` with the stored baselines on every case
ctest_gate() {  # LABEL [EXCLUDE]: the first failing test of the label, if any
  local label=$1 exclude=${2:-}
  local args=(-L "$label" --stop-on-failure -j"$(nproc)")
  [ -n "$exclude" ] && args+=(-E "$exclude")
  if ! (cd "$work/build" && ctest "${args[@]}" > "$root/ctest.log" 2>&1); then
    echo "$label $(grep -m1 -E '^[[:space:]]+[0-9]+ - .*\((Failed|SEGFAULT|Timeout|Exception|Subprocess aborted)\)' "$root/ctest.log" | sed -E 's/^[[:space:]]*[0-9]+ - ([^ ]+).*/\1/')"
  fi
}
verify_one() {  # CASE FLAG: one case; its name into verify.failed when it fails (xargs then starts no more)
  [ -s "$root/verify.failed" ] && return 0
  (cd "$work" && "$work/build/bin/harness" verify "$1" $2 > "$root/verify.$(basename "$1" .yaml).log" 2>&1) \
    || { basename "$1" .yaml >> "$root/verify.failed"; return 255; }
}
export -f verify_one
export root work
verify_gate() {  # --no-baseline or nothing: the cases, as many at a time as there are cores
  local flag=${1:-}
  rm -f "$root"/verify.*
  printf '%s\n' "$work"/cases/*.yaml | xargs -P"$(nproc)" -I{} bash -c 'verify_one "$1" "$2"' _ {} "$flag" 2>/dev/null
  [ -s "$root/verify.failed" ] && echo "verify $(head -1 "$root/verify.failed")$([ -n "$flag" ] && echo " (oracles)")"
  return 0
}
first_failure() {
  local mode=$1 by=""  # oracles | baselines
  if [ "$mode" = oracles ]; then
    by=$(verify_gate --no-baseline); [ -n "$by" ] && { echo "$by"; return; }
    cmake --build "$work/build" -j"$(nproc)" > "$root/build.log" 2>&1 || { echo "C++ tests do not compile"; return; }
    by=$(ctest_gate unit '^python\.'); [ -n "$by" ] && { echo "$by"; return; }
    if [ -f "$work/build/lib/libdemv_liggghts.so" ]; then
      by=$(ctest_gate liggghts-plugin); [ -n "$by" ] && { echo "$by"; return; }
    fi
    by=$(ctest_gate benchmark-published); [ -n "$by" ] && { echo "$by"; return; }
  else
    verify_gate
  fi
}
# what the verify gate runs: demv, and the plugin when it is built
engine_targets=(demv)
[ -f "$work/build/lib/libdemv_liggghts.so" ] && engine_targets+=(demv_liggghts)

echo "id,killed_without_baselines_by,killed_with_baselines_by" > "$root/mutants.csv"
printf "%-30s %-42s %-42s %s\n" "mutant" "killed by (oracles only)" "killed by (with baselines)" "time"
total=0; killed_o=0; killed_b=0
# the mutants to run: the IDs given, in their order, or every one of the list
if [ $# -gt 0 ]; then
  lines=()
  for want in "$@"; do
    line=$(grep -m1 "^$want|" "$repo/scripts/mutants.txt") || { echo "mutate: no mutant $want in scripts/mutants.txt" >&2; exit 2; }
    lines+=("$line")
  done
else
  mapfile -t lines < <(grep -v -E '^(#|$)' "$repo/scripts/mutants.txt")
fi
for line in "${lines[@]}"; do
  IFS='|' read -r id file script what <<< "$line"
  total=$((total + 1))
  t_mutant=$(date +%s)
  cp "$work/$file" "$root/original"
  sed -i -e "$script" "$work/$file"
  if cmp -s "$work/$file" "$root/original"; then
    printf "%-30s %s\n" "$id" "NOT APPLIED: the pattern no longer matches $file"
    continue
  fi
  if ! cmake --build "$work/build" -j"$(nproc)" --target "${engine_targets[@]}" > "$root/build.log" 2>&1; then
    by_o="does not compile"; by_b="does not compile"
  else
    by_o=$(first_failure oracles)
    by_b="$by_o"  # the baselines are checked on top of the oracles
    [ -z "$by_o" ] && by_b=$(first_failure baselines)
  fi
  cp "$root/original" "$work/$file"
  [ -n "$by_o" ] && killed_o=$((killed_o + 1))
  [ -n "$by_b" ] && killed_b=$((killed_b + 1))
  printf "%-30s %-42s %-42s %ss\n" "$id" "${by_o:-SURVIVES}" "${by_b:-SURVIVES}" "$(( $(date +%s) - t_mutant ))"
  echo "$id,${by_o:-survives},${by_b:-survives}" >> "$root/mutants.csv"
done
echo "score: $killed_o of $total killed by the oracles alone, $killed_b of $total with the baselines"
