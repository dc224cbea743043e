// VehicleBatch<K>: N vehicles propagated by catalogue kernel K, 8 per AVX-512 pack, packs across OpenMP
// threads. The kernel source is the very template the scalar path runs, instantiated for T = Batch.
//
//   strapbench::batch::VehicleBatch<strapbench::SeedKernel> b(initial_states, {.threads = 2});
//   auto in = b.make_increments(epochs);          // E epochs × kSamples samples per vehicle
//   in.set(vehicle, k, increment);                // raw sample k of one vehicle
//   b.run(in);                                    // vehicle-major: each pack runs all E epochs in registers
//   b.step(in, e);                                // or epoch-major: every vehicle one update (epoch e)
//   NavState<double> s = b.state(i);  std::vector<bool> bad = b.nonfinite();
//
// Storage: states as structure of arrays, field j of vehicle i at states[j · stride + i], rows 64-byte
// aligned, N padded to whole packs; padding lanes rest at the equator (see soa.hpp) so they never trap,
// produce NaN or go subnormal. One extra row per vehicle is a sticky non-finite word (zero while finite).
//
// Determinism: a pack's arithmetic does not depend on which thread runs it, in which order, or on the other
// lanes of its pack (the kernels are branch-free per lane), so results are bit-identical for any thread
// count, schedule and N; tails are padded packs, never a scalar loop.
#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <span>
#include <tuple>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "strapbench/batch/increment_block.hpp"
#include "strapbench/batch/soa.hpp"

namespace strapbench::batch {

/// epoch_major: all vehicles advance one epoch, then the next (on-line use: increments arrive per epoch).
/// vehicle_major: each pack runs every epoch of a block with its state in registers (off-line batches).
enum class Order { epoch_major, vehicle_major };

struct BatchOptions {
  /// OpenMP threads across packs; 0: the OpenMP default (OMP_NUM_THREADS or all cores).
  int threads = 0;
  /// Fewer packs than this per thread run on one thread: a fork/join costs more than many pack-steps, so tiny
  /// batches are faster alone (and the results are the same either way).
  int min_packs_per_thread = 16;
  /// How packs are shared out. 0 (or less): each thread first takes one contiguous share of all but a
  /// sixteenth of the packs, then the rest goes guided, each grab half the asking thread's share of what
  /// remains, down to a single pack (few grabs, and the last ones small, so threads finish together).
  /// k >= 1: k equal chunks per thread, handed out dynamically (1: one equal range each). The results are
  /// the same bits whatever the choice; only the balance between unequal cores changes.
  int chunks_per_thread = 0;
};

/// Whether kernel K reads its increments through a staging copy (K::kStageIncrements, default false): a
/// pack's block, up to kStageDoubles at a time, copied into a buffer on the stack and read from there.
template <class K>
constexpr bool stages_increments() {
  if constexpr (requires { K::kStageIncrements; })
    return K::kStageIncrements;
  else
    return false;
}

template <class K>
class VehicleBatch {
 public:
  using Kernel = K;
  static constexpr int kSamples = K::kSamples;

  explicit VehicleBatch(std::span<const NavState<double>> initial, BatchOptions opt = {})
      : n_(initial.size()),
        stride_(row_stride(initial.size())),
        fields_(field_count<NavState<double>>()),
        opt_(opt),
        states_((std::size_t(fields_) + 1) * stride_) {
    const NavState<double> rest = resting_state();
    for (std::size_t i = 0; i < stride_; ++i) {
      const NavState<double>& s = i < n_ ? initial[i] : rest;
      store_lane(s, states_.data() + i, stride_);
      poison()[i] = nonfinite_word(s);
    }
  }
  /// N copies of one initial state.
  VehicleBatch(std::size_t n, const NavState<double>& initial, BatchOptions opt = {})
      : VehicleBatch(std::vector<NavState<double>>(n, initial), opt) {}

  std::size_t size() const { return n_; }
  std::size_t packs() const { return packs_for(n_); }
  const BatchOptions& options() const { return opt_; }
  void set_threads(int threads) { opt_.threads = threads; }

  /// An increment block shaped for this batch and kernel: `epochs` updates, kSamples samples each.
  IncrementBlock make_increments(std::size_t epochs) const { return IncrementBlock(n_, epochs, kSamples); }
  /// One stream for every vehicle (increment_block.hpp: set_all only, one pack stored).
  IncrementBlock make_shared_increments(std::size_t epochs) const {
    return IncrementBlock::shared(n_, epochs, kSamples);
  }

  /// Epoch-major: every vehicle one navigation update with the samples of `epoch` in `in`.
  void step(const IncrementBlock& in, std::size_t epoch = 0) { advance(in, epoch, 1); }

  /// Every epoch of `in`, in the given order. The results are bit-identical between the two orders.
  void run(const IncrementBlock& in, Order order = Order::vehicle_major) {
    if (order == Order::vehicle_major) {
      advance(in, 0, in.epochs());
    } else {
      for (std::size_t e = 0; e < in.epochs(); ++e)
        advance(in, e, 1);
    }
  }

  NavState<double> state(std::size_t i) const {
    assert(i < n_ && "state(i): vehicle index past the batch");
    NavState<double> s;
    load_lane(s, states_.data() + i, stride_);
    return s;
  }
  std::vector<NavState<double>> states() const {
    std::vector<NavState<double>> out(n_);
    for (std::size_t i = 0; i < n_; ++i)
      out[i] = state(i);
    return out;
  }
  /// Replaces one vehicle's state, and its non-finite record with whether this state is finite.
  void set_state(std::size_t i, const NavState<double>& s) {
    assert(i < n_ && "set_state(i): vehicle index past the batch");
    store_lane(s, states_.data() + i, stride_);
    poison()[i] = nonfinite_word(s);
  }

  /// Per vehicle, sticky: was it given a non-finite value (NaN or ±Inf: in its initial or set state, or in
  /// an increment it consumed), or did its state become one at any step so far?
  ///
  /// Checked where such a value can enter: states as they are set, every increment as a step consumes it,
  /// and the whole state at the end of each step() or run() (each pack's block of epochs). A state that
  /// becomes non-finite inside a block by overflow stays so to the block's end, because NaN and Inf are
  /// absorbing in the updates that carry it (q ⊗ p and its normalization, v + Δv, φ + Δφ, ...; the history
  /// fields are copies of those or of increments), so this records the same vehicles as a check of every
  /// state after every step (batch_test compares the two for every kernel) at a fifth of the cost: 7 adds
  /// per seed step for its one sample instead of 37 for its state.
  std::vector<bool> nonfinite() const {
    std::vector<bool> out(n_);
    for (std::size_t i = 0; i < n_; ++i)
      out[i] = !std::isfinite(poison()[i]);
    return out;
  }
  std::size_t nonfinite_count() const {
    std::size_t c = 0;
    for (std::size_t i = 0; i < n_; ++i)
      c += !std::isfinite(poison()[i]);
    return c;
  }

  /// Advances packs [first, last) through `epochs` updates from epoch `first_epoch` on, one pack at a time
  /// (its state in L1 over the epochs). This is what each thread runs on its share.
  /// One pack, not two side by side: two paid only while every step ended in a non-finite probe of every
  /// field and Horner-deep polynomials; since the probe moved to block ends and the polynomials to Estrin's
  /// scheme, one pack is faster at every N, most at N = 10^6, where a pack change has fewer prefetches in
  /// flight (bench/README.md, "The C++ interface").
  /// Flattened: GCC's inliner otherwise leaves the kernel's helpers as calls that pass every lane value
  /// through the stack. A range rather than one pack per call, because the flattened body starts by
  /// materialising its constants: paid once per range.
  STRAPBENCH_FLATTEN void advance_packs(std::size_t first, std::size_t last, const IncrementBlock& in,
                                        std::size_t first_epoch, std::size_t epochs);

  /// Threads a step or run of this batch uses: the option, capped so that each has min_packs_per_thread.
  int thread_count() const {
#ifdef _OPENMP
    const int want = opt_.threads > 0 ? opt_.threads : omp_get_max_threads();
#else
    const int want = 1;
#endif
    const long by_size = long(packs()) / std::max(1, opt_.min_packs_per_thread);
    return int(std::max(1L, std::min(long(want), by_size)));
  }

 private:
  double* poison() {
    return states_.data() + std::size_t(fields_) * stride_;
  }
  const double* poison() const {
    return states_.data() + std::size_t(fields_) * stride_;
  }

  void advance(const IncrementBlock& in, std::size_t first_epoch, std::size_t epochs);

  std::size_t n_, stride_;
  int fields_;
  BatchOptions opt_;
  AlignedDoubles states_;
};

// The two members that run kernel K, defined outside the class so that they are not inline: a translation
// unit that declares `extern template class VehicleBatch<K>` (strapbench/engine/catalogue_batches.hpp) then
// calls the one instantiation strapbench::engine compiled instead of compiling its own.

template <class K>
void VehicleBatch<K>::advance_packs(std::size_t first, std::size_t last, const IncrementBlock& in,
                                    std::size_t first_epoch, std::size_t epochs) {
  const std::size_t pitch = in.sample_pitch();
  const std::size_t epoch_doubles = pitch * kSamples;
  constexpr std::size_t kLine = 64 / sizeof(double);
  const auto prefetch_increments = [&](const double* at, std::size_t n_epochs) {
    for (std::size_t d = 0; d < n_epochs * epoch_doubles; d += kLine)
      __builtin_prefetch(at + d, 0);
  };
  const int rows = fields_ + 1;  // the state's rows and the non-finite word
  const auto prefetch_rows = [&](std::size_t p) {
    const double* base = states_.data() + p * kPack;
    for (int j = 0; j < rows; ++j)
      __builtin_prefetch(base + std::size_t(j) * stride_, 1);
  };
  // Software prefetch, because the out-of-order window holds less than one step, so a load issued by the
  // step itself would wait the whole memory latency, and the hardware prefetchers stop at 4 KiB pages
  // (a four-sample pack-step reads 28 lines) and cannot follow the 38 state rows (38 pages apart at
  // N = 10^6).
  // A run over the whole block (vehicle-major) reads its packs' increments as one stream: pack p's last
  // sample is followed in memory by pack p + 1's first. Each epoch asks for the one kStream epochs on,
  // across pack boundaries, so the requests in flight stay few and even; the next pack's state rows are
  // asked for at each pack's start. It replaced a burst (the rows and also the next pack's first 4 epochs
  // of increments at each pack's start, then 2 epochs ahead within the pack: over a hundred requests at
  // once for quat4) whose timing, not the memory bandwidth, was what cost the four- and five-sample kernels
  // at large N (bench/README.md, "The C++ interface"). Spreading the rows over the epochs too, or asking
  // four epochs ahead instead of two, gained nothing that held at both N = 4096 and N = 10^6.
  // Other runs (a step, or a part of the block) keep the burst and stream within each pack only: their
  // packs' increments are not contiguous, and a step has one epoch to spread over.
  constexpr std::size_t kAhead = 4, kStream = 2;
  // A staged kernel copies each pack's increments, kStageDoubles (32 KiB) at a time, into `stage` and
  // reads them from there, with no prefetch of them at all: `taylor4`'s step reading its block straight
  // from memory ran slower than from an L1-resident pack whatever the prefetch scheme, and its staged copy
  // recovers most of that (bench/README.md, "`taylor4` at N = 10⁶"). The copy's loads are many and
  // independent, so their misses overlap; the step's own were not hidden. A lighter step cannot pay for
  // the copy, hence the kernel's choice. One epoch (a step) is not staged: its copy has no more misses to
  // overlap than the step's own loads.
  constexpr bool kStage = stages_increments<K>();
  constexpr std::size_t kStageDoubles = 4096;
  const bool staged = kStage && !in.is_shared() && epochs > 1 && epoch_doubles <= kStageDoubles;
  const std::size_t stage_epochs = staged ? kStageDoubles / epoch_doubles : 0;
  alignas(64) std::array<double, kStage ? kStageDoubles : 1> stage;
  const bool one_stream =
      !staged && first_epoch == 0 && epochs == in.epochs() && !in.is_shared() && first < last;
  const double* stream_end = one_stream ? in.pack_samples(last - 1, 0) + in.samples() * pitch : nullptr;
  std::array<Increment<Batch>, kSamples> m;
  NavState<Batch> s;
  for (std::size_t p = first; p < last; ++p) {
    const bool next = p + 1 < last;
    if (next)
      prefetch_rows(p + 1);
    if (next && !one_stream && !staged)
      prefetch_increments(in.pack_samples(p + 1, first_epoch * kSamples), std::min(epochs, kAhead));
    double* base = states_.data() + p * kPack;
    load_pack(s, base, stride_);
    Batch bad = Batch::load_aligned(base + std::size_t(fields_) * stride_);
    const double* const block = in.pack_samples(p, first_epoch * kSamples);
    const double* src = block;
    // Where the stream ends: the range's last increment, or this pack's last one of the run.
    const double* end = one_stream ? stream_end : src + epochs * epoch_doubles;
    for (std::size_t e = 0; e < epochs; ++e) {
      if (staged) {
        if (e % stage_epochs == 0) {
          // Lanes, not memcpy: glibc picks its copy by CPU, and the work gate counts these instructions.
          // The empty asm keeps GCC from turning the loop back into a memcpy call.
          const std::size_t n = std::min(stage_epochs, epochs - e) * epoch_doubles;
          const double* from = block + e * epoch_doubles;
          for (std::size_t d = 0; d < n; d += kPack) {
            Batch::load_aligned(from + d).store_aligned(stage.data() + d);
            asm volatile("" ::: "memory");
          }
          src = stage.data();
        }
      } else if (std::size_t(end - src) >= (kStream + 1) * epoch_doubles) {
        prefetch_increments(src + kStream * epoch_doubles, 1);
      }
      for (int k = 0; k < kSamples; ++k, src += pitch)
        load_pack(m[k], src, kPack);
      bad += std::apply([](auto&... x) { return nonfinite_probe(x...); }, m);
      K::template step<Batch>(s, std::span<const Increment<Batch>, kSamples>(m));
    }
    store_pack(s, base, stride_);
    bad += nonfinite_probe(s);
    bad.store_aligned(base + std::size_t(fields_) * stride_);
  }
}

template <class K>
void VehicleBatch<K>::advance(const IncrementBlock& in, std::size_t first_epoch, std::size_t epochs) {
  assert(in.vehicles() == n_ && in.samples_per_epoch() == kSamples && first_epoch + epochs <= in.epochs() &&
         "advance: the block must hold this batch's vehicles, the kernel's samples per epoch and the epochs "
         "asked for");
  const std::size_t np = packs();
  const int threads = thread_count();
  if (threads == 1) {  // no parallel region at all: even a team of one costs a microsecond or two
    advance_packs(0, np, in, first_epoch, epochs);
    return;
  }
  // Contiguous runs of packs, handed out as threads ask: every pack costs the same, but the cores of a
  // shared machine do not run at the same speed (a neighbour, an interrupt, a thread woken later), and
  // with equal static ranges the slowest core sets the time.
  if (opt_.chunks_per_thread <= 0) {
    // A share each of all but a reserve of np / 16 packs, then guided over the reserve: each grab half the
    // asking thread's share of what remains, down to a pack, so no thread waits long at the end. Each grab
    // costs (a contended atomic, the body's constants, a range's first pack not prefetched), so their
    // number is what the schedule sets, and this one makes fewer than guided from the start.
    // The reserve absorbs a thread that starts late (a passive worker wakes well after the fork) or runs
    // slow, up to about a sixteenth of the work; a core slowed more than that over a whole call sets the
    // time (guided from the start would rebalance it; so does chunks_per_thread = k, at k grabs per
    // thread). The comparison with guided from the start: bench/README.md, "Threads: what to set".
    const std::size_t reserve = np / 16, T = std::size_t(threads);
    const std::size_t share = std::max<std::size_t>(1, (np - reserve) / T);
    std::atomic<std::size_t> next{0};
#pragma omp parallel num_threads(threads)
    for (;;) {
      std::size_t lo = next.load(std::memory_order_relaxed), take = 0;
      do {
        if (lo >= np)
          break;
        // Never past np: the T shares end at T * share <= np - reserve (or share is 1, and lo < np).
        take = lo + share <= T * share ? share : std::max<std::size_t>(1, (np - lo) / (2 * T));
      } while (!next.compare_exchange_weak(lo, lo + take, std::memory_order_relaxed));
      if (lo >= np)
        break;
      advance_packs(lo, lo + take, in, first_epoch, epochs);
    }
    return;
  }
  const std::size_t per_chunk =
      std::max<std::size_t>(1, np / (std::size_t(threads) * std::size_t(opt_.chunks_per_thread)));
  const long chunks = long((np + per_chunk - 1) / per_chunk);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (long c = 0; c < chunks; ++c) {
    const std::size_t p0 = std::size_t(c) * per_chunk;
    advance_packs(p0, std::min(np, p0 + per_chunk), in, first_epoch, epochs);
  }
}

}  // namespace strapbench::batch
