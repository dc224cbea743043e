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
# And no SLP vectorization with GCC: GCC 12's SLP pass fuses the pairs x + a·b, x − a·b of neighbouring
# lanes into vfmaddsub/vfmsubadd although contraction is off (seen in the DCM kernels' scalar step: the
# batch lanes then differ from it in the last bit, and an SSE build, which has no such instruction, from
# both). Clang keeps the rule in its vectorizers. The batch path is explicit SIMD and loses nothing; the
# scalar step loses what SLP gave it (bench/README.md).
target_compile_options(strapbench_kernels INTERFACE $<$<COMPILE_LANG_AND_ID:CXX,GNU>:-fno-tree-slp-vectorize>)
# The functional-iteration kernels build their Chebyshev tables at compile time (iteration/chebyshev.hpp):
# fiter16's take more evaluation steps than Clang's default limit of 2^20 allows (GCC's loop limit is per
# loop, and its default suffices).
target_compile_options(strapbench_kernels INTERFACE
                       $<$<COMPILE_LANG_AND_ID:CXX,Clang,AppleClang>:-fconstexpr-steps=268435456>)

# The plain Eigen implementation of the seed's equations (examples/eigen_seed/, also the scalar-only plugin
# example): the tests' cross-check and bench/'s baseline. Not part of the installed package.
add_library(strapbench_eigen_baseline INTERFACE)
target_include_directories(strapbench_eigen_baseline INTERFACE ${PROJECT_SOURCE_DIR}/examples/eigen_seed)
target_link_libraries(strapbench_eigen_baseline INTERFACE Eigen3::Eigen)

add_subdirectory(engine)

if(STRAPBENCH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
