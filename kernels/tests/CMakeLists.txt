set(_libs strapbench::kernels strapbench_eigen_baseline)
strapbench_add_test(NAME kernels_lane_test SOURCES lane_test.cpp LIBS ${_libs} LABELS unit lanes)
strapbench_add_test(NAME kernels_trig_test SOURCES trig_test.cpp LIBS ${_libs} LABELS unit lanes)
strapbench_add_test(NAME kernels_gauss_jordan_test SOURCES gauss_jordan_test.cpp LIBS ${_libs} LABELS unit)
strapbench_add_test(NAME kernels_earth_test SOURCES earth_test.cpp LIBS ${_libs} LABELS unit)
strapbench_add_test(NAME kernels_convert_test SOURCES convert_test.cpp LIBS ${_libs} LABELS unit)
strapbench_add_test(NAME kernels_seed_test SOURCES seed_test.cpp LIBS ${_libs} LABELS unit)
strapbench_add_test(NAME kernels_seed_lanes_test SOURCES seed_lanes_test.cpp LIBS ${_libs} LABELS unit lanes)
strapbench_add_test(NAME kernels_batch_test SOURCES batch_test.cpp LIBS ${_libs} strapbench::engine LABELS unit lanes
                    COST 60)
# The engine's scheduling flags (cmake/strapbenchOptions.cmake): scalar = batch bit for bit in that code too.
set_source_files_properties(batch_test.cpp PROPERTIES COMPILE_OPTIONS "${STRAPBENCH_ENGINE_SCHED_FLAGS}")

# find_package(strapbench) from an installed copy, in a project of its own (not under sanitizers: the
# consumer is built with its own flags).
if(NOT STRAPBENCH_SANITIZE)
  add_test(NAME kernels_package_consumer
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer -DREADME=${PROJECT_SOURCE_DIR}/README.md
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
  set_tests_properties(kernels_package_consumer PROPERTIES LABELS unit COST 80)
endif()
strapbench_add_test(NAME kernels_coning_test SOURCES coning_test.cpp LIBS ${_libs} LABELS unit)
strapbench_add_test(NAME kernels_sculling_test SOURCES sculling_test.cpp LIBS ${_libs} LABELS unit)
strapbench_add_test(NAME kernels_catalogue_test SOURCES catalogue_test.cpp LIBS ${_libs} LABELS unit lanes
                    OPTIMIZED)
strapbench_add_test(NAME kernels_high_order_test SOURCES high_order_test.cpp LIBS ${_libs} LABELS unit)
strapbench_add_test(NAME kernels_second_order_sculling_test SOURCES second_order_sculling_test.cpp LIBS ${_libs} LABELS unit)
strapbench_add_test(NAME kernels_position_test SOURCES position_test.cpp LIBS ${_libs} LABELS unit)
strapbench_add_test(NAME kernels_rotvec_dcm_test SOURCES rotvec_dcm_test.cpp LIBS ${_libs} LABELS unit)
strapbench_add_test(NAME kernels_wgs84_published_test SOURCES wgs84_published_test.cpp LIBS ${_libs} LABELS unit)
strapbench_add_test(NAME kernels_gravity_models_test SOURCES gravity_models_test.cpp LIBS ${_libs} LABELS unit lanes)
strapbench_add_test(NAME kernels_functional_iteration_test SOURCES functional_iteration_test.cpp LIBS ${_libs} strapbench_census LABELS unit lanes)
strapbench_add_test(NAME kernels_wander_test SOURCES wander_test.cpp LIBS ${_libs} LABELS unit lanes)
