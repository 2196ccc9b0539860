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
tether_test(test_exact)
tether_test(test_approx)
tether_test(test_sha256)
tether_test(test_optimize)
tether_test(test_pareto)
tether_test(test_profile)

add_test(NAME cli_errors COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_errors.sh $<TARGET_FILE:tether>)
set_tests_properties(cli_errors PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})

add_test(NAME cli_consistency COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_consistency.sh $<TARGET_FILE:tether>)
set_tests_properties(cli_consistency PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

add_test(NAME cli_optimize COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_optimize.sh $<TARGET_FILE:tether>)
set_tests_properties(cli_optimize PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

add_test(NAME cli_pareto COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_pareto.sh $<TARGET_FILE:tether>)
set_tests_properties(cli_pareto PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

add_test(NAME cli_review COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_review.sh $<TARGET_FILE:tether>)
set_tests_properties(cli_review PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} SKIP_RETURN_CODE 77)
