# ci/: the checks another project's CI can run. golden/: the reproducibility check (every build reproduces
# the committed hashes of reference data and kernel states; see ci/README.md).
add_executable(strapbench_golden golden/golden.cpp)
target_link_libraries(strapbench_golden PRIVATE strapbench::kernels strapbench::io strapbench::reference
                                                OpenMP::OpenMP_CXX strapbench_options)
if(STRAPBENCH_BUILD_TESTS)
  add_test(NAME ci_golden_hashes COMMAND strapbench_golden --check ${CMAKE_CURRENT_SOURCE_DIR}/golden/hashes.txt)
  set_tests_properties(ci_golden_hashes PROPERTIES LABELS validation)
endif()
