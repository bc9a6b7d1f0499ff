# libFuzzer targets (clang; scripts/fuzz.sh configures build-fuzz with
# -fsanitize=fuzzer-no-link,address,undefined for everything and links these
# with -fsanitize=fuzzer).
foreach(t fuzz_case fuzz_particles_csv)
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE demv_core)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()
