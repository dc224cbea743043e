strapbench_add_test(NAME errorstate_linearization_test SOURCES linearization_test.cpp
                    LIBS strapbench::errorstate strapbench::reference strapbench::io LABELS validation
                    OPTIMIZED)
