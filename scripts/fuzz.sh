#!/usr/bin/env bash
# Fuzzing (issue 13): builds the libFuzzer targets of model/fuzz with clang-14
# and -fsanitize=fuzzer,address,undefined in build-fuzz/, seeds their corpora
# from cases/, and runs each for a bounded time.
#   bash scripts/fuzz.sh                 (FUZZ_SECONDS per target, default 120)
#   FUZZ_SECONDS=600 bash scripts/fuzz.sh
#   bash scripts/fuzz.sh fuzz_case       (one target)
# A crash, a time-out (an input that takes more than FUZZ_TIMEOUT seconds,
# default 2) or a sanitizer report stops the target and leaves the input in
# build-fuzz/artifacts/; turn it into a regression test in
# model/tests/test_hostile_input.cpp (label `unit`). Exit status: 0 when no
# target found anything.
set -uo pipefail
cd "$(dirname "$0")/.."
seconds=${FUZZ_SECONDS:-120}
timeout=${FUZZ_TIMEOUT:-2}
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_case fuzz_particles_csv)
build=build-fuzz
flags="-O1 -g -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_CXX_FLAGS="$flags" -DDEMV_FUZZ=ON -DDEMV_CASE_TESTS=OFF > "$build.configure.log" 2>&1 \
  || { cat "$build.configure.log"; exit 2; }
rm -f "$build.configure.log"
cmake --build "$build" --target "${targets[@]}" -j"$(nproc)" || exit 2

# seed corpora: every case file (and a few with overrides after a NUL), the head of every particles CSV
mkdir -p "$build/corpus/fuzz_case" "$build/corpus/fuzz_particles_csv" "$build/artifacts"
for f in cases/*.yaml cases/*/*.yaml; do cp "$f" "$build/corpus/fuzz_case/seed_$(basename "$f")"; done
for f in cases/normal_binary_hertz.yaml cases/oblique_wall_45.yaml; do
  { cat "$f"; printf '\0time.dt=2e-9\0particles.0.velocity=[1,0,0]\0contact.tangential=none'; } \
    > "$build/corpus/fuzz_case/seed_set_$(basename "$f")"
done
for f in cases/*/*.csv; do head -c 4000 "$f" | sed '$d' > "$build/corpus/fuzz_particles_csv/seed_$(basename "$f")"; done
# and a spreadsheet's export: a byte-order mark, CRLF, quoted names and values, "" for a quote
printf '\xef\xbb\xbf"id","material","radius","x","y","z","vx"\r\n"1","gl""ass, blue","1e-3","0","0","0","-0.5"\r\n2,glass,1e-3,0.01,0,0,0\r\n' \
  > "$build/corpus/fuzz_particles_csv/seed_quoted.csv"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
for t in "${targets[@]}"; do
  echo "fuzz: $t for ${seconds} s (time-out ${timeout} s an input)"
  "$build/bin/$t" "$build/corpus/$t" -max_total_time="$seconds" -timeout="$timeout" -max_len=16384 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$build/artifacts/$t-" > "$build/$t.log" 2>&1
  rc=$?
  runs=$(grep -m1 'stat::number_of_executed_units' "$build/$t.log" | awk '{print $2}')
  cov=$(grep -E '^#[0-9]+' "$build/$t.log" | tail -1 | grep -oE 'cov: [0-9]+' )
  if [ $rc -ne 0 ]; then
    status=1
    echo "fuzz: $t FOUND something (exit $rc) after ${runs:-?} executions; input in $build/artifacts/; log $build/$t.log:"
    grep -E 'ERROR|SUMMARY|escaped|timeout|runtime error' "$build/$t.log" | head -10
  else
    echo "fuzz: $t nothing found in ${runs:-?} executions (${cov:-cov: ?}), corpus $(ls "$build/corpus/$t" | wc -l) inputs"
  fi
done
exit $status
