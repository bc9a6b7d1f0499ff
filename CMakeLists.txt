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
target_include_directories(demv_kernel INTERFACE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(demv_kernel INTERFACE Eigen3::Eigen OpenMP::OpenMP_CXX)

set(DEMV_WARNINGS -Wall -Wextra -Wpedantic -Wshadow)

# The instruction set of the contact lanes (model/kernel/lanes.h: the width of
# std::experimental::native_simd<double>), chosen at build time: portable (the
# x86-64 baseline, 2 lanes of SSE2; runs anywhere), avx2 (4 lanes), avx512 (8
# lanes), native (-march=native). scripts/build.sh picks the widest this CPU has.
# Every choice gives the same bits (correctly rounded + - * / sqrt, and no fused
# multiply-add: -ffp-contract=off; model/tests/test_lanes.cpp checks every width).
set(DEMV_SIMD portable CACHE STRING "contact lanes: portable | avx2 | avx512 | native")
set_property(CACHE DEMV_SIMD PROPERTY STRINGS portable avx2 avx512 native)
add_compile_options(-ffp-contract=off)
# The flags go to the units that evaluate contacts in lanes (the stepper's instantiations, the
# lane tests and bench_kernel: DEMV_SIMD_FLAGS), not to the rest: Eigen's dynamic-size linear
# algebra (the replay's least-squares recovery of the codes' forces) sums in the order of its
# packets, so a wider instruction set there would move the replays' bits.
set(DEMV_SIMD_FLAGS)
if(DEMV_SIMD STREQUAL "avx2")
  set(DEMV_SIMD_FLAGS -mavx2 -mfma -mbmi2)
elseif(DEMV_SIMD STREQUAL "avx512")
  set(DEMV_SIMD_FLAGS -mavx2 -mfma -mbmi2 -mavx512f -mavx512dq -mavx512vl -mavx512bw -mprefer-vector-width=512)
elseif(DEMV_SIMD STREQUAL "native")
  set(DEMV_SIMD_FLAGS -march=native)
elseif(NOT DEMV_SIMD STREQUAL "portable")
  message(FATAL_ERROR "DEMV_SIMD=${DEMV_SIMD}: valid portable, avx2, avx512, native")
endif()
message(STATUS "contact lanes: DEMV_SIMD=${DEMV_SIMD}")

# ---- the tangential models: model/kernel/tangential_models.txt, one `NAME TypeName` a line ----
# From the list: tangential_model_list.h (the type list, each line's name, an X-macro for the
# LIGGGHTS plugin) and one unit per model with its stepper and replay instantiations. A model is
# its header model/kernel/tangential_NAME.h and its line; nothing else names it (docs/adding-a-model.md).
set(DEMV_MODEL_LIST ${PROJECT_SOURCE_DIR}/model/kernel/tangential_models.txt)
set(DEMV_GENERATED ${CMAKE_BINARY_DIR}/generated)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${DEMV_MODEL_LIST})
file(STRINGS ${DEMV_MODEL_LIST} demv_model_lines)
set(demv_line_no 0)
set(DEMV_MODEL_NAMES)
set(DEMV_MODEL_TYPES)
foreach(line IN LISTS demv_model_lines)
  math(EXPR demv_line_no "${demv_line_no} + 1")
  string(STRIP "${line}" line)
  if(line STREQUAL "" OR line MATCHES "^#")
    continue()
  endif()
  if(NOT line MATCHES "^([a-z][a-z0-9_]*)[ \t]+([A-Za-z_][A-Za-z0-9_]*)$")
    message(FATAL_ERROR "model/kernel/tangential_models.txt:${demv_line_no}: '${line}' is not `NAME TypeName` "
                        "(NAME: lower-case letters, digits and _, starting with a letter; TypeName: a C++ identifier)")
  endif()
  set(name ${CMAKE_MATCH_1})
  set(type ${CMAKE_MATCH_2})
  if(name IN_LIST DEMV_MODEL_NAMES)
    message(FATAL_ERROR "model/kernel/tangential_models.txt:${demv_line_no}: model '${name}' is listed twice")
  endif()
  if(NOT EXISTS ${PROJECT_SOURCE_DIR}/model/kernel/tangential_${name}.h)
    message(FATAL_ERROR "model/kernel/tangential_models.txt:${demv_line_no}: model '${name}' has no header "
                        "model/kernel/tangential_${name}.h (it defines ${type})")
  endif()
  list(APPEND DEMV_MODEL_NAMES ${name})
  list(APPEND DEMV_MODEL_TYPES ${type})
endforeach()
list(LENGTH DEMV_MODEL_NAMES DEMV_MODEL_COUNT)
if(DEMV_MODEL_COUNT EQUAL 0)
  message(FATAL_ERROR "model/kernel/tangential_models.txt lists no model")
endif()
set(demv_includes "")
set(demv_types "")
set(demv_names "")
set(demv_xmacro "")
set(DEMV_INSTANTIATIONS)
math(EXPR demv_last "${DEMV_MODEL_COUNT} - 1")
foreach(k RANGE ${demv_last})
  list(GET DEMV_MODEL_NAMES ${k} name)
  list(GET DEMV_MODEL_TYPES ${k} type)
  string(APPEND demv_includes "#include \"model/kernel/tangential_${name}.h\"\n")
  if(k GREATER 0)
    string(APPEND demv_types ", ")
    string(APPEND demv_names ", ")
  endif()
  string(APPEND demv_types "${type}")
  string(APPEND demv_names "\"${name}\"")
  string(APPEND demv_xmacro " \\\n  X(${k}, ${name}, ${type})")
  file(CONFIGURE OUTPUT ${DEMV_GENERATED}/instantiate_${name}.cpp CONTENT
"// generated by CMakeLists.txt from model/kernel/tangential_models.txt: do not edit.
// The stepper's instantiations for the tangential model `${name}` (built with DEMV_SIMD_FLAGS).
#include \"model/engine/run_with_model.h\"

namespace demv {
DEMV_INSTANTIATE_MODEL(${type})
}  // namespace demv
")
  file(CONFIGURE OUTPUT ${DEMV_GENERATED}/replay_${name}.cpp CONTENT
"// generated by CMakeLists.txt from model/kernel/tangential_models.txt: do not edit.
// The replay's instantiations for the tangential model `${name}`.
#include \"model/app/replay_with_model_impl.h\"

namespace demv {
DEMV_INSTANTIATE_REPLAY(${type})
}  // namespace demv
")
  set_source_files_properties(${DEMV_GENERATED}/instantiate_${name}.cpp PROPERTIES COMPILE_OPTIONS "${DEMV_SIMD_FLAGS}")
  list(APPEND DEMV_INSTANTIATIONS ${DEMV_GENERATED}/instantiate_${name}.cpp ${DEMV_GENERATED}/replay_${name}.cpp)
  list(APPEND DEMV_INSTANTIATIONS ${DEMV_GENERATED}/instantiate_${name}.cpp)
endforeach()
file(CONFIGURE OUTPUT ${DEMV_GENERATED}/model/engine/tangential_model_list.h CONTENT
"// generated by CMakeLists.txt from model/kernel/tangential_models.txt: do not edit.
#pragma once

#include <array>
#include <string_view>

${demv_includes}#include \"model/engine/type_list.h\"

namespace demv {

/// The tangential models, in the list's order.
using TangentialModels = TypeList<${demv_types}>;

/// Each line's NAME (tangential_models.h checks it against the type's own name).
inline constexpr std::array<std::string_view, ${DEMV_MODEL_COUNT}> kTangentialListNames = {${demv_names}};

}  // namespace demv

/// X(INDEX, NAME, TypeName) for every model, for hosts that need one declaration per model (model/liggghts).
#define DEMV_TANGENTIAL_MODELS(X)${demv_xmacro}
")

add_library(demv_core STATIC
  model/engine/run_scene.cpp
  model/engine/rolling_stage.cpp
  ${DEMV_INSTANTIATIONS}
  model/case/case.cpp
  model/case/case_to_scene.cpp
  model/case/contact_section.cpp
  model/case/particles_csv.cpp
  model/app/json_writer.cpp
  model/app/run_writer.cpp
  model/app/run_case.cpp
  model/app/resolved_case.cpp
  model/app/models_listing.cpp
  model/app/schema_listing.cpp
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
