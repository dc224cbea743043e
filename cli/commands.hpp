// The subcommands of `strapbench`; each lives in its own cmd_*.cpp and is listed once in main.cpp.
#pragma once

namespace strapbench::cli {

/// Each returns the process exit code; argv[first] is the first argument after the subcommand name.
int cmd_mechanize(int argc, char** argv, int first);
int cmd_kernels(int argc, char** argv, int first);
int cmd_report(int argc, char** argv, int first);
int cmd_propagate(int argc, char** argv, int first);
int cmd_reference(int argc, char** argv, int first);
int cmd_gate(int argc, char** argv, int first);
int cmd_montecarlo(int argc, char** argv, int first);
int cmd_compare(int argc, char** argv, int first);
/// `strapbench --version`: the version, the build type, -march, the SIMD instruction set and its lanes.
int print_version();

}  // namespace strapbench::cli
