strapbench_add_test(NAME cli_test SOURCES cli_test.cpp LIBS strapbench::io strapbench::kernels LABELS unit)
target_compile_definitions(cli_test PRIVATE STRAPBENCH_EXE="$<TARGET_FILE:strapbench>")
add_dependencies(cli_test strapbench)

strapbench_add_test(NAME help_test SOURCES help_test.cpp LIBS strapbench::kernels LABELS unit)
target_compile_definitions(help_test PRIVATE STRAPBENCH_EXE="$<TARGET_FILE:strapbench>")
add_dependencies(help_test strapbench)

strapbench_add_test(NAME options_cli_test SOURCES options_test.cpp LABELS unit)
target_compile_definitions(options_cli_test PRIVATE STRAPBENCH_EXE="$<TARGET_FILE:strapbench>")
add_dependencies(options_cli_test strapbench)

strapbench_add_test(NAME conventions_test SOURCES conventions_test.cpp LIBS strapbench::io strapbench::kernels LABELS unit)
target_compile_definitions(conventions_test PRIVATE STRAPBENCH_EXE="$<TARGET_FILE:strapbench>")
add_dependencies(conventions_test strapbench)

strapbench_add_test(NAME edges_test SOURCES edges_test.cpp LABELS unit)
target_compile_definitions(edges_test PRIVATE STRAPBENCH_EXE="$<TARGET_FILE:strapbench>")
add_dependencies(edges_test strapbench)
strapbench_add_test(NAME pole_cli_test SOURCES pole_test.cpp LABELS unit)
target_compile_definitions(pole_cli_test PRIVATE STRAPBENCH_EXE="$<TARGET_FILE:strapbench>")
add_dependencies(pole_cli_test strapbench)

strapbench_add_test(NAME npy_cli_test SOURCES npy_cli_test.cpp LIBS strapbench::io strapbench::kernels LABELS unit)
target_compile_definitions(npy_cli_test PRIVATE STRAPBENCH_EXE="$<TARGET_FILE:strapbench>")
add_dependencies(npy_cli_test strapbench)

strapbench_add_test(NAME kf_gins_cli_test SOURCES kf_gins_cli_test.cpp LIBS strapbench::io strapbench::kernels
                    LABELS unit)
target_compile_definitions(kf_gins_cli_test PRIVATE STRAPBENCH_EXE="$<TARGET_FILE:strapbench>")
add_dependencies(kf_gins_cli_test strapbench)

strapbench_add_test(NAME mechanize_chunks_test SOURCES mechanize_chunks_test.cpp LIBS strapbench::io
                    strapbench::kernels LABELS unit)
target_compile_definitions(mechanize_chunks_test PRIVATE STRAPBENCH_EXE="$<TARGET_FILE:strapbench>")
add_dependencies(mechanize_chunks_test strapbench)

strapbench_add_test(NAME propagate_test SOURCES propagate_test.cpp LIBS strapbench::io strapbench::kernels LABELS unit)
target_compile_definitions(propagate_test PRIVATE STRAPBENCH_EXE="$<TARGET_FILE:strapbench>")
add_dependencies(propagate_test strapbench)

strapbench_add_test(NAME libm_variants_test SOURCES libm_variants_test.cpp LIBS strapbench::io strapbench::kernels
                    LABELS validation)
target_compile_definitions(libm_variants_test PRIVATE STRAPBENCH_EXE="$<TARGET_FILE:strapbench>")
add_dependencies(libm_variants_test strapbench)

strapbench_add_test(NAME imu_errors_cli_test SOURCES imu_errors_cli_test.cpp LIBS strapbench::io strapbench::kernels
                    LABELS unit)
target_compile_definitions(imu_errors_cli_test PRIVATE STRAPBENCH_EXE="$<TARGET_FILE:strapbench>")
add_dependencies(imu_errors_cli_test strapbench)

# MPI (STRAPBENCH_MPI): mpirun -np 1, 2, 3 against one process, on loopback and shared memory only.
# TIMEOUT is a hang guard (a run that should abort and does not), not a speed limit: each case takes seconds.
if(STRAPBENCH_MPI)
  foreach(case montecarlo propagate bad-input failing-rank)
    add_test(NAME Mpi.${case}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_test.sh ${case} $<TARGET_FILE:strapbench> ${MPIEXEC_EXECUTABLE}
                     ${CMAKE_CURRENT_BINARY_DIR}/mpi_${case})
    set_tests_properties(Mpi.${case} PROPERTIES TIMEOUT 300)
  endforeach()
  if(STRAPBENCH_SANITIZE)
    # OpenMPI 4.1 leaks in its plugins at MPI_Finalize and unloads them before LeakSanitizer runs, so the
    # leaks have no module a suppression could name: leak checks off for these tests, ASan and UBSan on.
    foreach(case montecarlo propagate bad-input failing-rank)
      set_tests_properties(Mpi.${case} PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
    endforeach()
  endif()
  set_tests_properties(Mpi.montecarlo Mpi.propagate PROPERTIES LABELS "mpi;validation;fast")
  set_tests_properties(Mpi.bad-input Mpi.failing-rank PROPERTIES LABELS "mpi;unit;fast")
endif()
