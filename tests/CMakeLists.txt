# Tests: one program per module (tests/test_<module>.c), the CLI's error
# paths (tests/cli_errors.sh), and regression checks of the bundled
# problems.  GSL is a test-only dependency: it supplies the independent
# numerical checks (quadrature, root finding, ODE integration).
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)

function(tether_test name)
  add_executable(${name} ${name}.c)
  target_link_libraries(${name} PRIVATE tethercore PkgConfig::GSL tether_warnings tether_sanitizers)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()

tether_test(test_chain)
tether_test(test_arc)
tether_test(test_loader)
# One description per key: every key the loader accepts has help text, is
# in problems/README.md and is written back by the optimum writer.
add_executable(test_keys test_keys.c)
target_link_libraries(test_keys PRIVATE tethercore PkgConfig::YAML tether_warnings tether_sanitizers)
add_test(NAME keys_documented COMMAND test_keys)
set_tests_properties(keys_documented PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
tether_test(test_exact)
tether_test(test_approx)
tether_test(test_sha256)
tether_test(test_optimize)
tether_test(test_pareto)
tether_test(test_profile)
tether_test(test_reliability)
tether_test(test_design_reliability)
tether_test(test_reliability_lumped)
tether_test(test_lumped)
tether_test(test_lumped_damping)
tether_test(test_system_cost)
# Under the sanitizers every run is about ten times slower: the two
# property tests with the largest searches run smaller ones there (8 of
# the 24 generated problems, a 150-design random search), and cli_optimize
# optimizes the kite once instead of twice; the Release
# builds run them whole.
if(TETHER_SANITIZE)
  set_tests_properties(test_profile PROPERTIES ENVIRONMENT TETHER_TEST_PROBLEMS=8)
  set_tests_properties(test_design_reliability PROPERTIES ENVIRONMENT TETHER_TEST_RANDOM_DESIGNS=150)
  set_tests_properties(test_reliability_lumped PROPERTIES ENVIRONMENT TETHER_TEST_SAMPLES=10)
endif()
# (review_verdict, cli_review and cli_lumped are added below; their light
# forms under the sanitizers are set there)

# Every header compiles on its own and twice in one unit: one generated
# source per header, all linked into test_headers, which lists them.
file(GLOB tether_headers RELATIVE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/src/*.h
     ${CMAKE_SOURCE_DIR}/src/cli/*.h)
list(SORT tether_headers)
set(header_sources "")
set(header_names "")
foreach(header ${tether_headers})
  string(MAKE_C_IDENTIFIER ${header} id)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/headers/${id}.c)
  file(CONFIGURE OUTPUT ${source} CONTENT
       "#include \"${header}\"\n#include \"${header}\"\nint tt_header_${id}(void);\nint tt_header_${id}(void) { return 1; }\n")
  list(APPEND header_sources ${source})
  string(APPEND header_names "\"${header}\",")
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/headers/main.c CONTENT
     "#include <stdio.h>\nstatic const char *const names[] = {${header_names}};\nint main(void) {\n  const int n = (int)(sizeof names / sizeof *names);\n  for (int i = 0; i < n; ++i) printf(\"ok   %s compiles alone and twice in one unit\\n\", names[i]);\n  printf(\"%d passed, 0 failed\\n\", n);\n  return n > 0 ? 0 : 1;\n}\n")
add_executable(test_headers ${CMAKE_CURRENT_BINARY_DIR}/headers/main.c ${header_sources})
target_include_directories(test_headers PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/src/cli
                           ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(test_headers PRIVATE PkgConfig::YAML PkgConfig::PLPLOT NLopt::nlopt
                      tether_warnings tether_sanitizers)
add_test(NAME test_headers COMMAND test_headers)

# The include graph of src/: no cycle, no include against the layering.
add_test(NAME include_layers COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/include_layers.py
         ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/src/README.md)
# ... and it catches what it is for, planted in a copy
add_test(NAME include_layers_planted COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/include_layers_planted.sh
         ${CMAKE_SOURCE_DIR})
# no function over 150 lines in src/ (its allow-list of files still being
# split must shrink to empty); the self-test plants one that is too long
add_test(NAME function_length COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/function_length.py
         ${CMAKE_SOURCE_DIR}/src)
add_test(NAME function_length_self_test COMMAND python3
         ${CMAKE_CURRENT_SOURCE_DIR}/function_length.py --self-test)

# problems/README.md is what `tether keys` prints (regenerate it with
# `./build/tether keys > problems/README.md`).
add_test(NAME problem_file_docs COMMAND bash -c "\"$1\" keys | diff -u \"$2\" -" problem_file_docs
         $<TARGET_FILE:tether> ${CMAKE_SOURCE_DIR}/problems/README.md)
# src/cli/COMMANDS.md holds every command's --help text as the program
# prints it (`tether help --markdown`; regenerate the block with
# `bash tests/commands_doc.sh build/tether src/cli/COMMANDS.md --write`).
add_test(NAME commands_doc COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/commands_doc.sh
         $<TARGET_FILE:tether> ${CMAKE_SOURCE_DIR}/src/cli/COMMANDS.md)
# README.md is a guide of at most 300 lines with the two quick-start
# commands, and every link between it and the references beside the code
# (src/cli/COMMANDS.md, problems/README.md, tests/README.md, src/README.md)
# reaches a file and a heading that exist.
add_test(NAME docs_guide COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs_check.py ${CMAKE_SOURCE_DIR})

add_test(NAME cli_errors COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_errors.sh $<TARGET_FILE:tether>)
set_tests_properties(cli_errors PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})

# `tether capacity`'s system cost against hand values, and its bad input
add_test(NAME cli_capacity_cost COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_capacity_cost.sh
         $<TARGET_FILE:tether>)
set_tests_properties(cli_capacity_cost PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

add_test(NAME cli_consistency COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_consistency.sh $<TARGET_FILE:tether>)
set_tests_properties(cli_consistency PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

add_test(NAME cli_optimize COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_optimize.sh $<TARGET_FILE:tether>)
set_tests_properties(cli_optimize PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
if(TETHER_SANITIZE)
  # the command-line optimization once, not twice for its bytes
  set_tests_properties(cli_optimize PROPERTIES ENVIRONMENT TETHER_TEST_LIGHT=1)
endif()

add_test(NAME cli_pareto COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_pareto.sh $<TARGET_FILE:tether>)
set_tests_properties(cli_pareto PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

add_test(NAME cli_warnings COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_warnings.sh $<TARGET_FILE:tether>)
set_tests_properties(cli_warnings PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME cli_reliability COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_reliability.sh $<TARGET_FILE:tether>)
set_tests_properties(cli_reliability PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME cli_reliability_lumped COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_reliability_lumped.sh $<TARGET_FILE:tether>)
set_tests_properties(cli_reliability_lumped PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

add_test(NAME results_regenerate COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/results_regenerate.sh $<TARGET_FILE:tether>)
set_tests_properties(results_regenerate PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

add_test(NAME cli_review COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_review.sh $<TARGET_FILE:tether>)
set_tests_properties(cli_review PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} SKIP_RETURN_CODE 77)
# the bundled reviews' figures as headless Chromium lays them out (issue 26)
add_test(NAME review_browser COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/review_browser.sh $<TARGET_FILE:tether>)
set_tests_properties(review_browser PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} SKIP_RETURN_CODE 77)
# A model added as one file plus one table line reaches every command (a
# copy of the tree, built apart).
add_test(NAME model_added_as_one_file COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/model_added_as_one_file.sh
         ${CMAKE_SOURCE_DIR})
set_tests_properties(model_added_as_one_file PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME review_verdict COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/review_verdict.sh $<TARGET_FILE:tether>)
set_tests_properties(review_verdict PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# the review's System cost section against `tether capacity` (issue 27)
add_test(NAME review_cost COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/review_cost.sh $<TARGET_FILE:tether>)
set_tests_properties(review_cost PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
if(TETHER_SANITIZE)
  set_tests_properties(review_verdict cli_review PROPERTIES ENVIRONMENT TETHER_TEST_LIGHT=1)
endif()
add_test(NAME cli_lumped COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_lumped.sh $<TARGET_FILE:tether>)
set_tests_properties(cli_lumped PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
if(TETHER_SANITIZE)
  set_tests_properties(cli_lumped cli_reliability PROPERTIES ENVIRONMENT TETHER_TEST_LIGHT=1)
endif()
# the truth-steered optimization on generated problems, confirmed by the
# lumped model from the written optimum.yaml and by brute-force grids
# the system cost's objective and constraints against their closed forms (issue 27)
add_test(NAME power_loss COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/power_loss.py $<TARGET_FILE:tether>)
add_test(NAME truth_steer COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/truth_steer.py $<TARGET_FILE:tether>)
set_tests_properties(truth_steer PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
if(TETHER_SANITIZE)
  set_tests_properties(truth_steer PROPERTIES ENVIRONMENT TETHER_TEST_LIGHT=1)
endif()
# The lumped model's lowest failing snap, first breaks and the scan's progress.
add_test(NAME cli_critical_scan COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_critical_scan.sh
         $<TARGET_FILE:tether>)
set_tests_properties(cli_critical_scan PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

# Allocation-failure injection (not with the sanitizers, whose allocator
# the injection cannot replace): every run labelled alloc.
if(TARGET tether-allocfail)
  add_test(NAME cli_alloc_fail COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_alloc_fail.sh
           $<TARGET_FILE:tether-allocfail> $<TARGET_FILE:alloc_fail_selftest> $<TARGET_FILE:tether>)
  set_tests_properties(cli_alloc_fail PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} LABELS alloc
                       TIMEOUT 1200)
endif()

# Tiers (labels): fast, the README's test command (ctest -L fast -j 2,
# under 2 minutes on 2 cores), covers every module; slow, the full forms
# of the long property searches, the byte-for-byte regeneration of the
# committed results and the long command-line tests; alloc, the
# allocation-failure sweeps; mpi, the MPI build's test.  Every test has
# exactly one tier (tier_check below).  The fast tier runs the long
# searches in their light form as <name>_light (the sanitizer build runs
# the full forms light already and adds no copies); the review's fast
# checks are review_verdict's and review_browser's, cli_review is slow;
# model_added_as_one_file (a structural check that compiles a model) too.
set(tether_slow_tests test_profile test_design_reliability test_reliability_lumped cli_optimize
    results_regenerate cli_review cli_lumped truth_steer cli_reliability model_added_as_one_file)
# tether_light_test(NAME DIR ENV COMMAND...): the light form NAME_light of
# test NAME, run from DIR with ENV (a ;-list).
function(tether_light_test name dir env)
  add_test(NAME ${name}_light COMMAND ${ARGN})
  set_tests_properties(${name}_light PROPERTIES WORKING_DIRECTORY ${dir} ENVIRONMENT "${env}")
endfunction()
if(NOT TETHER_SANITIZE)
  set(tests_dir ${CMAKE_CURRENT_SOURCE_DIR})
  tether_light_test(test_profile ${tests_dir} "TETHER_TEST_PROBLEMS=4;TETHER_TEST_NO_BRACKET=1" test_profile)
  tether_light_test(test_design_reliability ${tests_dir} TETHER_TEST_RANDOM_DESIGNS=60 test_design_reliability)
  # (test_reliability_lumped and cli_reliability have no light form: the
  # fast tier covers the lumped Monte Carlo by cli_reliability_lumped and
  # the reliability module by test_reliability; their full forms are slow)
  foreach(script cli_optimize cli_lumped)
    tether_light_test(${script} ${CMAKE_SOURCE_DIR} TETHER_TEST_LIGHT=1
                      bash ${tests_dir}/${script}.sh $<TARGET_FILE:tether>)
  endforeach()
  tether_light_test(truth_steer ${CMAKE_SOURCE_DIR} TETHER_TEST_LIGHT=1
                    python3 ${tests_dir}/truth_steer.py $<TARGET_FILE:tether>)
endif()
# awesIO export and import (src/awesio.h, src/MODEL.md section 16): the round
# trip, the schema's own rules (skipped, 77, only without python3-jsonschema)
# and the located errors of malformed files.
foreach(mode roundtrip schema errors)
  add_test(NAME awesio_${mode} COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/awesio_check.py
           $<TARGET_FILE:tether> ${mode})
  set_tests_properties(awesio_${mode} PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                       SKIP_RETURN_CODE 77)
endforeach()
add_test(NAME tier_check COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/tier_check.py ${CMAKE_BINARY_DIR})
# the longest first when -j runs them (ctest's own timings do not exist
# on a fresh build): about their seconds on a quiet 2-core machine
if(NOT TETHER_SANITIZE)
  set_tests_properties(cli_optimize_light cli_lumped_light PROPERTIES COST 20)
endif()
set_tests_properties(review_verdict test_lumped_damping review_browser cli_errors
                     PROPERTIES COST 15)
get_property(tether_all_tests DIRECTORY PROPERTY TESTS)
foreach(test ${tether_all_tests})
  get_test_property(${test} LABELS labels)
  if(test IN_LIST tether_slow_tests)
    set_property(TEST ${test} APPEND PROPERTY LABELS slow)
  elseif(NOT labels)
    set_property(TEST ${test} APPEND PROPERTY LABELS fast)
  endif()
endforeach()

# The build with MPI: files identical on any rank count, kill and resume.
if(TETHER_MPI)
  # under the sanitizers every run is ten times slower: the light test
  if(TETHER_SANITIZE)
    set(mpi_light --light)
  endif()
  add_test(NAME cli_mpi COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_mpi.sh $<TARGET_FILE:tether>
           $<TARGET_FILE:tether-single> ${mpi_light})
  set_tests_properties(cli_mpi PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} LABELS mpi)
endif()
add_subdirectory(unit)
