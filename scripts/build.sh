#!/usr/bin/env bash
# Configures and builds the project (Release) into build/. The contact lanes take the widest
# instruction set this CPU has (CMakeLists.txt DEMV_SIMD; DEMV_SIMD=portable|avx2|avx512|native
# in the environment chooses another); every choice gives the same bits.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -z "${DEMV_SIMD:-}" ]; then
  if grep -qw avx512f /proc/cpuinfo && grep -qw avx512dq /proc/cpuinfo && grep -qw avx512vl /proc/cpuinfo && grep -qw avx512bw /proc/cpuinfo; then
    DEMV_SIMD=avx512
  elif grep -qw avx2 /proc/cpuinfo && grep -qw fma /proc/cpuinfo && grep -qw bmi2 /proc/cpuinfo; then
    DEMV_SIMD=avx2
  else
    DEMV_SIMD=portable
  fi
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DDEMV_SIMD="$DEMV_SIMD" > build.configure.log 2>&1 || { cat build.configure.log; exit 1; }
rm -f build.configure.log
cmake --build build -j"$(nproc)"
