# strapbench::engine — VehicleBatch<K> of every catalogue kernel, instantiated once for the tree's own
# consumers (the CLI's propagate, the validation's lane runs and timings, the bench, the golden hashes, the
# batch tests, the Python module) instead of in each of their translation units (catalogue_batches.hpp;
# position-independent where the Python module links it). Built as the engine
# runs: OpenMP, and GCC's scheduling pass (cmake/strapbenchOptions.cmake). Not installed.
add_library(strapbench_engine STATIC src/batches_seed.cpp src/batches_multi_sample.cpp src/batches_high_order.cpp)
add_library(strapbench::engine ALIAS strapbench_engine)
target_include_directories(strapbench_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(strapbench_engine PUBLIC strapbench::kernels OpenMP::OpenMP_CXX PRIVATE strapbench_options)
target_compile_options(strapbench_engine PRIVATE "${STRAPBENCH_ENGINE_SCHED_FLAGS}")
