# Compile options for strapbench's own targets (never exported: a consumer of strapbench::kernels chooses
# its own -march, and xsimd follows it). The floating-point rule (-ffp-contract=off) is not here but on
# strapbench::kernels itself (kernels/CMakeLists.txt), so that it reaches every consumer too.
add_library(strapbench_options INTERFACE)
# GCC 12 reports its own AVX-512 intrinsics (_mm512_undefined_pd) as uninitialized once inlined: silenced.
target_compile_options(strapbench_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-psabi -Wno-uninitialized
                                                    $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
# GCC 12 reports -Wrestrict inside libstdc++'s own std::string concatenation and char_traits::copy once
# inlined at -O2, a false positive (GCC bugs 105329 and 105651): silenced for GCC 12 alone, so that every
# other compiler still warns. In place of a pragma in each file that concatenates strings.
target_compile_options(
  strapbench_options
  INTERFACE $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_GREATER_EQUAL:$<CXX_COMPILER_VERSION>,12>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)
# The floating-point rule for every own target, whether or not it links strapbench::kernels (which carries
# it to consumers).
target_compile_options(strapbench_options INTERFACE -ffp-contract=off
                                                    $<$<CXX_COMPILER_ID:GNU>:-fno-tree-slp-vectorize>)
# GCC's first instruction scheduling pass (before register allocation; off by default on x86) with its
# register-pressure model, for the translation units that run the batch engine: a pack-step is a few hundred
# SIMD operations, many independent, more than the out-of-order window holds, and scheduled the engine runs
# faster (bench/README.md, "Build flags", has the figures). Not on every target: the scalar and Eigen
# baselines' loops run slower with it (bench/baselines.cpp).
# Scheduling reorders, it does not change a value: strapbench_golden and kernels_batch_test carry it too.
# Applied per source file: set_source_files_properties(f PROPERTIES COMPILE_OPTIONS "${STRAPBENCH_ENGINE_SCHED_FLAGS}").
set(STRAPBENCH_ENGINE_SCHED_FLAGS "$<$<CXX_COMPILER_ID:GNU>:-fschedule-insns;-fsched-pressure>")
if(STRAPBENCH_ARCH)
  target_compile_options(strapbench_options INTERFACE -march=${STRAPBENCH_ARCH})
endif()
# No -ffast-math anywhere: it links crtfastmath.o, which turns on flush-to-zero for the whole process, and it
# licenses the compiler to drop the NaN checks that lane isolation relies on.
if(STRAPBENCH_SANITIZE)
  target_compile_options(strapbench_options INTERFACE -fsanitize=${STRAPBENCH_SANITIZE} -fno-omit-frame-pointer
                                                      -fno-sanitize-recover=all)
  target_link_options(strapbench_options INTERFACE -fsanitize=${STRAPBENCH_SANITIZE})
endif()

# strapbench_add_test(NAME name SOURCES a.cpp ... LIBS lib ... LABELS unit|validation [lanes] [SLOW] [OPTIMIZED]
#                     [COST c])
# Labels (ctest -L, ci/README.md "The test suite"): unit or validation; `lanes` where the outcome depends on
# the lane width or instruction set (the x86-64-v3 stage runs these); `fast` on every executable not marked
# SLOW (a test of its takes more than a few seconds in Release), which `scripts/test.sh --quick` runs.
# The target strapbench_lanes_checks builds what the x86-64-v3 stage runs: every `lanes` test, and (ci/) the
# golden hashes and the work gate's probes.
add_custom_target(strapbench_lanes_checks)
# STRAPBENCH_TEST_COMPILE_OPTIONS: options of the test executables' own units (the sanitize preset's -O0:
# the code under test, the libraries, keeps the build's -O1, and instrumenting the tests' own inlined
# instantiations at -O1 was most of that build's time); a test marked OPTIMIZED keeps the build's options
# (its own units do most of its run, which at -O0 took longer than their compile saved: ci/README.md).
set(STRAPBENCH_TEST_COMPILE_OPTIONS "" CACHE STRING "Compile options of the test executables' own units")
function(strapbench_add_test)
  cmake_parse_arguments(T "SLOW;OPTIMIZED" "NAME;COST" "SOURCES;LIBS;LABELS" ${ARGN})
  # COST orders ctest -j: the costliest start first, so that no long test is left alone at the end of a run
  # (ctest has no timings of its own on a fresh build).
  if(T_SLOW AND NOT T_COST)
    set(T_COST 60)
  endif()
  set(cost_property "")
  if(T_COST)
    set(cost_property " COST ${T_COST}")
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} strapbench_options GTest::gtest_main)
  if(STRAPBENCH_TEST_COMPILE_OPTIONS AND NOT T_OPTIMIZED)
    target_compile_options(${T_NAME} PRIVATE ${STRAPBENCH_TEST_COMPILE_OPTIONS})
    set_property(TARGET ${T_NAME} PROPERTY STRAPBENCH_TEST_OPTIONS ON)
  endif()
  if(NOT T_SLOW)
    list(APPEND T_LABELS fast)
  endif()
  if("lanes" IN_LIST T_LABELS)
    add_dependencies(strapbench_lanes_checks ${T_NAME})
  endif()
  set_property(GLOBAL APPEND PROPERTY STRAPBENCH_TEST_TARGETS ${T_NAME})
  gtest_discover_tests(${T_NAME} DISCOVERY_TIMEOUT 60)
  # The labels, set by a CTest script read after the discovered tests' (gtest_discover_tests' PROPERTIES
  # would split a list of labels into properties of their own); nothing when the executable is not built.
  set(labels_file ${CMAKE_CURRENT_BINARY_DIR}/${T_NAME}_labels.cmake)
  file(WRITE ${labels_file} "if(DEFINED ${T_NAME}_TESTS)\n"
                            "  set_tests_properties(\${${T_NAME}_TESTS} PROPERTIES LABELS \"${T_LABELS}\"${cost_property})\n"
                            "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_file})
endfunction()

# <gtest/gtest.h> precompiled once (target strapbench_test_pch) and reused by every test executable whose
# compile options match it: parsing and instantiating GoogleTest is a fixed cost of about 1.5 CPU-seconds
# per test translation unit, and there are some seventy (ci/README.md, "The test suite"). A precompiled
# header must be built with the options of its users; the one that differs among the tests is -fopenmp
# (GCC then ignores the header and Clang 14 crashes on it), so the tests that reach OpenMP compile without
# it. strapbench_apply_test_pch() runs once every test target exists (the top CMakeLists.txt).
option(STRAPBENCH_TEST_PCH "Precompile GoogleTest once for the test executables" ON)

# out: TRUE when compiling `target` takes OpenMP's flags, through its own options or a usage requirement
# of what it links (a PRIVATE dependency of a library, $<LINK_ONLY:...>, carries none).
function(_strapbench_reaches_openmp target out)
  get_target_property(options ${target} COMPILE_OPTIONS)
  if(options AND "${options}" MATCHES "openmp")
    set(${out} TRUE PARENT_SCOPE)
    return()
  endif()
  get_target_property(pending ${target} LINK_LIBRARIES)
  set(seen "")
  while(pending)
    list(POP_FRONT pending lib)
    if(NOT lib OR lib MATCHES "^\\$<LINK_ONLY:" OR lib IN_LIST seen OR NOT TARGET ${lib})
      continue()
    endif()
    list(APPEND seen ${lib})
    get_target_property(aliased ${lib} ALIASED_TARGET)
    if(aliased)
      set(lib ${aliased})
    endif()
    if(lib STREQUAL "OpenMP::OpenMP_CXX")
      set(${out} TRUE PARENT_SCOPE)
      return()
    endif()
    get_target_property(interface ${lib} INTERFACE_LINK_LIBRARIES)
    if(interface)
      list(APPEND pending ${interface})
    endif()
  endwhile()
  set(${out} FALSE PARENT_SCOPE)
endfunction()

function(strapbench_apply_test_pch)
  get_property(tests GLOBAL PROPERTY STRAPBENCH_TEST_TARGETS)
  if(NOT STRAPBENCH_TEST_PCH OR NOT tests)
    return()
  endif()
  add_library(strapbench_test_pch STATIC ${PROJECT_SOURCE_DIR}/cmake/test_pch.cpp)
  target_link_libraries(strapbench_test_pch PRIVATE strapbench_options GTest::gtest)
  target_precompile_headers(strapbench_test_pch PRIVATE <gtest/gtest.h>)
  target_compile_options(strapbench_test_pch PRIVATE ${STRAPBENCH_TEST_COMPILE_OPTIONS})
  set(reused 0)
  foreach(t IN LISTS tests)
    _strapbench_reaches_openmp(${t} openmp)
    get_property(own_options TARGET ${t} PROPERTY STRAPBENCH_TEST_OPTIONS)
    if(NOT openmp AND (own_options OR NOT STRAPBENCH_TEST_COMPILE_OPTIONS))
      target_precompile_headers(${t} REUSE_FROM strapbench_test_pch)
      math(EXPR reused "${reused} + 1")
    endif()
  endforeach()
  list(LENGTH tests all)
  message(STATUS "strapbench: GoogleTest precompiled for ${reused} of ${all} test executables")
endfunction()
