strapbench_add_test(NAME io_test SOURCES io_test.cpp LIBS strapbench::io LABELS unit)
strapbench_add_test(NAME record_checks_test SOURCES record_checks_test.cpp LIBS strapbench::io LABELS unit)
