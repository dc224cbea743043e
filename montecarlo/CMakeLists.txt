# strapbench::montecarlo — many vehicles with their own IMU errors on the batch engine's layout
# (driver.hpp, header-only), their statistics beside the error-state model's P (src/run.cpp), the
# `strapbench montecarlo` job and plot_montecarlo.py.
add_library(strapbench_montecarlo STATIC src/run.cpp)
add_library(strapbench::montecarlo ALIAS strapbench_montecarlo)
target_include_directories(strapbench_montecarlo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(strapbench_montecarlo PUBLIC strapbench::sensors strapbench::errorstate strapbench::kernels
                      PRIVATE strapbench::reference strapbench::io strapbench::parallel strapbench_options
                              OpenMP::OpenMP_CXX)
target_compile_definitions(strapbench_montecarlo PRIVATE STRAPBENCH_VERSION="${PROJECT_VERSION}")

if(STRAPBENCH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
