strapbench_add_test(NAME bench_counting_test SOURCES counting_test.cpp LIBS strapbench::kernels LABELS unit)
target_include_directories(bench_counting_test PRIVATE ${PROJECT_SOURCE_DIR}/bench)
