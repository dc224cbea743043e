strapbench_add_test(NAME montecarlo_driver_test SOURCES driver_test.cpp
                    LIBS strapbench::montecarlo_driver strapbench::reference strapbench::io OpenMP::OpenMP_CXX LABELS unit lanes)
strapbench_add_test(NAME montecarlo_agreement_test SOURCES agreement_test.cpp LIBS strapbench::montecarlo
                    LABELS validation SLOW)
