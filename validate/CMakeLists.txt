# strapbench::validate — kernel output against reference truth: error metrics and the scalar accuracy runs
# that the suite, reports and gates are made of.
add_library(strapbench_validate STATIC src/errors.cpp)
add_library(strapbench::validate ALIAS strapbench_validate)
target_include_directories(strapbench_validate PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(strapbench_validate PUBLIC strapbench::io strapbench::kernels PRIVATE strapbench_options)

if(STRAPBENCH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
