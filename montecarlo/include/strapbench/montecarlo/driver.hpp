// MonteCarloBatch<K>: N vehicles on one reference motion, each with its own IMU errors, through catalogue
// kernel K on the batch engine's layout (batch/soa.hpp: structure of arrays, one pack of kLanes vehicles
// per SIMD register, packs across OpenMP threads).
//
// Sensor errors are applied on the fly inside the batched loop: every pack reads the one shared stream of
// exact increments, corrupts it per lane (sensors::corrupt_sample: Philox keyed by seed, vehicle and sample,
// the noise of ~16 samples drawn ahead by sensors::NoiseChunk) and steps the kernel; nothing is materialized
// per vehicle but its state and its error processes. Vehicle i's result depends on (seed, i) only: the same
// bits for any N, thread count or block split.
#pragma once

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "strapbench/batch/soa.hpp"
#include "strapbench/sensors/imu_error.hpp"

namespace strapbench::montecarlo {

template <class K>
class MonteCarloBatch {
 public:
  static constexpr int kSamples = K::kSamples;

  /// n vehicles, numbers first … first + n − 1 of the run (one rank's share), all starting at `initial`,
  /// with errors of `spec` drawn for `seed`; samples at interval dt.
  MonteCarloBatch(std::size_t n, const NavState<double>& initial, const sensors::ImuErrorSpec& spec,
                  double dt, std::uint64_t seed, int threads = 1, std::uint64_t first = 0)
      : n_(n),
        first_(first),
        stride_(batch::row_stride(n)),
        coef_(spec, dt),
        seed_(seed),
        threads_(threads),
        nav_(std::size_t(batch::field_count<NavState<double>>()) * stride_),
        err_(std::size_t(batch::field_count<sensors::ImuErrorState<double>>()) * stride_) {
    for (std::size_t i = 0; i < stride_; ++i) {  // padding lanes: real draws of vehicles n.., never read
      batch::store_lane(initial, nav_.data() + i, stride_);
      batch::store_lane(sensors::draw_imu_errors<double>(coef_.si, seed_, first_ + i), err_.data() + i,
                        stride_);
    }
  }

  std::size_t size() const { return n_; }
  /// The run's number of this batch's vehicle 0.
  std::uint64_t first() const { return first_; }
  const sensors::ImuErrorCoefficients& coefficients() const { return coef_; }

  /// Every vehicle through the shared exact samples `exact`, whose first is sample number k0 of the run
  /// (the generator's counter); exact.size() a multiple of kSamples.
  void advance(std::span<const Increment<double>> exact, std::uint32_t k0) {
    assert(exact.size() % kSamples == 0 && "a block of whole navigation updates");
    const std::size_t np = batch::packs_for(n_);
    const int threads = std::max(1, std::min<int>(threads_, int(np)));
    if (threads == 1) {
      advance_packs(0, np, exact, k0);
      return;
    }
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (long c = 0; c < long(np); c += 16)
      advance_packs(std::size_t(c), std::min(np, std::size_t(c) + 16), exact, k0);
  }

  /// Vehicle first() + i.
  NavState<double> state(std::size_t i) const {
    NavState<double> s;
    batch::load_lane(s, nav_.data() + i, stride_);
    return s;
  }
  sensors::ImuErrorState<double> errors(std::size_t i) const {
    sensors::ImuErrorState<double> e;
    batch::load_lane(e, err_.data() + i, stride_);
    return e;
  }

 private:
  /// Samples per NoiseChunk: whole pairs of whole updates, about 16 samples (the run's noise is drawn ahead,
  /// a chunk at a time, while its Philox words and normals stay in the L1 cache).
  static constexpr std::size_t kChunk = 2 * std::size_t(kSamples) * std::max(1, 8 / kSamples);

  /// Flattened, as the batch engine's loop (lane.hpp: otherwise the helpers pass lanes through the stack).
  STRAPBENCH_FLATTEN void advance_packs(std::size_t first, std::size_t last,
                                        std::span<const Increment<double>> exact, std::uint32_t k0) {
    NavState<Batch> s;
    sensors::ImuErrorState<Batch> e;
    sensors::NoiseChunk<Batch, kChunk> noise;
    std::array<Increment<Batch>, kSamples> m;
    for (std::size_t p = first; p < last; ++p) {
      double* nav = nav_.data() + p * batch::kPack;
      double* err = err_.data() + p * batch::kPack;
      batch::load_pack(s, nav, stride_);
      batch::load_pack(e, err, stride_);
      const sensors::VehicleKey<sensors::IntLanesOf<Batch>> key(
          seed_, sensors::vehicle_lanes<Batch>(first_ + p * batch::kPack));
      sensors::ErrorTerms<Batch> terms = sensors::error_terms(e, coef_);  // constant but for the biases
      const auto broadcast = [&](std::size_t k) {
        const Increment<double>& x = exact[k];
        return Increment<Batch>{{Batch(x.dtheta.x), Batch(x.dtheta.y), Batch(x.dtheta.z)},
                                {Batch(x.dvel.x), Batch(x.dvel.y), Batch(x.dvel.z)},
                                Batch(x.dt)};
      };
      for (std::size_t k = 0; k < exact.size(); k += kChunk) {
        const std::size_t n = std::min(kChunk, exact.size() - k);  // a multiple of kSamples
        noise.draw(key, coef_, k0 + std::uint32_t(k), n);
        for (std::size_t u = 0; u < n; u += kSamples) {
          for (std::size_t j = 0; j < std::size_t(kSamples); ++j)
            m[j] = sensors::corrupt_sample(broadcast(k + u + j), e, terms, coef_, noise, u + j);
          K::template step<Batch>(s, std::span<const Increment<Batch>, kSamples>(m));
        }
      }
      batch::store_pack(s, nav, stride_);
      batch::store_pack(e, err, stride_);
    }
  }

  std::size_t n_;
  std::uint64_t first_;
  std::size_t stride_;
  sensors::ImuErrorCoefficients coef_;
  std::uint64_t seed_;
  int threads_;
  batch::AlignedDoubles nav_, err_;
};

}  // namespace strapbench::montecarlo
