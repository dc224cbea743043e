# ci/: the checks another project's CI can run (ci/README.md).
# golden/: the reproducibility check: every build reproduces the committed hashes of reference data and
# kernel states.
add_executable(strapbench_golden golden/golden.cpp)
# Built as the engine is, so that the hashes cover the scheduled code (cmake/strapbenchOptions.cmake).
set_source_files_properties(golden/golden.cpp PROPERTIES COMPILE_OPTIONS "${STRAPBENCH_ENGINE_SCHED_FLAGS}")
target_link_libraries(strapbench_golden PRIVATE strapbench::engine strapbench::io strapbench::reference strapbench::montecarlo_driver
                                                OpenMP::OpenMP_CXX strapbench_options)
if(STRAPBENCH_BUILD_TESTS)
  add_test(NAME ci_golden_hashes COMMAND strapbench_golden --check ${CMAKE_CURRENT_SOURCE_DIR}/golden/hashes.txt)
  set_tests_properties(ci_golden_hashes PROPERTIES LABELS "validation;lanes;fast")
endif()

# gates/: the regression gates behind `strapbench gate accuracy|work|speed` (cli/cmd_gate.cpp), and the
# work gate's probe, which Valgrind runs.
add_library(strapbench_gates STATIC gates/src/baseline.cpp gates/src/compare.cpp gates/src/accuracy.cpp
                                    gates/src/work.cpp gates/src/run.cpp)
target_include_directories(strapbench_gates PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/gates/include)
target_link_libraries(strapbench_gates PUBLIC strapbench::validate strapbench::io
                                       PRIVATE nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX strapbench_options)

# The probe: STRAPBENCH_PROBE_ARCH names the -march of the instruction counts (the baseline's rows carry it).
if(STRAPBENCH_ARCH)
  set(strapbench_probe_arch "${STRAPBENCH_ARCH}")
else()
  set(strapbench_probe_arch "default")
endif()
function(strapbench_add_probe name selftest)
  add_executable(${name} ${PROJECT_SOURCE_DIR}/ci/gates/probe/work_probe.cpp)
  # One thread and no libgomp: the instruction count holds the kernel and nothing of a runtime.
  target_link_libraries(${name} PRIVATE strapbench::kernels strapbench::census strapbench_options)
  target_compile_options(${name} PRIVATE -Wno-unknown-pragmas)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/bench)  # workload.hpp: the bench's workload
  target_compile_definitions(${name} PRIVATE STRAPBENCH_PROBE_ARCH="${strapbench_probe_arch}"
                                             STRAPBENCH_PROBE_SELFTEST=${selftest})
endfunction()
strapbench_add_probe(strapbench_work_probe 0)
if(STRAPBENCH_SANITIZE)
  # Nothing under the sanitizers runs it (the work gate counts an uninstrumented probe), so it is not built.
  set_target_properties(strapbench_work_probe PROPERTIES EXCLUDE_FROM_ALL ON)
else()
  install(TARGETS strapbench_work_probe)
endif()
add_dependencies(strapbench_lanes_checks strapbench_golden strapbench_work_probe)

if(STRAPBENCH_BUILD_TESTS)
  add_subdirectory(gates/tests)
endif()

# The mutation harness's own check: scripts/mutants.sh --self-test applies one mutant (WGS84 1/f mistyped) in
# a copy of the tree with its own build directory, and passes when a test kills it. The full harness runs on
# demand.
if(STRAPBENCH_BUILD_TESTS AND NOT STRAPBENCH_SANITIZE)
  add_test(NAME ci_mutation_harness_self_test COMMAND ${PROJECT_SOURCE_DIR}/scripts/mutants.sh --self-test)
  set_tests_properties(ci_mutation_harness_self_test PROPERTIES LABELS validation TIMEOUT 900 COST 60)
endif()

# Driver functions a screen long: no function body outside the tests is longer than 100 lines
# (scripts/function_lengths.py, a brace scanner; its output names each one over). Once, in a build without
# the sanitizers: the sources are the same in every build.
if(STRAPBENCH_BUILD_TESTS AND NOT STRAPBENCH_SANITIZE)
  add_test(NAME ci_function_lengths COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/function_lengths.py
                                            --max 100 ${PROJECT_SOURCE_DIR})
  set_tests_properties(ci_function_lengths PROPERTIES LABELS "unit;fast")
endif()
