#!/usr/bin/env bash
# Mutation testing: the suite's power to see wrong physics. Seeds each bug of
# scripts/mutants.txt, one at a time, into a scratch copy of the committed tree
# (a git worktree under $DEMV_MUTANT_DIR, default /tmp/demv-mutants), rebuilds,
# and runs the gates: the C++ unit tests, then `harness verify` on every case,
# first with the oracles alone (--no-baseline), then with the baselines. A
# mutant is killed by the first gate that fails. Prints a table and the score,
# and writes it to $DEMV_MUTANT_DIR/mutants.csv.
#   bash scripts/mutate.sh [ID ...]        (default: every mutant)
# Minutes per mutant: a kernel header rebuilds the engine's instantiations.
set -uo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
root=${DEMV_MUTANT_DIR:-/tmp/demv-mutants}
work="$root/work"
mkdir -p "$root"
git worktree remove --force "$work" >/dev/null 2>&1 || rm -rf "$work"
git worktree prune
git worktree add --detach "$work" HEAD >/dev/null || { echo "mutate: cannot create the scratch worktree" >&2; exit 2; }
trap 'cd "$repo"; git worktree remove --force "$work" >/dev/null 2>&1; git worktree prune' EXIT
cmake -S "$work" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DDEMV_CASE_TESTS=OFF > "$root/configure.log" 2>&1 \
  || { tail -20 "$root/configure.log"; exit 2; }
cmake --build "$work/build" -j"$(nproc)" > "$root/build.log" 2>&1 || { tail -20 "$root/build.log"; exit 2; }
export DEMV_BUILD_DIR="$work/build" DEMV_REFERENCE_CACHE="$root/reference-cache"

# the gates, in order; prints the first that fails (empty: the mutant survives)
first_failure() {
  local mode=$1  # oracles | baselines
  if [ "$mode" = oracles ]; then
    if ! (cd "$work/build" && ctest -L unit -E '^python\.' -j"$(nproc)" > "$root/unit.log" 2>&1); then
      echo "unit $(grep -m1 -E '^[[:space:]]+[0-9]+ - .*\((Failed|SEGFAULT|Timeout|Exception|Subprocess aborted)\)' "$root/unit.log" | sed -E 's/^[[:space:]]*[0-9]+ - ([^ ]+).*/\1/')"
      return
    fi
  fi
  local flag=""; [ "$mode" = oracles ] && flag="--no-baseline"
  for c in "$work"/cases/*.yaml; do
    (cd "$work" && "$work/build/bin/harness" verify "$c" $flag > "$root/verify.log" 2>&1) \
      || { echo "verify $(basename "$c" .yaml)$([ -n "$flag" ] && echo " (oracles)")"; return; }
  done
}

echo "id,killed_without_baselines_by,killed_with_baselines_by" > "$root/mutants.csv"
printf "%-30s %-42s %s\n" "mutant" "killed by (oracles only)" "killed by (with baselines)"
total=0; killed_o=0; killed_b=0
while IFS='|' read -r id file script what; do
  case "$id" in ''|'#'*) continue ;; esac
  if [ $# -gt 0 ] && ! printf '%s\n' "$@" | grep -qx "$id"; then continue; fi
  total=$((total + 1))
  cp "$work/$file" "$root/original"
  sed -i -e "$script" "$work/$file"
  if cmp -s "$work/$file" "$root/original"; then
    printf "%-30s %s\n" "$id" "NOT APPLIED: the pattern no longer matches $file"
    continue
  fi
  if ! cmake --build "$work/build" -j"$(nproc)" > "$root/build.log" 2>&1; then
    by_o="does not compile"; by_b="does not compile"
  else
    by_o=$(first_failure oracles)
    by_b="$by_o"  # the baselines are checked on top of the oracles
    [ -z "$by_o" ] && by_b=$(first_failure baselines)
  fi
  cp "$root/original" "$work/$file"
  [ -n "$by_o" ] && killed_o=$((killed_o + 1))
  [ -n "$by_b" ] && killed_b=$((killed_b + 1))
  printf "%-30s %-42s %s\n" "$id" "${by_o:-SURVIVES}" "${by_b:-SURVIVES}"
  echo "$id,${by_o:-survives},${by_b:-survives}" >> "$root/mutants.csv"
done < "$repo/scripts/mutants.txt"
echo "score: $killed_o of $total killed by the oracles alone, $killed_b of $total with the baselines"
