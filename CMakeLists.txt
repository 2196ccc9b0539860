cmake_minimum_required(VERSION 3.18)
project(tether VERSION 0.1.0 LANGUAGES C)

# tether: design optimisation of tailored composite tethers for airborne wind
# energy systems.  The library (src/) holds every model; the CLI (src/cli/)
# is a thin layer over it.

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TETHER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TETHER_WERROR "Treat warnings as errors" OFF)
option(TETHER_OPENMP "Run Pareto points in parallel with OpenMP" ON)
option(TETHER_MPI "Spread Pareto sweeps and Monte Carlo runs over the ranks of an MPI job" OFF)
option(TETHER_FUZZ "Build the libFuzzer harness tests/fuzz/fuzz_problem (clang)" OFF)

# The code is POSIX.1-2008 (sigaction, clock_gettime, mkstemp, ...): one
# definition for every unit, so that no header depends on what another
# file or a compiler flag happens to define.
add_compile_definitions(_POSIX_C_SOURCE=200809L)

# Link-time optimisation lets the models inline across their modules.
include(CheckIPOSupported)
check_ipo_supported(RESULT TETHER_IPO OUTPUT TETHER_IPO_WHY LANGUAGES C)
if(TETHER_IPO AND NOT TETHER_SANITIZE)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION_RELEASE ON)
endif()

find_package(NLopt CONFIG REQUIRED)
if(TETHER_OPENMP)
  find_package(OpenMP REQUIRED COMPONENTS C)
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)

# Warnings and sanitizers are interface targets, not global flags.
add_library(tether_warnings INTERFACE)
target_compile_options(tether_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
  -Wmissing-prototypes -Wstrict-prototypes -Wdouble-promotion -Wformat=2
  -Wundef -Wcast-qual -Wvla)
# Math functions need not set errno (the code never reads it); this is not
# -ffast-math: IEEE semantics are kept.
target_compile_options(tether_warnings INTERFACE -fno-math-errno)
if(TETHER_WERROR)
  target_compile_options(tether_warnings INTERFACE -Werror)
endif()
if(NOT TETHER_OPENMP)
  # the OpenMP pragmas then stand for the serial loop they annotate
  target_compile_options(tether_warnings INTERFACE -Wno-unknown-pragmas)
endif()

add_library(tether_sanitizers INTERFACE)
if(TETHER_FUZZ)
  # the library instrumented for coverage and checked by the sanitizers;
  # the harness links libFuzzer's main
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TETHER_FUZZ needs clang (CC=clang)")
  endif()
  target_compile_options(tether_sanitizers INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(tether_sanitizers INTERFACE -fsanitize=address,undefined)
elseif(TETHER_SANITIZE)
  target_compile_options(tether_sanitizers INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(tether_sanitizers INTERFACE -fsanitize=address,undefined)
endif()

configure_file(src/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/version.h @ONLY)

# The models: one source file per line X(name) of the table in
# src/model.c, so that a new model is its file and its table line.
file(READ src/model.c tether_model_table)
string(REGEX MATCHALL "\n  X\\([a-z0-9_]+\\)" tether_model_lines "${tether_model_table}")
set(tether_model_sources "")
foreach(line ${tether_model_lines})
  string(REGEX REPLACE "^\n  X\\(([a-z0-9_]+)\\)$" "\\1" model_name "${line}")
  list(APPEND tether_model_sources src/${model_name}.c)
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS src/model.c)

add_library(tethercore STATIC
  src/status.c
  src/units.c
  src/numfmt.c
  src/utf8.c
  src/csv.c
  src/rng.c
  src/chain.c
  src/path.c
  src/strength.c
  src/problem.c
  src/system.c
  src/snap.c
  src/model.c
  src/schema.c
  src/key_rows.c
  src/problem_load.c
  src/plausibility.c
  src/system_cost.c
  src/study.c
  src/study_load.c
  ${tether_model_sources}
  src/special.c
  src/sha256.c
  src/run.c
  src/design.c
  src/design_point.c
  src/algorithm.c
  src/sampling.c
  src/optimize.c
  src/optimize_job.c
  src/optimize_truth.c
  src/optimize_profile.c
  src/optimize_recheck.c
  src/reliability.c
  src/reliability_truth.c
  src/reliability_report.c
  src/optimize_report.c
  src/problem_write.c
  src/awesio.c
  src/pareto.c
  src/pareto_report.c
  src/figure.c
  src/provenance.c
  src/review.c
  src/review_assess.c
  src/review_truth.c
  src/review_cost.c
  src/review_verdict.c
  src/review_doc.c
  src/review_figures.c
  src/review_lumped.c
  src/job.c
  src/job_units.c
  src/history.c
  src/atomic_file.c
  src/yaml_out.c
  src/versions.c)
target_include_directories(tethercore PUBLIC src ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(tethercore
  PUBLIC PkgConfig::YAML PkgConfig::PLPLOT NLopt::nlopt m
  PRIVATE tether_warnings tether_sanitizers)
target_link_libraries(tethercore INTERFACE tether_sanitizers)
if(TETHER_OPENMP)
  target_link_libraries(tethercore PUBLIC OpenMP::OpenMP_C)
endif()

# The commands, compiled once; the program links them with one of the two
# cluster layers (cli.h): a single process, or a rank of an MPI job.
add_library(tethercli OBJECT
  src/cli/main.c
  src/cli/cli_common.c
  src/cli/cli_models.c
  src/cli/cli_progress.c
  src/cli/cmd_compare.c
  src/cli/cmd_optimize.c
  src/cli/cmd_pareto.c
  src/cli/cmd_review.c
  src/cli/cmd_reliability.c
  src/cli/cmd_check.c
  src/cli/cmd_capacity.c
  src/cli/cmd_simulate.c
  src/cli/cmd_critical.c
  src/cli/cmd_bench.c
  src/cli/cmd_keys.c
  src/cli/cmd_awesio.c)
target_link_libraries(tethercli PRIVATE tethercore tether_warnings tether_sanitizers)

if(TETHER_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
  find_package(Threads REQUIRED)
  # the MPI runner (src/farm.c) and the rank layer of the CLI
  add_library(tethermpi STATIC src/farm.c)
  target_link_libraries(tethermpi PUBLIC tethercore MPI::MPI_C Threads::Threads
                        PRIVATE tether_warnings tether_sanitizers)
  add_executable(tether $<TARGET_OBJECTS:tethercli> src/cli/cli_cluster_mpi.c)
  target_link_libraries(tether PRIVATE tethermpi tethercore tether_warnings tether_sanitizers)
  # the same commands as a single process, built alongside: the reference
  # the MPI tests compare with, byte for byte
  add_executable(tether-single $<TARGET_OBJECTS:tethercli> src/cli/cli_cluster_single.c)
  target_link_libraries(tether-single PRIVATE tethercore tether_warnings tether_sanitizers)
  set_target_properties(tether-single PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
else()
  add_executable(tether $<TARGET_OBJECTS:tethercli> src/cli/cli_cluster_single.c)
  target_link_libraries(tether PRIVATE tethercore tether_warnings tether_sanitizers)
endif()
set_target_properties(tether PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The same commands with allocation-failure injection (tests/alloc_fail):
# a test program, never installed.  Its allocator replaces the C
# library's, which AddressSanitizer's own replacement excludes.
if(NOT TETHER_SANITIZE AND NOT TETHER_FUZZ)
  add_executable(tether-allocfail $<TARGET_OBJECTS:tethercli> src/cli/cli_cluster_single.c
                 tests/alloc_fail/alloc_fail.c tests/alloc_fail/alloc_sweep.c)
  target_link_libraries(tether-allocfail PRIVATE tethercore tether_warnings ${CMAKE_DL_LIBS})
  # outside link-time optimisation: no caller may absorb the replacements
  set_source_files_properties(tests/alloc_fail/alloc_fail.c PROPERTIES COMPILE_OPTIONS -fno-lto)
  set_target_properties(tether-allocfail PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  # a program with planted defects: the sweep's checks can fail
  add_executable(alloc_fail_selftest tests/alloc_fail/selftest.c tests/alloc_fail/alloc_fail.c
                 tests/alloc_fail/alloc_sweep.c)
  target_link_libraries(alloc_fail_selftest PRIVATE tether_warnings ${CMAKE_DL_LIBS})
endif()

if(TETHER_FUZZ)
  add_executable(fuzz_problem tests/fuzz/fuzz_problem.c)
  target_link_libraries(fuzz_problem PRIVATE tethercore tether_warnings tether_sanitizers)
  target_link_options(fuzz_problem PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_problem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()

# `cmake --build build --target results` regenerates every committed result.
add_custom_target(results
  COMMAND bash ${CMAKE_SOURCE_DIR}/results/regenerate.sh $<TARGET_FILE:tether>
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  DEPENDS tether
  COMMENT "Regenerating results/")

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
