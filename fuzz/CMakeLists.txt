# libFuzzer targets of the file readers, one per reader (fuzz/README.md): Clang only, with the libraries
# built with -fsanitize=fuzzer-no-link,address,undefined (the `fuzz` preset). scripts/fuzz.sh runs them.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "STRAPBENCH_FUZZ needs Clang (libFuzzer): configure with the `fuzz` preset")
endif()

add_custom_target(strapbench_fuzzers)
# strapbench_add_fuzzer(NAME name SOURCE file.cpp LIBS lib ... [FORMAT f]): FORMAT is the source's FUZZ_FORMAT.
function(strapbench_add_fuzzer)
  cmake_parse_arguments(F "" "NAME;SOURCE;FORMAT" "LIBS" ${ARGN})
  add_executable(${F_NAME} ${F_SOURCE})
  target_link_libraries(${F_NAME} PRIVATE ${F_LIBS} strapbench_options)
  target_compile_options(${F_NAME} PRIVATE -fsanitize=fuzzer)
  target_link_options(${F_NAME} PRIVATE -fsanitize=fuzzer)
  if(F_FORMAT)
    target_compile_definitions(${F_NAME} PRIVATE FUZZ_FORMAT="${F_FORMAT}")
  endif()
  add_dependencies(strapbench_fuzzers ${F_NAME})
endfunction()

foreach(format text npy)
  strapbench_add_fuzzer(NAME fuzz_imu_${format} SOURCE imu_fuzz.cpp FORMAT ${format} LIBS strapbench::io)
endforeach()
# One word here and one row of nav_fuzz.cpp's kFormats per navigation format.
foreach(format text npy kf-gins)
  strapbench_add_fuzzer(NAME fuzz_nav_${format} SOURCE nav_fuzz.cpp FORMAT ${format} LIBS strapbench::io)
endforeach()
strapbench_add_fuzzer(NAME fuzz_init SOURCE init_fuzz.cpp LIBS strapbench::io)
strapbench_add_fuzzer(NAME fuzz_param SOURCE param_fuzz.cpp LIBS strapbench::reference)
