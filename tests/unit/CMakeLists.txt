# Unit tests: one program per module that has no test of its own
# (tests/unit/test_<module>.c), each checking the contract of its header
# against independent expectations.  Every one is in the fast tier: well
# under a second each, also under the sanitizers.
function(tether_unit_test module)
  set(name test_${module})
  add_executable(${name} ${name}.c)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(${name} PRIVATE tethercore PkgConfig::GSL tether_warnings tether_sanitizers)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} LABELS fast
                       TIMEOUT 60)
endfunction()

tether_unit_test(numfmt)
tether_unit_test(numfmt_percent)
tether_unit_test(utf8)
tether_unit_test(yaml_out)
tether_unit_test(atomic_file)
tether_unit_test(units)
tether_unit_test(schema)
tether_unit_test(rng)
tether_unit_test(history)
tether_unit_test(figure)
tether_unit_test(provenance)
# the tool's version as project() names it, to compare with what is written
target_compile_definitions(test_provenance PRIVATE PROJECT_VERSION="${PROJECT_VERSION}")
tether_unit_test(problem_write)
