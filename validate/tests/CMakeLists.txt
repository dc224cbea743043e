strapbench_add_test(NAME validate_errors_test SOURCES errors_test.cpp
                    LIBS strapbench::validate strapbench::reference LABELS unit)
strapbench_add_test(NAME validate_accuracy_test SOURCES accuracy_test.cpp
                    LIBS strapbench::validate strapbench::reference LABELS validation)
strapbench_add_test(NAME validate_one_step_test SOURCES one_step_test.cpp
                    LIBS strapbench::validate strapbench::reference LABELS validation)
strapbench_add_test(NAME validate_invariants_test SOURCES invariants_test.cpp
                    LIBS strapbench::validate strapbench::reference LABELS validation SLOW)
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
    set_tests_properties(validate_${mode}_py PROPERTIES LABELS validation SKIP_RETURN_CODE 77 TIMEOUT 300)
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
