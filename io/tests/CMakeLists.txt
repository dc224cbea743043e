strapbench_add_test(NAME io_test SOURCES io_test.cpp LIBS strapbench::io LABELS unit)
strapbench_add_test(NAME io_json_test SOURCES json_test.cpp LIBS strapbench::io LABELS unit)
strapbench_add_test(NAME record_checks_test SOURCES record_checks_test.cpp LIBS strapbench::io LABELS unit)
strapbench_add_test(NAME io_fast_test SOURCES text_errors_test.cpp round_trip_test.cpp npy_test.cpp gps_week_test.cpp
                    imu_stream_test.cpp
                    LIBS strapbench::io
                    LABELS unit)

# numpy reads strapbench's .npy and strapbench reads numpy.save's (skipped without /usr/bin/python3 + numpy).
find_program(STRAPBENCH_IO_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT STRAPBENCH_IO_PYTHON3)
  set(STRAPBENCH_IO_PYTHON3 "")
endif()
strapbench_add_test(NAME io_numpy_test SOURCES numpy_interop_test.cpp LIBS strapbench::io LABELS unit)
target_compile_definitions(io_numpy_test PRIVATE STRAPBENCH_PYTHON3="${STRAPBENCH_IO_PYTHON3}"
                           STRAPBENCH_NUMPY_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/numpy_interop.py")
strapbench_add_test(NAME io_writers_test SOURCES writers_test.cpp LIBS strapbench::io LABELS unit)
