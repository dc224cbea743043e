// The translation unit that builds strapbench_test_pch, the test executables' precompiled GoogleTest
// (cmake/strapbenchOptions.cmake, strapbench_apply_test_pch).
