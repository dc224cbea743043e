# strapbench::reference — exact reference trajectories and their IMU increments: analytic motions,
# differentiated by jets through the shared Earth model, integrated by Gauss–Legendre quadrature.
# Depends on the Earth model, lane math and conversions (strapbench::kernels' headers) and io; never on a
# kernel's algorithm headers (attitude/, velocity/, position/, kernels/).
add_library(strapbench_reference STATIC src/params.cpp src/quadrature.cpp src/generator.cpp src/catalogue.cpp
                                        src/output.cpp)
add_library(strapbench::reference ALIAS strapbench_reference)
target_include_directories(strapbench_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(strapbench_reference PUBLIC strapbench::kernels strapbench::io
                                           PRIVATE strapbench_options OpenMP::OpenMP_CXX)
target_compile_definitions(strapbench_reference PRIVATE STRAPBENCH_VERSION="${PROJECT_VERSION}")

if(STRAPBENCH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(STRAPBENCH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
