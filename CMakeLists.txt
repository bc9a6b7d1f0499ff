cmake_minimum_required(VERSION 3.20)
project(demv LANGUAGES CXX)

# demv: a verification harness for DEM contact models (see README.md).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(GTest REQUIRED)
find_package(OpenMP REQUIRED)  # threads of the stepper (model/engine/stepper.h); comes with GCC

# The contact kernel and the engine are header-only templates (Eigen only), so
# the same physics can be built into other hosts.
add_library(demv_kernel INTERFACE)
target_include_directories(demv_kernel INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(demv_kernel INTERFACE Eigen3::Eigen OpenMP::OpenMP_CXX)

set(DEMV_WARNINGS -Wall -Wextra -Wpedantic -Wshadow)

add_library(demv_core STATIC
  model/engine/run_scene.cpp
  model/engine/instantiate_proposed.cpp
  model/engine/instantiate_liggghts_history.cpp
  model/engine/instantiate_incremental_rescale.cpp
  model/engine/instantiate_lammps_linear_history.cpp
  model/engine/instantiate_lammps_mindlin.cpp
  model/engine/instantiate_lammps_mindlin_rescale.cpp
  model/engine/instantiate_lammps_mindlin_force.cpp
  model/engine/instantiate_lammps_mindlin_rescale_force.cpp
  model/engine/instantiate_none.cpp
  model/case/case.cpp
  model/case/case_to_scene.cpp
  model/case/particles_csv.cpp
  model/app/json_writer.cpp
  model/app/run_writer.cpp
  model/app/run_case.cpp
  model/app/resolved_case.cpp
  model/app/models_listing.cpp
  model/app/replay.cpp
  model/app/law_query.cpp
)
target_link_libraries(demv_core PUBLIC demv_kernel yaml-cpp)
target_compile_options(demv_core PRIVATE ${DEMV_WARNINGS})

add_executable(demv model/app/demv.cpp)
target_link_libraries(demv PRIVATE demv_core)
target_compile_options(demv PRIVATE ${DEMV_WARNINGS})

enable_testing()
add_subdirectory(model/tests)

# libFuzzer targets (scripts/fuzz.sh; clang only).
option(DEMV_FUZZ "build the libFuzzer targets of model/fuzz (clang, -fsanitize=fuzzer)" OFF)
if(DEMV_FUZZ)
  add_subdirectory(model/fuzz)
endif()

# Kernel micro-benchmark (build/bin/bench_kernel), when Google Benchmark is installed.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_subdirectory(model/bench)
endif()

# Python tests: the harness's (label `unit`) and the reference adapters' (label
# `reference`: they run the reference codes).
set(DEMV_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with numpy, pandas, matplotlib, yaml")
file(GLOB DEMV_PY_TESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/harness/tests/test_*.py ${PROJECT_SOURCE_DIR}/reference/tests/test_*.py)
foreach(f ${DEMV_PY_TESTS})
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${f})
  string(REPLACE "/" "." mod ${rel})
  string(REGEX REPLACE "\\.py$" "" mod ${mod})
  add_test(NAME python.${mod} COMMAND ${DEMV_PYTHON} -m unittest -v ${mod} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  if(mod MATCHES "^reference\\.")
    set(py_label reference)
  elseif(mod MATCHES "\\.test_browser_")
    set(py_label report)      # headless Chromium on a generated report (harness/report/page_check.py)
  else()
    set(py_label unit)
  endif()
  set_tests_properties(python.${mod} PROPERTIES LABELS ${py_label}
    ENVIRONMENT "DEMV_BUILD_DIR=${CMAKE_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1")
endforeach()

# Wrapper so the harness runs as a command.
file(WRITE ${CMAKE_BINARY_DIR}/bin/harness
  "#!/bin/sh\nDEMV_BUILD_DIR=\"${CMAKE_BINARY_DIR}\" PYTHONPATH=\"${PROJECT_SOURCE_DIR}\${PYTHONPATH:+:\$PYTHONPATH}\" exec ${DEMV_PYTHON} -m harness \"$@\"\n")
file(CHMOD ${CMAKE_BINARY_DIR}/bin/harness PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

# Tests the case files declare (harness list-tests): one ctest per case and
# replica pair (label `reference`); a case file added to cases/ becomes tests
# with no CMake edit.
option(DEMV_CASE_TESTS "register the tests the case files declare (runs the harness at configure time)" ON)
# where the tests keep the reference codes' runs (reference/code_runner.py); the sanitizer build
# points it at the main build's, so LIGGGHTS and LAMMPS (not instrumented) do not run twice
set(DEMV_REFERENCE_CACHE_DIR "${CMAKE_BINARY_DIR}/reference-cache" CACHE PATH "reference-run cache of the tests")
file(GLOB DEMV_CASES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cases/*.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${DEMV_CASES})
if(DEMV_CASE_TESTS)
  execute_process(
    COMMAND ${DEMV_PYTHON} -m harness list-tests ${DEMV_CASES}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    OUTPUT_VARIABLE DEMV_CASE_TEST_LIST
    RESULT_VARIABLE DEMV_LIST_RESULT
    ERROR_VARIABLE DEMV_LIST_ERROR)
  if(NOT DEMV_LIST_RESULT EQUAL 0)
    message(FATAL_ERROR "harness list-tests failed: ${DEMV_LIST_ERROR}")
  endif()
  string(REPLACE "\n" ";" DEMV_CASE_TEST_LINES "${DEMV_CASE_TEST_LIST}")
  foreach(line ${DEMV_CASE_TEST_LINES})
    if(line STREQUAL "")
      continue()
    endif()
    string(REPLACE "|" ";" fields "${line}")
    list(POP_FRONT fields label name case)
    add_test(NAME ${name} COMMAND ${CMAKE_BINARY_DIR}/bin/harness ${fields} ${case})
    # every reference run of a case happens once: the tests share it (reference/code_runner.py)
    set_tests_properties(${name} PROPERTIES LABELS ${label}
      ENVIRONMENT "DEMV_REFERENCE_CACHE=${DEMV_REFERENCE_CACHE_DIR}")
  endforeach()
endif()

# The published benchmark tests (Chung & Ooi 2011, issue 11): one ctest per family file of
# cases/chung_ooi/ (label `benchmark-published`): the family run with the native models, gated by its
# theory checks (MODEL.md §8; `harness family --check` exits 1 on a failed run or check).
file(GLOB DEMV_FAMILIES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cases/chung_ooi/*.yaml)
foreach(f ${DEMV_FAMILIES})
  get_filename_component(stem ${f} NAME_WE)
  add_test(NAME benchmark-published.${stem}
    COMMAND ${CMAKE_BINARY_DIR}/bin/harness family ${f} --codes native --check
            --out ${CMAKE_BINARY_DIR}/benchmark-published)
  set_tests_properties(benchmark-published.${stem} PROPERTIES LABELS benchmark-published)
endforeach()
# where the reference codes are cheap (one impact per model): tests 1 and 2 through LIGGGHTS and LAMMPS too,
# which checks the rigid-plane mapping of both codes against the Hertz theory
foreach(stem test1_glass test2_aluminium_alloy)
  add_test(NAME benchmark-published.${stem}.reference
    COMMAND ${CMAKE_BINARY_DIR}/bin/harness family ${PROJECT_SOURCE_DIR}/cases/chung_ooi/${stem}.yaml
            --codes liggghts,lammps --check --out ${CMAKE_BINARY_DIR}/benchmark-published-reference)
  set_tests_properties(benchmark-published.${stem}.reference PROPERTIES LABELS benchmark-published)
endforeach()
# `tangential proposed` inside the installed LIGGGHTS (model/liggghts), when
# its development files (Debian libliggghts-dev) are there.
option(DEMV_BUILD_LIGGGHTS_PLUGIN "build model/liggghts when libliggghts-dev is installed" ON)
find_path(LIGGGHTS_INCLUDE_DIR contact_models.h PATHS /usr/include/liggghts NO_DEFAULT_PATH)
find_library(LIGGGHTS_LIBRARY NAMES liggghts)
if(NOT DEMV_BUILD_LIGGGHTS_PLUGIN)
  message(STATUS "DEMV_BUILD_LIGGGHTS_PLUGIN=OFF: libdemv_liggghts is not built")
elseif(LIGGGHTS_INCLUDE_DIR AND LIGGGHTS_LIBRARY)
  add_subdirectory(model/liggghts)
else()
  message(STATUS "LIGGGHTS headers or library not found (libliggghts-dev): libdemv_liggghts is not built")
endif()
