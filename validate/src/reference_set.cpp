#include "strapbench/validate/reference_set.hpp"

#include <chrono>

#include "strapbench/io/imu_file.hpp"
#include "strapbench/reference/catalogue.hpp"
#include "strapbench/reference/generator.hpp"
#include "strapbench/reference/quadrature.hpp"

namespace strapbench::validate {

namespace {

Vec3<double> to_double(const Vec3<reference::Real>& v) {
  return {static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z)};
}

}  // namespace

Reference& ReferenceSet::get(const std::string& motion, const std::string& params, double rate,
                             double duration, double t0) {
  auto& slot = refs_[{motion, params, rate, duration, t0}];
  if (slot)
    return *slot;
  const auto t_start = std::chrono::steady_clock::now();
  auto ref = std::make_unique<Reference>();
  ref->motion = motion;
  ref->params = params;
  ref->rate = rate;
  ref->duration = duration;
  ref->t0 = t0;
  ref->trajectory = reference::make_motion(motion, params, &ref->resolved);
  const reference::ReferenceData data =
      reference::generate(*ref->trajectory, {.rate = rate, .duration = duration, .t0 = t0});
  ref->samples = io::to_increments(data.imu, data.truth.front().t);
  ref->t.reserve(data.truth.size());
  ref->truth.reserve(data.truth.size());
  for (const io::NavRecord& r : data.truth) {
    ref->t.push_back(r.t);
    ref->truth.push_back(truth_epoch(r));
  }
  ref->initial_record = data.truth.front();
  ref->initial = io::to_state(ref->initial_record);
  slot = std::move(ref);
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return *slot;
}

const BodyTruth& ReferenceSet::body(Reference& ref, int n) {
  auto it = ref.body.find(n);
  if (it != ref.body.end())
    return it->second;
  BodyTruth b;
  const long updates = long(ref.samples.size()) / n;
  b.phi.resize(updates);
  b.dvel_b0.resize(updates);
  const reference::QuadratureRule rule = reference::choose_rule(ref.trajectory->spectrum(), n / ref.rate);
  const reference::Trajectory& tr = *ref.trajectory;
#pragma omp parallel for schedule(static)
  for (long u = 0; u < updates; ++u) {
    // The very epochs the increments were integrated between (reference::epoch, rounded to double once).
    const reference::Real a = ref.t[u * n], e = ref.t[(u + 1) * n];
    const reference::BodyInterval bi = reference::body_interval(tr, a, e, rule);
    b.phi[u] = to_double(bi.phi);
    b.dvel_b0[u] = to_double(bi.dvel_b0);
  }
  return ref.body.emplace(n, std::move(b)).first->second;
}

}  // namespace strapbench::validate
