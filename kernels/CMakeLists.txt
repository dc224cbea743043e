# strapbench::kernels — header-only, lane-generic strapdown kernels, the Earth model and conversions.
add_library(strapbench_kernels INTERFACE)
add_library(strapbench::kernels ALIAS strapbench_kernels)
set_target_properties(strapbench_kernels PROPERTIES EXPORT_NAME kernels)
target_include_directories(strapbench_kernels INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                        $<INSTALL_INTERFACE:include>)
target_link_libraries(strapbench_kernels INTERFACE xsimd)
target_compile_features(strapbench_kernels INTERFACE cxx_std_20)

# The plain Eigen implementation of the seed's equations: the tests' cross-check and bench/'s baseline.
# Not part of the installed package.
add_library(strapbench_eigen_baseline INTERFACE)
target_include_directories(strapbench_eigen_baseline INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/baseline)
target_link_libraries(strapbench_eigen_baseline INTERFACE Eigen3::Eigen)

if(STRAPBENCH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
