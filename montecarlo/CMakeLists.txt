# strapbench::montecarlo — many vehicles with their own IMU errors on the batch engine's layout
# (driver.hpp, header-only: strapbench::montecarlo_driver), their statistics beside the error-state model's P
# (src/run.cpp), the `strapbench montecarlo` job and plot_montecarlo.py.
add_library(strapbench_montecarlo_driver INTERFACE)
add_library(strapbench::montecarlo_driver ALIAS strapbench_montecarlo_driver)
target_include_directories(strapbench_montecarlo_driver INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(strapbench_montecarlo_driver INTERFACE strapbench::sensors strapbench::kernels)

add_library(strapbench_montecarlo STATIC src/run.cpp)
add_library(strapbench::montecarlo ALIAS strapbench_montecarlo)
target_link_libraries(strapbench_montecarlo PUBLIC strapbench::montecarlo_driver strapbench::errorstate
                      PRIVATE strapbench::reference strapbench::io strapbench::parallel strapbench_options
                              OpenMP::OpenMP_CXX)
target_compile_definitions(strapbench_montecarlo PRIVATE STRAPBENCH_VERSION="${PROJECT_VERSION}")

if(STRAPBENCH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
