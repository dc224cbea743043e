// Every catalogue kernel, scalar and batched, through the installed headers only, compiled as another
// team's project would (CMake's default -std=gnu++20, i.e. GCC's -ffp-contract=fast unless the package's
// interface says otherwise): after 4096 samples of a tumbling, accelerating motion, every lane of the batch
// state must equal the scalar state in all its fields, bit for bit. This is the floating-point rule reaching
// a consumer (kernels/README.md); without it GCC fuses differently in the two instantiations.
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <span>
#include <vector>

#include <strapbench/kernels/catalogue.hpp>

namespace {

using namespace strapbench;
constexpr std::size_t L = kLanes<Batch>;

Increment<double> sample(std::size_t lane, int k) {
  const double dt = 0.01, t = k * dt, w = 0.5 + 0.3 * double(lane);
  return {Vec3<double>{1.5 * std::cos(w * t), 1.2 * std::sin(w * t), 0.4 + 0.1 * double(lane)} * dt,
          Vec3<double>{2.0 * std::sin(t), 1.0 - 0.1 * double(lane), -9.7} * dt, dt};
}

NavState<double> start(std::size_t lane) {
  return NavState<double>::initial(
      normalized(Quat<double>{0.9, 0.1 * double(lane), -0.3, 0.2}), Vec3<double>{30, -4, 1},
      (10.0 + 7.0 * double(lane)) * 0.0174532925199432957, 0.1 * double(lane), 50.0 * double(lane));
}

template <class K>
int check() {
  constexpr int N = K::kSamples;
  std::array<NavState<double>, L> scalar;
  for (std::size_t i = 0; i < L; ++i)
    scalar[i] = start(i);
  // The batch state, lane i = scalar[i], through the field list (the batch engine's own layout rule).
  NavState<Batch> batch;
  {
    std::vector<std::array<double, L>> rows;
    for (std::size_t i = 0; i < L; ++i) {
      std::size_t f = 0;
      auto s = scalar[i];
      s.for_each_field([&](double& v) {
        if (rows.size() <= f)
          rows.emplace_back();
        rows[f++][i] = v;
      });
    }
    std::size_t f = 0;
    batch.for_each_field([&](Batch& v) { v = Batch::load_unaligned(rows[f++].data()); });
  }
  for (int k = 0; k + N <= 4096; k += N) {
    std::array<Increment<Batch>, N> in_b;
    std::array<std::array<Increment<double>, N>, L> in_s;
    for (int j = 0; j < N; ++j) {
      std::array<Increment<double>, L> in;
      alignas(64) double buf[7][L];
      for (std::size_t i = 0; i < L; ++i) {
        in[i] = sample(i, k + j);
        const double v[7] = {in[i].dtheta.x, in[i].dtheta.y, in[i].dtheta.z, in[i].dvel.x,
                             in[i].dvel.y,   in[i].dvel.z,   in[i].dt};
        for (int c = 0; c < 7; ++c)
          buf[c][i] = v[c];
      }
      in_b[j] = {{Batch::load_aligned(buf[0]), Batch::load_aligned(buf[1]), Batch::load_aligned(buf[2])},
                 {Batch::load_aligned(buf[3]), Batch::load_aligned(buf[4]), Batch::load_aligned(buf[5])},
                 Batch::load_aligned(buf[6])};
      for (std::size_t i = 0; i < L; ++i)
        in_s[i][j] = in[i];
    }
    for (std::size_t i = 0; i < L; ++i)
      K::template step<double>(scalar[i], std::span<const Increment<double>, N>(in_s[i].data(), N));
    K::template step<Batch>(batch, std::span<const Increment<Batch>, N>(in_b.data(), N));
  }
  int differ = 0;
  for (std::size_t i = 0; i < L; ++i) {
    std::vector<double> want, got;
    auto s = scalar[i];
    s.for_each_field([&](double& v) { want.push_back(v); });
    auto b = batch;
    b.for_each_field([&](Batch& v) { got.push_back(lane_get(v, i)); });
    for (std::size_t f = 0; f < want.size(); ++f)
      if (std::memcmp(&want[f], &got[f], sizeof(double)) != 0 &&
          !(std::isnan(want[f]) && std::isnan(got[f]))) {
        ++differ;
        if (differ == 1)
          std::printf("%.*s: lane %zu field %zu differs from the scalar step: %.17g vs %.17g\n",
                      int(K::kInfo.name.size()), K::kInfo.name.data(), i, f, got[f], want[f]);
      }
  }
  return differ;
}

}  // namespace

int main() {
  int differ = 0, kernels = 0;
  for_each_kernel([&]<class K>() {
    differ += check<K>() != 0;
    ++kernels;
  });
  std::printf("consumer: %d of %d kernels' batch lanes equal the scalar step bit for bit (%zu lanes)\n",
              kernels - differ, kernels, L);
  return differ == 0 ? 0 : 1;
}
