# Unit tests (GoogleTest), label `unit`.
include(GoogleTest)

set(DEMV_UNIT_TESTS
  test_slip_fraction
  test_proposed_regimes
  test_hertz_impact
  test_linear_impact
  test_energy_convergence
  test_stock_ledger
  test_bad_input
  test_run_outputs
  test_neighbor_list
  test_particles_file
  test_domain
  test_threads
  test_memory_order
  test_hostile_input
  test_properties
  test_determinism
  test_lanes
  test_rolling
  test_blocked_sum
)

foreach(t ${DEMV_UNIT_TESTS})
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE demv_core GTest::gtest_main)
  target_compile_options(${t} PRIVATE ${DEMV_WARNINGS})
  target_compile_definitions(${t} PRIVATE DEMV_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DEMV_BIN="$<TARGET_FILE:demv>")
  gtest_discover_tests(${t} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endforeach()
# the lane tests at the build's own width too (FixedLanes<W> for the others)
target_compile_options(test_lanes PRIVATE ${DEMV_SIMD_FLAGS})
