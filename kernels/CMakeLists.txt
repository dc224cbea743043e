# strapbench::kernels — header-only, lane-generic strapdown kernels, the Earth model and conversions.
add_library(strapbench_kernels INTERFACE)
add_library(strapbench::kernels ALIAS strapbench_kernels)
set_target_properties(strapbench_kernels PROPERTIES EXPORT_NAME kernels)
target_include_directories(strapbench_kernels INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                        $<INSTALL_INTERFACE:include>)
target_link_libraries(strapbench_kernels INTERFACE xsimd)
target_compile_features(strapbench_kernels INTERFACE cxx_std_20)
# The floating-point rule: no implicit contraction. GNU mode (-std=gnu++20, CMake's default) means
# -ffp-contract=fast, and GCC then fuses a*b + c wherever inlining happens to leave the two next to each
# other, which differs between translation units, -march tunings and compilers. With contraction off every
# operation rounds as written, the kernels fuse explicitly (mul_add), and one input gives one output in every
# build. In the interface, so that a program compiling the installed headers gets the same bits as ours.
target_compile_options(strapbench_kernels INTERFACE $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang,AppleClang>:-ffp-contract=off>)

# The plain Eigen implementation of the seed's equations: the tests' cross-check and bench/'s baseline.
# Not part of the installed package.
add_library(strapbench_eigen_baseline INTERFACE)
target_include_directories(strapbench_eigen_baseline INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/baseline)
target_link_libraries(strapbench_eigen_baseline INTERFACE Eigen3::Eigen)

if(STRAPBENCH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
