strapbench_add_test(NAME validate_errors_test SOURCES errors_test.cpp
                    LIBS strapbench::validate strapbench::reference LABELS unit)
strapbench_add_test(NAME validate_accuracy_test SOURCES accuracy_test.cpp
                    LIBS strapbench::validate strapbench::reference LABELS validation)
strapbench_add_test(NAME validate_one_step_test SOURCES one_step_test.cpp
                    LIBS strapbench::validate strapbench::reference LABELS validation)
strapbench_add_test(NAME validate_invariants_test SOURCES invariants_test.cpp
                    LIBS strapbench::validate strapbench::reference LABELS validation)
