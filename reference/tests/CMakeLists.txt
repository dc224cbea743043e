set(_libs strapbench::reference)
strapbench_add_test(NAME reference_jet_test SOURCES jet_test.cpp LIBS ${_libs} LABELS unit)
