/* The kernel plugin ABI, version 1: what a shared library exports so that strapbench runs its kernels beside
   the catalogue (`--plugin FILE.so`; kernels/README.md, "Testing your own mechanization"). Plain C, so that
   the boundary does not depend on the C++ standard library of either side. A plugin exports one function,
   strapbench_plugin_v1(), returning a table that lives as long as the library; strapbench checks the ABI
   version, the layout sizes, the lane width and the floating-point rule before it calls anything else.

   States and samples cross the boundary as pointers to strapbench's own types, which the plugin includes
   from the installed headers: a state is a NavState<double> (STRAPBENCH_STATE_DOUBLES doubles in its
   declaration order), a sample an Increment<double> (dtheta xyz [rad], dvel xyz [m/s], dt [s]). Every
   function is called from several threads at once on different states: no shared mutable state. */
#ifndef STRAPBENCH_PLUGIN_ABI_H
#define STRAPBENCH_PLUGIN_ABI_H

#include <stddef.h>
#include <stdint.h>

#define STRAPBENCH_PLUGIN_ABI_VERSION 1u
#define STRAPBENCH_PLUGIN_SYMBOL "strapbench_plugin_v1"
#define STRAPBENCH_STATE_DOUBLES 36u
#define STRAPBENCH_INCREMENT_DOUBLES 7u
/* fp_rule: built with floating-point contraction off and without -ffast-math (kernels/README.md). */
#define STRAPBENCH_FP_RULE 0x46505231u

#ifdef __cplusplus
extern "C" {
#endif

enum strapbench_kernel_kind {
  /* A `template <class T> step` over the lane type: the batch engine, the operation census and the work
     gate, bit for bit as in the catalogue. */
  STRAPBENCH_LANE_GENERIC = 1,
  /* step(State&, span<const Increment<double>>) on doubles (Eigen-style code): accuracy, report, orders and
     scalar timing; no batching, no census. */
  STRAPBENCH_SCALAR_ONLY = 2
};

/* Called after each navigation update with the index of its last sample and the state after it. */
typedef void (*strapbench_epoch_fn)(void* ctx, size_t last_sample, const void* state);
/* Called after each update of run_lanes with the update's index and the `lanes` states after it. */
typedef void (*strapbench_lanes_epoch_fn)(void* ctx, size_t epoch, const void* states);

typedef struct strapbench_kernel_entry_v1 {
  const char* name;        /* on the command line and in reports; unique among the loaded kernels */
  const char* description; /* one line */
  const char* source;      /* where the equations come from */
  int32_t coning_order;    /* declared orders (KernelInfo); 0: not declared */
  int32_t sculling_order;
  int32_t samples;        /* raw samples per navigation update (N) */
  int32_t kind;           /* enum strapbench_kernel_kind */
  int32_t rotation_exact; /* the velocity update's rotation term is exact for constant rate and force */
  double max_phi;         /* rotation per update [rad] up to which the declared orders hold */
  double pole_distance_m; /* distance from the pole axis not to come within [m]; 0: pole-safe */
  int64_t census_flops;   /* per update (census/counting.hpp); -1: not counted */
  int64_t census_transcendentals;

  /* One vehicle from *state (a NavState<double>, in and out) through the whole updates that `n` samples
     make; on_epoch (may be NULL) after each. Returns the samples used (a multiple of `samples`). */
  size_t (*run)(void* state, const void* samples, size_t n, strapbench_epoch_fn on_epoch, void* ctx);
  /* Lane-generic kernels only, NULL otherwise. The batch engine on one thread, epoch-major, over `lanes`
     vehicles (states: an array of NavState<double>, in and out), each with its own `epochs` × `samples`
     samples (lane i's at samples + i × epochs × samples); on_epoch after each update. */
  void (*run_lanes)(void* states, size_t lanes, const void* samples, size_t epochs,
                    strapbench_lanes_epoch_fn on_epoch, void* ctx);
  /* Lane-generic kernels only: the batch engine over `vehicles` vehicles from *initial, all fed one stream
     of `n` samples, vehicle-major, on `threads` threads; the best of `repeats` runs in ns per vehicle-step
     (batch/time_batch.hpp, as for the catalogue's kernels). */
  double (*time_batch)(const void* initial, const void* samples, size_t n, size_t vehicles, int32_t threads,
                       int32_t repeats);
} strapbench_kernel_entry_v1;

typedef struct strapbench_plugin_table_v1 {
  uint32_t abi_version;       /* STRAPBENCH_PLUGIN_ABI_VERSION */
  uint32_t state_doubles;     /* STRAPBENCH_STATE_DOUBLES as the plugin was built */
  uint32_t increment_doubles; /* STRAPBENCH_INCREMENT_DOUBLES likewise */
  uint32_t lane_width;        /* doubles per SIMD batch the plugin was built for (strapbench::Batch::size) */
  uint32_t fp_rule;           /* STRAPBENCH_FP_RULE, or 0 when built with -ffast-math */
  /* a * b + c as the plugin's compiler builds it: with contraction on it fuses, and strapbench sees it. */
  double (*fp_probe)(double a, double b, double c);
  uint32_t kernel_count;
  const strapbench_kernel_entry_v1* kernels;
} strapbench_plugin_table_v1;

typedef const strapbench_plugin_table_v1* (*strapbench_plugin_v1_fn)(void);

#ifdef __cplusplus
}
#endif

#endif /* STRAPBENCH_PLUGIN_ABI_H */
