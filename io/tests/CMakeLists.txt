strapbench_add_test(NAME io_test SOURCES io_test.cpp LIBS strapbench::io LABELS unit)
