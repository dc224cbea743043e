# ci/: the checks another project's CI can run (ci/README.md).
# golden/: the reproducibility check: every build reproduces the committed hashes of reference data and
# kernel states.
add_executable(strapbench_golden golden/golden.cpp)
target_link_libraries(strapbench_golden PRIVATE strapbench::kernels strapbench::io strapbench::reference
                                                OpenMP::OpenMP_CXX strapbench_options)
if(STRAPBENCH_BUILD_TESTS)
  add_test(NAME ci_golden_hashes COMMAND strapbench_golden --check ${CMAKE_CURRENT_SOURCE_DIR}/golden/hashes.txt)
  set_tests_properties(ci_golden_hashes PROPERTIES LABELS validation)
endif()

# The mutation harness's own check: scripts/mutants.sh --self-test applies one mutant (WGS84 1/f mistyped) in
# a copy of the tree with its own build directory, and passes when a test kills it. The full harness runs on
# demand.
if(STRAPBENCH_BUILD_TESTS AND NOT STRAPBENCH_SANITIZE)
  add_test(NAME ci_mutation_harness_self_test COMMAND ${PROJECT_SOURCE_DIR}/scripts/mutants.sh --self-test)
  set_tests_properties(ci_mutation_harness_self_test PROPERTIES LABELS validation TIMEOUT 900)
endif()
