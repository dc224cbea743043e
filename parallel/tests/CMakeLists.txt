strapbench_add_test(NAME parallel_owned_test SOURCES owned_test.cpp LIBS strapbench::parallel LABELS unit)
