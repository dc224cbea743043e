// IncrementBlock: the IMU samples of N vehicles over a block of epochs, laid out for the batch engine.
//
// A kernel with kSamples = S consumes S raw samples per navigation update, so a block of E epochs holds
// E·S samples per vehicle, addressed by the raw sample index k (epoch k / S, sub-sample k % S): callers feed
// their IMU streams sample by sample and never special-case multi-sample kernels.
//
// Layout ("array of structures of arrays", tiled by pack): for pack p, sample k, field j, lane l,
//   data[((p · K + k) · F + j) · 8 + l],   K = E·S samples, F = Increment fields, 8 = lanes,
// so that the samples one pack consumes are contiguous over the whole block. Vehicle-major runs then read
// one sequential stream per pack (prefetcher-friendly, one TLB page per 64 samples), and an epoch-major
// step reads S·F whole cache lines per pack.
//
// A shared block (IncrementBlock::shared: one IMU stream for every vehicle, as in a parameter sweep or a
// Monte Carlo over initial states) stores one pack, which every pack reads: filling it costs one pack per
// sample instead of N/8, and the engine reads it from cache instead of 56 B per vehicle-step from memory.
// Its padding lanes (the last pack's lanes past N) then run the stream too; they are never read back.
#pragma once

#include <algorithm>
#include <cassert>
#include <cstddef>

#include "strapbench/batch/soa.hpp"

namespace strapbench::batch {

class IncrementBlock {
 public:
  IncrementBlock() = default;
  /// Every sample of every lane starts as resting_increment() (harmless in padding lanes and in samples
  /// never set).
  IncrementBlock(std::size_t vehicles, std::size_t epochs, int samples_per_epoch)
      : IncrementBlock(vehicles, epochs, samples_per_epoch, false) {}
  /// One stream for all `vehicles`: set_all only (see above).
  static IncrementBlock shared(std::size_t vehicles, std::size_t epochs, int samples_per_epoch) {
    return IncrementBlock(vehicles, epochs, samples_per_epoch, true);
  }

  std::size_t vehicles() const { return vehicles_; }
  std::size_t epochs() const { return epochs_; }
  int samples_per_epoch() const { return per_epoch_; }
  /// Raw samples per vehicle: epochs() · samples_per_epoch().
  std::size_t samples() const { return epochs_ * std::size_t(per_epoch_); }
  /// Whether every vehicle reads the same samples (shared()).
  bool is_shared() const { return shared_; }
  /// Packs stored: packs_for(vehicles()), or 1 when shared.
  std::size_t stored_packs() const { return shared_ ? 1 : packs_for(vehicles_); }

  /// Sample k (k < samples()) of one vehicle.
  void set(std::size_t vehicle, std::size_t k, const Increment<double>& in) {
    assert(!shared_ && vehicle < vehicles_ && k < samples() &&
           "set: a per-vehicle block (set_all for a shared one), vehicle and sample in range");
    store_lane(in, at(vehicle / kPack, k) + vehicle % kPack, kPack);
  }
  Increment<double> get(std::size_t vehicle, std::size_t k) const {
    Increment<double> in;
    load_lane(in, at(vehicle / kPack, k) + vehicle % kPack, kPack);
    return in;
  }
  /// Sample k of every vehicle (one IMU stream shared by the whole batch, e.g. a parameter sweep).
  void set_all(std::size_t k, const Increment<double>& in) {
    Increment<double> m = in;
    for (std::size_t p = 0; p < stored_packs(); ++p) {
      double* dst = at(p, k);
      // Padding lanes keep resting, except in a shared block, whose one pack every pack reads.
      const std::size_t lanes = shared_ ? kPack : std::min(kPack, vehicles_ - p * kPack);
      m.for_each_field([&](double& v) {
        for (std::size_t l = 0; l < lanes; ++l)
          dst[l] = v;
        dst += kPack;
      });
    }
  }

  /// The pack's samples from sample k on: sample k + m, field j, lane l at [(m · F + j) · 8 + l].
  const double* pack_samples(std::size_t pack, std::size_t k) const { return at(pack, k); }
  /// Doubles from one sample of a pack to the next.
  std::size_t sample_pitch() const { return std::size_t(fields_) * kPack; }

 private:
  IncrementBlock(std::size_t vehicles, std::size_t epochs, int samples_per_epoch, bool shared)
      : vehicles_(vehicles),
        epochs_(epochs),
        per_epoch_(samples_per_epoch),
        fields_(field_count<Increment<double>>()),
        shared_(shared),
        data_(stored_packs() * epochs * std::size_t(samples_per_epoch) * std::size_t(fields_) * kPack) {
    assert(samples_per_epoch >= 1 && "an epoch takes at least one sample");
    const Increment<double> rest = resting_increment();
    for (std::size_t p = 0; p < stored_packs(); ++p)
      for (std::size_t k = 0; k < samples(); ++k)
        for (std::size_t l = 0; l < kPack; ++l)
          store_lane(rest, at(p, k) + l, kPack);
  }
  double* at(std::size_t pack, std::size_t k) {
    return data_.data() + ((shared_ ? 0 : pack) * samples() + k) * sample_pitch();
  }
  const double* at(std::size_t pack, std::size_t k) const {
    return data_.data() + ((shared_ ? 0 : pack) * samples() + k) * sample_pitch();
  }

  std::size_t vehicles_ = 0, epochs_ = 0;
  int per_epoch_ = 1;
  int fields_ = 0;
  bool shared_ = false;
  AlignedDoubles data_;
};

}  // namespace strapbench::batch
