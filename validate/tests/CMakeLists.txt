strapbench_add_test(NAME validate_errors_test SOURCES errors_test.cpp
                    LIBS strapbench::validate strapbench::reference LABELS unit)
strapbench_add_test(NAME validate_accuracy_test SOURCES accuracy_test.cpp
                    LIBS strapbench::validate strapbench::reference LABELS validation)
strapbench_add_test(NAME validate_one_step_test SOURCES one_step_test.cpp
                    LIBS strapbench::validate strapbench::reference LABELS validation)
strapbench_add_test(NAME validate_invariants_test SOURCES invariants_test.cpp
                    LIBS strapbench::validate strapbench::reference LABELS validation SLOW OPTIMIZED)
strapbench_add_test(NAME validate_order_fit_test SOURCES order_fit_test.cpp LIBS strapbench::validate LABELS unit)
strapbench_add_test(NAME validate_matrix_test SOURCES matrix_test.cpp LIBS strapbench::validate LABELS validation)
strapbench_add_test(NAME validate_bench_json_test SOURCES bench_json_test.cpp LIBS strapbench::validate LABELS unit)
strapbench_add_test(NAME validate_lanes_test SOURCES lanes_test.cpp LIBS strapbench::validate LABELS validation)

# `strapbench report` end to end, and the plotting script, with Debian's python3 (the tests need only its
# standard library; the plot test is skipped, exit 77, when matplotlib is missing).
find_program(STRAPBENCH_REPORT_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(STRAPBENCH_REPORT_PYTHON3)
  # The plot test's subject is plot_report.py, whose input is the same in every build: it runs where the
  # Python module and matplotlib run, not under the sanitizers (validate_report_py runs the report there).
  set(modes report plot)
  if(STRAPBENCH_SANITIZE)
    set(modes report)
  endif()
  foreach(mode ${modes})
    add_test(NAME validate_${mode}_py
             COMMAND ${STRAPBENCH_REPORT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/report_test.py
                     $<TARGET_FILE:strapbench> ${PROJECT_SOURCE_DIR}/validate/plot_report.py ${mode})
    set_tests_properties(validate_${mode}_py PROPERTIES LABELS validation SKIP_RETURN_CODE 77 TIMEOUT 300 COST 60)
  endforeach()
else()
  message(WARNING "/usr/bin/python3 not found: validate_report_py, validate_plot_py not defined (scripts/setup.sh)")
endif()

strapbench_add_test(NAME validate_grade_tables_test SOURCES grade_tables_test.cpp LIBS strapbench::validate
                    LABELS unit)
strapbench_add_test(NAME validate_multi_sample_velocity_test SOURCES multi_sample_velocity_test.cpp
                    LIBS strapbench::validate strapbench::reference LABELS validation)
strapbench_add_test(NAME validate_compare_test SOURCES compare_test.cpp LIBS strapbench::validate LABELS unit)
strapbench_add_test(NAME validate_polar_test SOURCES polar_test.cpp LIBS strapbench::validate LABELS validation)

# The plugin loader against plugins built in this tree: a good one (both kinds of kernel), the same with
# contraction on or -ffast-math, and tables that break one rule each (plugins/bad_table.cpp).
function(strapbench_test_plugin name)
  cmake_parse_arguments(P "" "" "SOURCES;DEFINITIONS" ${ARGN})
  add_library(${name} MODULE ${P_SOURCES})
  target_link_libraries(${name} PRIVATE strapbench::kernels strapbench::census strapbench_options OpenMP::OpenMP_CXX)
  target_compile_definitions(${name} PRIVATE ${P_DEFINITIONS})
  set_target_properties(${name} PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
endfunction()
strapbench_test_plugin(test_plugin_good SOURCES plugins/good.cpp)
# A source file's options come after the targets' (-ffp-contract=off of strapbench::kernels), so they win.
set_source_files_properties(plugins/good_contract.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=fast)
set_source_files_properties(plugins/good_fast_math.cpp PROPERTIES COMPILE_OPTIONS -ffast-math)
strapbench_test_plugin(test_plugin_contract SOURCES plugins/good_contract.cpp)
strapbench_test_plugin(test_plugin_fast_math SOURCES plugins/good_fast_math.cpp)
strapbench_test_plugin(test_plugin_no_table SOURCES plugins/bad_table.cpp DEFINITIONS NO_TABLE)
set(_plugin_defs STRAPBENCH_TEST_PLUGIN_GOOD="$<TARGET_FILE:test_plugin_good>"
                 STRAPBENCH_TEST_PLUGIN_CONTRACT="$<TARGET_FILE:test_plugin_contract>"
                 STRAPBENCH_TEST_PLUGIN_FAST_MATH="$<TARGET_FILE:test_plugin_fast_math>"
                 STRAPBENCH_TEST_PLUGIN_NO_TABLE="$<TARGET_FILE:test_plugin_no_table>")
set(_plugin_deps test_plugin_good test_plugin_contract test_plugin_fast_math test_plugin_no_table)
foreach(bad abi lanes state name run count)
  strapbench_test_plugin(test_plugin_bad_${bad} SOURCES plugins/bad_table.cpp DEFINITIONS BAD_TABLE=BAD_${bad})
  string(TOUPPER ${bad} upper)
  list(APPEND _plugin_defs STRAPBENCH_TEST_PLUGIN_BAD_${upper}="$<TARGET_FILE:test_plugin_bad_${bad}>")
  list(APPEND _plugin_deps test_plugin_bad_${bad})
endforeach()
strapbench_add_test(NAME validate_plugin_test SOURCES plugin_test.cpp LIBS strapbench::validate LABELS unit)
target_compile_definitions(validate_plugin_test PRIVATE ${_plugin_defs})
add_dependencies(validate_plugin_test ${_plugin_deps})

# The examples (examples/README.md) as a user builds and runs them: against the installed package (not
# under the sanitizers: the examples are built with their own flags).
if(NOT STRAPBENCH_SANITIZE AND STRAPBENCH_REPORT_PYTHON3)
  add_test(NAME examples_plugins
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/examples
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/examples -DPYTHON=${STRAPBENCH_REPORT_PYTHON3}
                   -P ${PROJECT_SOURCE_DIR}/examples/run.cmake)
  set_tests_properties(examples_plugins PROPERTIES LABELS validation TIMEOUT 600 COST 80)
endif()

# External programs as kernels: the seed as a standalone program on strapbench's files, and a script that
# fails in one way per mode.
add_executable(test_seed_program programs/seed_program.cpp)
target_link_libraries(test_seed_program PRIVATE strapbench::io strapbench::kernels strapbench_options)
strapbench_add_test(NAME validate_program_test SOURCES program_test.cpp LIBS strapbench::validate LABELS unit)
target_compile_definitions(validate_program_test PRIVATE
                           STRAPBENCH_TEST_SEED_PROGRAM="$<TARGET_FILE:test_seed_program>"
                           STRAPBENCH_TEST_MISBEHAVE="${CMAKE_CURRENT_SOURCE_DIR}/programs/misbehave.sh"
                           STRAPBENCH_TEST_MISBEHAVE_NOT_EXECUTABLE="${CMAKE_CURRENT_SOURCE_DIR}/programs/seed_program.cpp")
add_dependencies(validate_program_test test_seed_program)
