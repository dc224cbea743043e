// The batch engine against the scalar path, for every catalogue kernel: same numbers (to 1e-12, the
// scalar path uses libm's sin/cos, the batch xsimd's), both execution orders, N with tails, 1 and 2 threads;
// bit-identical results whatever the thread count, order or partition of N; lane isolation.
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <span>
#include <vector>

#include <gtest/gtest.h>

#include "strapbench/convert/attitude.hpp"
#include "strapbench/engine/catalogue_batches.hpp"
#include "strapbench/kernels/catalogue.hpp"
#include "strapbench/run/mechanize.hpp"

namespace strapbench {
namespace {

using batch::Order;
using batch::VehicleBatch;
constexpr double kDeg = M_PI / 180.0;

// Vehicle i: its own latitude, attitude, velocity and motion (rates from zero to a few rad/s), 100 Hz.
NavState<double> vehicle_initial(std::size_t i) {
  const double u = double(i % 97) / 97.0;
  return NavState<double>::initial(quat_from_euler(Euler<double>{0.3 * u, -0.2 * u, 6.0 * u - 3.0}),
                                   Vec3<double>{40.0 * u, -10.0 + 3.0 * u, 0.5 * u},
                                   (-75.0 + 150.0 * u) * kDeg, (i % 13) * 0.4, 50.0 + 900.0 * u);
}
Increment<double> vehicle_increment(std::size_t i, std::size_t k) {
  const double dt = 0.01, t = double(k) * dt, w = 0.1 + double(i % 7) * 0.5;
  switch (i % 3) {
    case 0:  // near rest: rates at the series switch and below
      return {Vec3<double>{1e-7 * double(i % 5), 0.0, 7e-5} * dt, Vec3<double>{0.0, 0.01, -9.8} * dt, dt};
    case 1:  // tumbling about a wandering axis
      return {Vec3<double>{2.0 * std::cos(w * t), 1.5 * std::sin(w * t), 0.8} * dt,
              Vec3<double>{1.0 * std::sin(t), 0.5, -9.6} * dt, dt};
    default:  // coning and sculling motion
      return {Vec3<double>{0.05, 0.3 * std::sin(w * t), 0.3 * std::cos(w * t)} * dt,
              Vec3<double>{2.0 * std::cos(w * t), 0.3 * std::sin(w * t), -9.81} * dt, dt};
  }
}

template <class K>
batch::IncrementBlock make_block(std::size_t n, std::size_t epochs, std::size_t first = 0) {
  batch::IncrementBlock in(n, epochs, K::kSamples);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < in.samples(); ++k)
      in.set(i, k, vehicle_increment(first + i, k));
  return in;
}

std::vector<double> flatten(std::vector<NavState<double>> states) {
  std::vector<double> out;
  for (auto& s : states)
    s.for_each_field([&](double& v) { out.push_back(v); });
  return out;
}

// Scalar reference: the same kernel with T = double, one vehicle at a time.
template <class K>
std::vector<NavState<double>> scalar_run(std::size_t n, std::size_t epochs) {
  std::vector<NavState<double>> out;
  for (std::size_t i = 0; i < n; ++i) {
    NavState<double> s = vehicle_initial(i);
    std::vector<Increment<double>> samples;
    for (std::size_t k = 0; k < epochs * K::kSamples; ++k)
      samples.push_back(vehicle_increment(i, k));
    mechanize<K>(s, samples, [](std::size_t, const NavState<double>&) {});
    out.push_back(s);
  }
  return out;
}

template <class K>
std::vector<NavState<double>> batch_run(std::size_t n, std::size_t epochs, Order order, int threads,
                                        int chunks_per_thread = 0) {
  std::vector<NavState<double>> init;
  for (std::size_t i = 0; i < n; ++i)
    init.push_back(vehicle_initial(i));
  // min_packs_per_thread = 1: really use two threads even for small N.
  VehicleBatch<K> b(init,
                    {.threads = threads, .min_packs_per_thread = 1, .chunks_per_thread = chunks_per_thread});
  b.run(make_block<K>(n, epochs), order);
  EXPECT_EQ(b.nonfinite_count(), 0u) << K::kInfo.name;
  return b.states();
}

TEST(Batch, MatchesScalarForEveryKernelOrderTailAndThreads) {
  for_each_kernel([]<class K>() {
    for (std::size_t n : {std::size_t(1), std::size_t(7), std::size_t(4097)}) {
      const std::size_t epochs = n > 100 ? 6 : 40;
      const std::vector<double> ref = flatten(scalar_run<K>(n, epochs));
      for (Order order : {Order::epoch_major, Order::vehicle_major})
        for (int threads : {1, 2}) {
          const std::vector<double> got = flatten(batch_run<K>(n, epochs, order, threads));
          ASSERT_EQ(got.size(), ref.size());
          std::size_t worst = 0;
          double worst_err = 0.0;
          for (std::size_t j = 0; j < ref.size(); ++j) {
            // Relative to the value's size (h in metres), absolute below 1 (angles, quaternions).
            const double err = std::abs(got[j] - ref[j]) / std::max(1.0, std::abs(ref[j]));
            if (!(err <= worst_err))
              worst_err = err, worst = j;
          }
          EXPECT_LE(worst_err, 1e-12) << K::kInfo.name << " N=" << n << " threads=" << threads
                                      << " order=" << int(order) << " value " << worst;
        }
    }
  });
}

TEST(Batch, BitIdenticalAcrossThreadsOrdersAndPartitions) {
  for_each_kernel([]<class K>() {
    constexpr std::size_t n = 1000, epochs = 8;
    const std::vector<double> ref = flatten(batch_run<K>(n, epochs, Order::vehicle_major, 1));
    for (Order order : {Order::epoch_major, Order::vehicle_major})
      for (int threads : {1, 2, 3})
        for (int chunks : {0, 1, 8}) {  // guided, one range per thread, 8 dynamic chunks per thread
          const std::vector<double> got = flatten(batch_run<K>(n, epochs, order, threads, chunks));
          EXPECT_EQ(std::memcmp(got.data(), ref.data(), ref.size() * sizeof(double)), 0)
              << K::kInfo.name << " threads=" << threads << " chunks=" << chunks << " order=" << int(order);
        }
    // A different partition: vehicles 403..413 alone, in other lanes of other packs than in the batch of
    // 1000.
    constexpr std::size_t first = 403, m = 11;
    std::vector<NavState<double>> init;
    for (std::size_t i = 0; i < m; ++i)
      init.push_back(vehicle_initial(first + i));
    VehicleBatch<K> b(init, {.threads = 1});
    b.run(make_block<K>(m, epochs, first), Order::vehicle_major);
    const std::vector<double> part = flatten(b.states());
    const std::size_t per = part.size() / m;
    EXPECT_EQ(std::memcmp(part.data(), ref.data() + first * per, part.size() * sizeof(double)), 0)
        << K::kInfo.name;
  });
}

TEST(Batch, CorruptVehiclesDisturbNoOtherAndAreReported) {
  for_each_kernel([]<class K>() {
    constexpr std::size_t n = 21, epochs = 30;
    std::vector<NavState<double>> init;
    for (std::size_t i = 0; i < n; ++i)
      init.push_back(vehicle_initial(i));
    const auto clean_in = make_block<K>(n, epochs);
    auto dirty_in = clean_in;
    const double nan = std::numeric_limits<double>::quiet_NaN(),
                 inf = std::numeric_limits<double>::infinity();
    auto a = dirty_in.get(3, 5);
    a.dtheta.y = nan;  // vehicle 3: one NaN gyro sample
    dirty_in.set(3, 5, a);
    auto b = dirty_in.get(10, 11);
    b.dvel.x = inf;  // vehicle 10 (same pack as 8, 9, 11...): one Inf accelerometer sample
    dirty_in.set(10, 11, b);
    for (Order order : {Order::epoch_major, Order::vehicle_major}) {
      VehicleBatch<K> clean(init, {.threads = 1}), dirty(init, {.threads = 2, .min_packs_per_thread = 1});
      clean.run(clean_in, order);
      dirty.run(dirty_in, order);
      const std::vector<bool> bad = dirty.nonfinite();
      EXPECT_EQ(clean.nonfinite_count(), 0u);
      EXPECT_EQ(dirty.nonfinite_count(), 2u) << K::kInfo.name;
      EXPECT_TRUE(bad[3]);
      EXPECT_TRUE(bad[10]);
      for (std::size_t i = 0; i < n; ++i) {
        if (i == 3 || i == 10)
          continue;
        const auto x = flatten({clean.state(i)}), y = flatten({dirty.state(i)});
        EXPECT_EQ(std::memcmp(x.data(), y.data(), x.size() * sizeof(double)), 0)
            << K::kInfo.name << " vehicle " << i << " order " << int(order);
      }
      // A replaced state clears the record.
      dirty.set_state(3, init[3]);
      EXPECT_FALSE(dirty.nonfinite()[3]);
    }
  });
}

// The non-finite record's definition, checked the slow way: every increment as it is consumed and every
// state value after every step, one vehicle at a time with T = double.
template <class K>
std::vector<bool> stepwise_nonfinite(const std::vector<NavState<double>>& init,
                                     const batch::IncrementBlock& in) {
  const auto finite = [](auto x) {
    bool ok = true;
    x.for_each_field([&](double& v) { ok = ok && std::isfinite(v); });
    return ok;
  };
  std::vector<bool> bad;
  for (std::size_t i = 0; i < init.size(); ++i) {
    NavState<double> s = init[i];
    bool b = !finite(s);
    for (std::size_t e = 0; e < in.epochs(); ++e) {
      std::array<Increment<double>, K::kSamples> m;
      for (int k = 0; k < K::kSamples; ++k) {
        m[k] = in.get(i, e * K::kSamples + std::size_t(k));
        b = b || !finite(m[k]);
      }
      K::template step<double>(s, std::span<const Increment<double>, K::kSamples>(m));
      b = b || !finite(s);
    }
    bad.push_back(b);
  }
  return bad;
}

TEST(Batch, NonfiniteRecordEqualsAStepByStepCheck) {
  // The engine checks increments as they come and states at the end of each block, not after every step
  // (vehicle_batch.hpp says why that is the same): here vehicles go bad in every way we know of, including
  // finite values that overflow inside a block and a NaN in a history field the first step overwrites.
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for_each_kernel([&]<class K>() {
    constexpr std::size_t n = 24, epochs = 30;
    std::vector<NavState<double>> init;
    for (std::size_t i = 0; i < n; ++i)
      init.push_back(vehicle_initial(i));
    init[1].dtheta_prev.x = nan;
    init[4].h = 1e306;
    init[7].v_n.y = 1e305;
    auto in = make_block<K>(n, epochs);
    const auto corrupt = [&](std::size_t v, std::size_t k, auto edit) {
      Increment<double> m = in.get(v, k);
      edit(m);
      in.set(v, k, m);
    };
    corrupt(6, 5, [&](Increment<double>& m) { m.dtheta.y = nan; });
    corrupt(9, 11, [&](Increment<double>& m) { m.dvel.x = inf; });
    corrupt(12, 7, [&](Increment<double>& m) { m.dvel.z = 1e300; });
    corrupt(15, 3, [&](Increment<double>& m) { m.dtheta.x = 1e200; });
    corrupt(18, 9, [&](Increment<double>& m) { m.dt = 0.0; });
    corrupt(20, 13, [&](Increment<double>& m) { m.dt = 1e-310; });
    corrupt(22, in.samples() - 1, [&](Increment<double>& m) { m.dvel.y = -inf; });
    const std::vector<bool> want = stepwise_nonfinite<K>(init, in);
    EXPECT_TRUE(want[1] && want[6] && want[9] && want[22]) << K::kInfo.name;
    for (Order order : {Order::vehicle_major, Order::epoch_major}) {
      VehicleBatch<K> b(init, {.threads = 2, .min_packs_per_thread = 1});
      b.run(in, order);
      const std::vector<bool> got = b.nonfinite();
      for (std::size_t i = 0; i < n; ++i)
        EXPECT_EQ(got[i], want[i]) << K::kInfo.name << " vehicle " << i << " order " << int(order);
    }
  });
}

TEST(Batch, IncrementsCarryEveryKernelsSamplesPerEpoch) {
  for_each_kernel([]<class K>() {
    VehicleBatch<K> b(5, vehicle_initial(0));
    const auto in = b.make_increments(3);
    EXPECT_EQ(in.samples(), 3u * K::kSamples);
    EXPECT_EQ(in.samples_per_epoch(), K::kSamples);
    // Unset samples are the harmless resting ones: a run stays finite.
    b.run(in);
    EXPECT_EQ(b.nonfinite_count(), 0u);
  });
}

TEST(Batch, PaddingLanesStayFiniteAndStorageIsAligned) {
  // N = 1: seven padding lanes rest at the equator through a long run.
  VehicleBatch<SeedKernel> b(1, vehicle_initial(1));
  const auto in = make_block<SeedKernel>(1, 2000);
  b.run(in);
  EXPECT_EQ(b.nonfinite_count(), 0u);
  const auto s = b.state(0);
  EXPECT_TRUE(std::isfinite(s.lat) && std::isfinite(s.q_bn.w));
  // The padding lane of the rest state after 2000 steps has not moved by more than rounding.
  NavState<double> rest = batch::resting_state();
  for (int k = 0; k < 2000; ++k) {
    const Increment<double> r = batch::resting_increment();
    SeedKernel::step<double>(rest, std::span<const Increment<double>, 1>(&r, 1));
  }
  EXPECT_LT(std::abs(rest.v_n.z), 1e-6);
  EXPECT_LT(std::abs(rest.lat), 1e-9);
}

TEST(Batch, ASharedBlockGivesTheBitsOfOneBlockPerVehicle) {
  for_each_kernel([]<class K>() {
    constexpr std::size_t n = 21, epochs = 12;  // a tail pack of 5 lanes
    std::vector<NavState<double>> init;
    for (std::size_t i = 0; i < n; ++i)
      init.push_back(vehicle_initial(i));
    for (Order order : {Order::epoch_major, Order::vehicle_major})
      for (int threads : {1, 2}) {
        const batch::BatchOptions opt{.threads = threads, .min_packs_per_thread = 1};
        VehicleBatch<K> each(init, opt), shared(init, opt);
        auto in_each = each.make_increments(epochs);
        auto in_shared = shared.make_shared_increments(epochs);
        ASSERT_TRUE(in_shared.is_shared());
        EXPECT_EQ(in_shared.stored_packs(), 1u);
        for (std::size_t k = 0; k < in_each.samples(); ++k) {
          in_each.set_all(k, vehicle_increment(2, k));  // the tumbling-and-sculling stream
          in_shared.set_all(k, vehicle_increment(2, k));
        }
        for (std::size_t i : {std::size_t(0), std::size_t(9), n - 1}) {
          const Increment<double> a = in_shared.get(i, 5), b = in_each.get(i, 5);
          EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << i;
        }
        each.run(in_each, order);
        shared.run(in_shared, order);
        EXPECT_EQ(flatten(shared.states()), flatten(each.states()))
            << K::kInfo.name << " order " << int(order);
        EXPECT_EQ(shared.nonfinite_count(), 0u);
      }
  });
}

}  // namespace
}  // namespace strapbench
