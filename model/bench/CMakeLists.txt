# bench_kernel: nanoseconds per contact evaluation of every tangential model, with the energy-ledger
# terms and without (Google Benchmark; built when the top level finds `benchmark`, Debian
# libbenchmark-dev). Not a test: run build/bin/bench_kernel by hand.
add_executable(bench_kernel bench_kernel.cpp)
target_link_libraries(bench_kernel PRIVATE demv_kernel benchmark::benchmark)
target_compile_options(bench_kernel PRIVATE ${DEMV_WARNINGS} ${DEMV_SIMD_FLAGS})
