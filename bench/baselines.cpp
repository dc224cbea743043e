#include "baselines.hpp"

#include <span>

#include "strapbench/kernels/catalogue.hpp"
#include "workload.hpp"

namespace strapbench::bench {
namespace {

template <class K>
void run_scalar(NavState<double>* s, std::size_t n, const Increment<double>* in) {
  const std::size_t per = kEpochs * K::kSamples;
  for (std::size_t v = 0; v < n; ++v)
    scalar_vehicle<K, kEpochs>(s[v], in + v * per);
}

}  // namespace

ScalarRun scalar_run(std::string_view kernel) {
  ScalarRun f = nullptr;
  for_each_kernel([&]<class K>() {
    if (K::kInfo.name == kernel)
      f = &run_scalar<K>;
  });
  return f;
}

void eigen_seed_run(eigen_seed::EigenSeedState* s, std::size_t n, const Increment<double>* in) {
  for (std::size_t v = 0; v < n; ++v)
    for (std::size_t e = 0; e < kEpochs; ++e) {
      const Increment<double>& m = in[v * kEpochs + e];
      eigen_seed::eigen_seed_step(s[v], Eigen::Vector3d(m.dtheta.x, m.dtheta.y, m.dtheta.z),
                                  Eigen::Vector3d(m.dvel.x, m.dvel.y, m.dvel.z), m.dt);
    }
}

}  // namespace strapbench::bench
