# ci/: regression gates (accuracy and speed: next issue) and the mutation harness's own check.
# scripts/mutants.sh --self-test applies one mutant (WGS84 1/f mistyped) in a copy of the tree with its own
# build directory, and passes when a test kills it. The full harness runs on demand: ci/README.md.
if(NOT STRAPBENCH_SANITIZE)
  add_test(NAME ci_mutation_harness_self_test COMMAND ${PROJECT_SOURCE_DIR}/scripts/mutants.sh --self-test)
  set_tests_properties(ci_mutation_harness_self_test PROPERTIES LABELS validation TIMEOUT 900)
endif()
