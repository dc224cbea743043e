#include "strapbench/reference/generator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "strapbench/convert/attitude.hpp"
#include "strapbench/io/error.hpp"

namespace strapbench::reference {

namespace {
constexpr Real kRadToDeg = 180.0L / kPi;

Vec3<double> to_double(const Vec3<Real>& v) {
  return {static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z)};
}
std::string num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}
}  // namespace

long sample_count(double rate, double duration) {
  if (!(rate >= kMinRate && rate <= kMaxRate))
    throw io::InputError("--rate: " + num(rate) + " Hz outside [" + num(kMinRate) + ", " + num(kMaxRate) +
                         "] Hz");
  if (!(duration > 0 && duration <= kMaxDuration))
    throw io::InputError("--duration: " + num(duration) + " s outside (0, " + num(kMaxDuration) + "] s");
  // A duration meant as a whole number of samples survives its own rounding (600 s at 1 kHz: 600000).
  const double n = std::floor(duration * rate * (1.0 + 1e-12));
  if (n < 1)
    throw io::InputError("--duration: " + num(duration) + " s is shorter than one sample at " + num(rate) +
                         " Hz");
  if (n > static_cast<double>(kMaxSamples))
    throw io::InputError("--duration: " + num(n) + " samples; at most " +
                         num(static_cast<double>(kMaxSamples)) + " per run (split longer runs)");
  return static_cast<long>(n);
}

double epoch(double t0, double rate, long k) {
  return static_cast<double>(Real(t0) + Real(k) / Real(rate));
}

io::NavRecord nav_record(const Kinematics& k) {
  const Euler<Real> e = euler_from_quat(k.q_bn);
  auto deg = [](Real rad) { return static_cast<double>(rad * kRadToDeg); };
  return {static_cast<double>(k.t),
          deg(k.lat),
          deg(k.lon),
          static_cast<double>(k.h),
          static_cast<double>(k.v_n.x),
          static_cast<double>(k.v_n.y),
          static_cast<double>(k.v_n.z),
          deg(e.roll),
          deg(e.pitch),
          deg(e.yaw)};
}

EcefRecord ecef_record(const Kinematics& k) {
  // + 0.0 turns −0 into +0 (IEEE round to nearest): on the axis x and y are written as 0, not -0.
  auto d = [](Real x) { return static_cast<double>(x) + 0.0; };
  return {d(k.t),
          {d(k.r_e.x), d(k.r_e.y), d(k.r_e.z)},
          {d(k.v_e.x), d(k.v_e.y), d(k.v_e.z)},
          d(k.q_be.w),
          d(k.q_be.x),
          d(k.q_be.y),
          d(k.q_be.z)};
}

ReferenceData generate(const Trajectory& tr, const GenerateOptions& opt) {
  const long n = sample_count(opt.rate, opt.duration);
  ReferenceData d;
  d.rule = choose_rule(tr.spectrum(), 1.0 / opt.rate);
  d.rule.nodes = std::min(64, d.rule.nodes * opt.node_factor);
  d.rule.subintervals *= opt.subinterval_factor;
  d.imu.resize(n);
  d.truth.resize(n + 1);
  d.truth_ecef.resize(n + 1);
  const Kinematics k0 = tr.at(opt.t0);
  d.truth[0] = nav_record(k0);
  d.truth_ecef[0] = ecef_record(k0);
  const QuadratureRule rule = d.rule;
#pragma omp parallel for schedule(static)
  for (long k = 1; k <= n; ++k) {
    const double t_a = epoch(opt.t0, opt.rate, k - 1), t_b = epoch(opt.t0, opt.rate, k);
    const Increments inc = integrate(tr, t_a, t_b, rule);
    d.imu[k - 1] = {t_b, to_double(inc.dtheta), to_double(inc.dvel)};
    const Kinematics kb = tr.at(t_b);
    d.truth[k] = nav_record(kb);
    d.truth_ecef[k] = ecef_record(kb);
  }
  return d;
}

}  // namespace strapbench::reference
