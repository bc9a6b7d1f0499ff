#!/usr/bin/env bash
# Sanitizer builds (issue 13), each in its own build folder.
#   bash scripts/sanitize.sh [address]   AddressSanitizer + UndefinedBehaviorSanitizer (GCC, build-asan/):
#                                        builds everything, runs the ctest labels `unit` and `verification`
#   bash scripts/sanitize.sh thread      ThreadSanitizer over the threaded engine (build-tsan/): clang-14
#                                        with LLVM's libomp and its TSan tool Archer, so OpenMP's own
#                                        synchronisation is known to TSan; runs test_threads
# Any sanitizer report fails the test that triggered it (halt_on_error).
# SANITIZE_LABELS overrides the labels of the address build (a ctest -L regex),
# SANITIZE_EXCLUDE (a ctest -E regex) leaves tests out.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-address}
jobs=$(nproc)
case "$mode" in
  address)
    build=build-asan
    # -O0: the stepper's 160 instantiations compile in less than half the time of -O1 (one
    # instantiation file: 32 s against 71 s), for tests that run slower; ASan sees as much.
    # DEMV_NO_FORCED_INLINE (model/kernel/inline.h): no always_inline/flatten, which at -O0 with ASan
    # made one unit of the lane stepper take over 5 minutes and 3 GB (37 s without)
    flags="-O0 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined -DDEMV_NO_FORCED_INLINE"
    cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON \
      -DDEMV_REFERENCE_CACHE_DIR="$PWD/build/reference-cache" -DDEMV_BUILD_LIGGGHTS_PLUGIN=OFF \
      -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" > "$build.configure.log" 2>&1 \
      || { cat "$build.configure.log"; exit 1; }
    rm -f "$build.configure.log"
    cmake --build "$build" -j"$jobs"
    # LIGGGHTS runs `tangential proposed` with the main build's (uninstrumented) plugin: the sanitizers check
    # demv's own processes, and an ASan library cannot be preloaded into the stock binary
    export DEMV_LIGGGHTS_PLUGIN=${DEMV_LIGGGHTS_PLUGIN:-$PWD/build/lib/libdemv_liggghts.so}
    export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1:abort_on_error=1:detect_stack_use_after_return=1}
    export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
    labels=${SANITIZE_LABELS:-^(unit|verification)\$}
    exclude=${SANITIZE_EXCLUDE:-}
    cd "$build"
    ctest --output-on-failure -j"$jobs" -L "$labels" ${exclude:+-E "$exclude"}
    ;;
  thread)
    build=build-tsan
    flags="-O1 -g -fno-omit-frame-pointer -fsanitize=thread"
    cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_CXX_FLAGS="$flags" \
      -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" -DDEMV_CASE_TESTS=OFF > "$build.configure.log" 2>&1 \
      || { cat "$build.configure.log"; exit 1; }
    rm -f "$build.configure.log"
    cmake --build "$build" --target test_threads -j"$jobs"
    archer=/usr/lib/llvm-14/lib/libarcher.so
    [ -f "$archer" ] || { echo "sanitize: $archer missing (Debian libomp-14-dev); OpenMP would give false reports" >&2; exit 1; }
    export OMP_TOOL_LIBRARIES=$archer
    # Debian's libomp is not built with TSan: its own locks at thread-pool start-up show as races inside
    # libomp (no demv frame on top); scripts/tsan.supp ignores what libomp calls, Archer the rest of OpenMP
    export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/scripts/tsan.supp}
    export ARCHER_OPTIONS=${ARCHER_OPTIONS:-verbose=1}
    "$build/bin/test_threads"
    ;;
  *)
    echo "usage: bash scripts/sanitize.sh [address|thread]" >&2
    exit 2
    ;;
esac
