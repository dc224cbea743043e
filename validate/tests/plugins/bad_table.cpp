// Plugins whose tables break one rule each of plugin/abi.h, for validate_plugin_test: BAD_TABLE selects
// which (abi, lanes, state, name, run, count). NO_TABLE: a shared library without the symbol at all.
#include <cstring>

#include "strapbench/lane/lane.hpp"
#include "strapbench/plugin/abi.h"

#ifndef NO_TABLE

namespace {

#define BAD_abi 1
#define BAD_lanes 2
#define BAD_state 3
#define BAD_name 4
#define BAD_run 5
#define BAD_count 6

std::size_t run(void*, const void*, std::size_t n, strapbench_epoch_fn, void*) {
  return n;
}
double probe(double a, double b, double c) {
  return a * b + c;
}

strapbench_kernel_entry_v1 make_entry() {
  strapbench_kernel_entry_v1 e{};
  e.name = "bad-table";
  e.samples = 1;
  e.kind = STRAPBENCH_SCALAR_ONLY;
  e.max_phi = 0.3;
  e.census_flops = e.census_transcendentals = -1;
  e.run = &run;
#if BAD_TABLE == BAD_name
  e.name = "";
#elif BAD_TABLE == BAD_run
  e.run = nullptr;
#endif
  return e;
}

const strapbench_kernel_entry_v1 g_entry = make_entry();

strapbench_plugin_table_v1 make_table() {
  strapbench_plugin_table_v1 t{STRAPBENCH_PLUGIN_ABI_VERSION,
                               STRAPBENCH_STATE_DOUBLES,
                               STRAPBENCH_INCREMENT_DOUBLES,
                               std::uint32_t(strapbench::Batch::size),
                               STRAPBENCH_FP_RULE,
                               &probe,
                               1,
                               &g_entry};
#if BAD_TABLE == BAD_abi
  t.abi_version = 99;
#elif BAD_TABLE == BAD_lanes
  t.lane_width = 3;
#elif BAD_TABLE == BAD_state
  t.state_doubles = 35;
#elif BAD_TABLE == BAD_count
  t.kernel_count = 0;
#endif
  return t;
}

const strapbench_plugin_table_v1 g_table = make_table();

}  // namespace

extern "C" __attribute__((visibility("default"))) const strapbench_plugin_table_v1* strapbench_plugin_v1() {
  return &g_table;
}

#else
extern "C" __attribute__((visibility("default"))) int not_a_strapbench_plugin() {
  return 0;
}
#endif
