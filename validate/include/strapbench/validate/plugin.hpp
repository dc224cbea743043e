// Kernels from shared libraries (kernels/include/strapbench/plugin/abi.h) into kernel_table(), beside the
// catalogue: every consumer of the table (report, gate accuracy, kernels) then runs them as its own.
#pragma once

#include <string>
#include <vector>

#include "strapbench/plugin/abi.h"

namespace strapbench::validate {

/// Loads the plugin at `path` and adds its kernels to kernel_table(). Throws io::InputError naming the file
/// and what is wrong: not a loadable shared library, no strapbench_plugin_v1, another ABI version or layout,
/// another lane width, built without the floating-point rule, an entry without a name or a run, a name that
/// is taken. The library stays loaded for the life of the process: it runs inside it and can crash it.
void load_plugin(const std::string& path);

/// load_plugin for each path, in order.
void load_plugins(const std::vector<std::string>& paths);

/// The ABI entries of the kernels loaded so far, in load order: for strapbench_bench, which times the
/// plugin's own functions rather than the report's wrappers.
const std::vector<const strapbench_kernel_entry_v1*>& plugin_entries();

}  // namespace strapbench::validate
