set(_libs strapbench::reference)
strapbench_add_test(NAME reference_jet_test SOURCES jet_test.cpp LIBS ${_libs} LABELS unit)
strapbench_add_test(NAME reference_closed_form_test SOURCES closed_form_test.cpp LIBS ${_libs} LABELS unit)
strapbench_add_test(NAME reference_quadrature_test SOURCES quadrature_test.cpp LIBS ${_libs} LABELS unit)
strapbench_add_test(NAME reference_finite_difference_test SOURCES finite_difference_test.cpp LIBS ${_libs} LABELS unit)
strapbench_add_test(NAME reference_roundtrip_test SOURCES roundtrip_test.cpp LIBS ${_libs} LABELS unit)
strapbench_add_test(NAME reference_params_test SOURCES params_test.cpp LIBS ${_libs} LABELS unit)
# End to end through io's readers, the seed kernel and the `strapbench` executable.
strapbench_add_test(NAME reference_mechanize_test SOURCES mechanize_test.cpp LIBS ${_libs} strapbench::kernels
                    LABELS validation)
target_compile_definitions(reference_mechanize_test PRIVATE STRAPBENCH_EXE="$<TARGET_FILE:strapbench>")
add_dependencies(reference_mechanize_test strapbench)
strapbench_add_test(NAME reference_body_interval_test SOURCES body_interval_test.cpp LIBS ${_libs} LABELS unit)
strapbench_add_test(NAME reference_polar_test SOURCES polar_test.cpp LIBS ${_libs} LABELS unit)
