strapbench_add_test(NAME gates_compare_test SOURCES compare_test.cpp LIBS strapbench_gates LABELS unit)
target_compile_definitions(gates_compare_test PRIVATE STRAPBENCH_BASELINES_DIR="${PROJECT_SOURCE_DIR}/ci/baselines")
strapbench_add_test(NAME gates_accuracy_selftest SOURCES accuracy_selftest.cpp LIBS strapbench_gates
                    LABELS validation SLOW OPTIMIZED)
target_compile_definitions(gates_accuracy_selftest PRIVATE
                           STRAPBENCH_ACCURACY_BASELINE="${PROJECT_SOURCE_DIR}/ci/baselines/accuracy.json")

# The work gate's self-test: a test-only kernel, plain and with ~10% more work (a compile-time switch).
strapbench_add_probe(gates_probe_plain 1)
strapbench_add_probe(gates_probe_heavy 2)
add_dependencies(strapbench_lanes_checks gates_probe_plain gates_probe_heavy)
find_program(STRAPBENCH_TEST_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(STRAPBENCH_VALGRIND valgrind)
if(STRAPBENCH_TEST_PYTHON3)
  # The census half runs in every build; the instruction half needs Valgrind and a probe without AVX-512
  # (the release-v3 build): it exits 77 (skipped) elsewhere, and is not defined under the sanitizers.
  set(modes census)
  if(STRAPBENCH_VALGRIND AND NOT STRAPBENCH_SANITIZE)
    list(APPEND modes valgrind)
  endif()
  foreach(mode ${modes})
    add_test(NAME gates_work_selftest_${mode}
             COMMAND ${STRAPBENCH_TEST_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/work_selftest.py $<TARGET_FILE:strapbench>
                     $<TARGET_FILE:gates_probe_plain> $<TARGET_FILE:gates_probe_heavy> ${mode})
    set_tests_properties(gates_work_selftest_${mode} PROPERTIES LABELS "validation;fast" SKIP_RETURN_CODE 77 TIMEOUT 600)
  endforeach()
  # Under the sanitizers the committed baseline's pass covers three kernels (cli_test.py: the whole pass runs
  # in Release, and there in accuracy_selftest.cpp).
  set(cli_test_scope "")
  if(STRAPBENCH_SANITIZE)
    set(cli_test_scope subset)
  endif()
  add_test(NAME gates_cli_test COMMAND ${STRAPBENCH_TEST_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.py
                                       $<TARGET_FILE:strapbench> ${PROJECT_SOURCE_DIR}/ci/baselines/accuracy.json
                                       ${cli_test_scope})
  set_tests_properties(gates_cli_test PROPERTIES LABELS validation TIMEOUT 600 COST 100)
  if(STRAPBENCH_BUILD_BENCH)
    add_test(NAME gates_speed_smoke_test
             COMMAND ${STRAPBENCH_TEST_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/speed_smoke_test.py
                     $<TARGET_FILE:strapbench> $<TARGET_FILE:strapbench_bench>)
    set_tests_properties(gates_speed_smoke_test PROPERTIES LABELS validation TIMEOUT 600)
  endif()
endif()
