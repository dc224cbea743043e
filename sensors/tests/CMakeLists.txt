strapbench_add_test(NAME sensors_philox_test SOURCES philox_test.cpp LIBS strapbench::sensors LABELS unit lanes)
strapbench_add_test(NAME sensors_imu_error_test SOURCES imu_error_test.cpp LIBS strapbench::sensors LABELS unit lanes
                    OPTIMIZED)
