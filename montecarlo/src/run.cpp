#include "strapbench/montecarlo/run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "strapbench/errorstate/model.hpp"
#include "strapbench/errorstate/nav_error.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/json.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/kernels/catalogue.hpp"
#include "strapbench/montecarlo/driver.hpp"
#include "strapbench/parallel/world.hpp"
#include "strapbench/reference/catalogue.hpp"
#include "strapbench/reference/generator.hpp"

#ifndef STRAPBENCH_VERSION
#define STRAPBENCH_VERSION "unknown"
#endif

namespace strapbench::montecarlo {

namespace {

double normal_quantile(double p) {  // bisection on the exact CDF ½ erfc(−z/√2)
  double lo = -40.0, hi = 40.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

std::size_t samples_per_output(const Options& opt, int kernel_samples) {
  const long per = std::lround(opt.every * opt.rate);
  return std::size_t(std::max<long>(kernel_samples, per / kernel_samples * kernel_samples));
}

// Errors of this rank's vehicles at one epoch, and their statistics over every rank's: partial sums per
// block of `block` vehicles (in vehicle order inside a block), gathered on rank 0 in block order and
// summed there in block order. The same bits for any number of ranks and threads. Mean and non-finite
// count on every rank (the covariance needs the mean), the covariance on rank 0.
template <class B>
void statistics(const B& b, std::size_t n_total, std::size_t block, const NavState<double>& truth,
                int threads, std::array<double, 9>& mean, std::array<double, 81>& cov,
                std::uint64_t& nonfinite) {
  const std::size_t n = b.size();
  std::vector<errorstate::NavError> err(n);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long i = 0; i < long(n); ++i) {
    const NavState<double> s = b.state(std::size_t(i));
    err[std::size_t(i)] = errorstate::nav_error(s.q_bn, s.v_n, s.lat, s.lon, s.h, truth.q_bn, truth.v_n,
                                                truth.lat, truth.lon, truth.h);
  }
  const std::size_t chunks = (n + block - 1) / block;
  constexpr std::size_t kMean = 10;  // per block: 9 sums and the count of non-finite vehicles
  std::vector<double> part_mean(chunks * kMean);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long c = 0; c < long(chunks); ++c) {
    std::array<double, kMean> m{};
    for (std::size_t i = std::size_t(c) * block; i < std::min(n, std::size_t(c + 1) * block); ++i) {
      bool finite = true;
      for (int j = 0; j < 9; ++j) {
        m[j] += err[i][j];
        finite = finite && std::isfinite(err[i][j]);
      }
      m[9] += finite ? 0.0 : 1.0;
    }
    std::copy(m.begin(), m.end(), part_mean.begin() + std::ptrdiff_t(std::size_t(c) * kMean));
  }
  // Block sums to rank 0, summed there in block order; the mean (and count) back to every rank.
  const std::vector<double> all_mean = parallel::gather(part_mean, false);
  std::array<double, kMean> total{};
  for (std::size_t c = 0; c < all_mean.size(); c += kMean)
    for (std::size_t j = 0; j < kMean; ++j)
      total[j] += all_mean[c + j];
  for (std::size_t j = 0; j < 9; ++j)
    total[j] /= double(n_total);
  parallel::broadcast(total);
  std::copy(total.begin(), total.begin() + 9, mean.begin());
  nonfinite = std::uint64_t(total[9]);
  std::vector<double> part_cov(chunks * 81);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long c = 0; c < long(chunks); ++c) {
    std::array<double, 81> q{};
    for (std::size_t i = std::size_t(c) * block; i < std::min(n, std::size_t(c + 1) * block); ++i) {
      double d[9];
      for (int j = 0; j < 9; ++j)
        d[j] = err[i][j] - mean[j];
      for (int r = 0; r < 9; ++r)
        for (int k = 0; k < 9; ++k)
          q[9 * r + k] += d[r] * d[k];
    }
    std::copy(q.begin(), q.end(), part_cov.begin() + std::ptrdiff_t(std::size_t(c) * 81));
  }
  const std::vector<double> all_cov = parallel::gather(part_cov, false);
  cov.fill(0.0);
  for (std::size_t c = 0; c < all_cov.size(); c += 81)
    for (int j = 0; j < 81; ++j)
      cov[j] += all_cov[c + std::size_t(j)];
  for (double& q : cov)
    q /= double(n_total - 1);
}

template <class K>
Result run_kernel(const Options& opt) {
  using clock = std::chrono::steady_clock;
  const auto t_start = clock::now();
  reference::ParamValues resolved;
  const auto traj = reference::make_motion(opt.motion, opt.params, &resolved);
  reference::GenerateOptions gen;
  gen.rate = opt.rate;
  gen.duration = opt.duration;
  if (opt.progress && parallel::root())
    std::fprintf(stderr, "strapbench montecarlo: reference %s, %g s at %g Hz ...\n", opt.motion.c_str(),
                 opt.duration, opt.rate);
  const reference::ReferenceData data = reference::generate(*traj, gen);
  std::vector<NavState<double>> truth;
  truth.reserve(data.truth.size());
  for (const auto& rec : data.truth)
    truth.push_back(io::to_state(rec));
  std::vector<Increment<double>> exact = io::to_increments(data.imu, gen.t0);
  const double dt = 1.0 / opt.rate;

  const std::size_t block = samples_per_output(opt, K::kSamples);
  const std::size_t outputs = exact.size() / block;
  const bool root = parallel::root();
  const parallel::Range mine = parallel::owned(opt.n, opt.vehicle_block, parallel::rank(), parallel::size());
  MonteCarloBatch<K> mc(mine.size(), truth[0], opt.grade.spec, dt, opt.seed, opt.threads, mine.first);
  std::optional<errorstate::Propagator> prop;  // the model's P: rank 0's alone
  if (root)
    prop.emplace(mc.coefficients().si, false);

  Result r;
  r.ranks = parallel::size();
  r.samples = outputs * block;
  r.epochs = r.samples / std::size_t(K::kSamples);
  const auto record = [&](std::size_t k) {  // after k samples
    r.t.push_back(data.truth[k].t);
    std::array<double, 9> mean;
    std::array<double, 81> cov;
    std::uint64_t nonfinite = 0;
    statistics(mc, opt.n, opt.vehicle_block, truth[k], opt.threads, mean, cov, nonfinite);
    r.mean.push_back(mean);
    r.cov_mc.push_back(cov);
    r.nonfinite.push_back(nonfinite);
    std::array<double, 9> s{}, sp{};
    for (int j = 0; prop && j < 9; ++j) {
      s[j] = std::sqrt(cov[10 * std::size_t(j)]);
      sp[j] = std::sqrt(std::max(0.0, prop->P()(j, j)));
    }
    r.sigma_mc.push_back(s);
    r.sigma_p.push_back(sp);
  };
  record(0);
  constexpr std::size_t kPInterval = 10;  // samples per covariance step (0.1 s at 100 Hz)
  std::size_t last_progress = 0;
  for (std::size_t o = 0; o < outputs; ++o) {
    const std::size_t k0 = o * block;
    const auto e0 = clock::now();
    mc.advance(std::span<const Increment<double>>(exact.data() + k0, block), std::uint32_t(k0));
    r.engine_seconds += std::chrono::duration<double>(clock::now() - e0).count();
    for (std::size_t a = k0; prop && a < k0 + block; a += kPInterval) {
      const std::size_t b = std::min(k0 + block, a + kPInterval);
      for (std::size_t k = a; k < b; ++k)
        prop->add_sample(0.5 * (dcm_from_quat(truth[k].q_bn) + dcm_from_quat(truth[k + 1].q_bn)),
                         exact[k].dtheta, exact[k].dvel, exact[k].dt);
      const NavState<double>& m0 = truth[a + (b - a) / 2];
      const NavState<double>& m1 = truth[a + (b - a + 1) / 2];
      prop->step(
          {0.5 * (m0.lat + m1.lat), 0.5 * (m0.h + m1.h), 0.5 * (m0.v_n + m1.v_n), dcm_from_quat(m0.q_bn)});
    }
    record(k0 + block);
    if (root && opt.progress && (10 * (o + 1) / outputs > last_progress || o + 1 == outputs)) {
      last_progress = 10 * (o + 1) / outputs;
      std::fprintf(
          stderr,
          "strapbench montecarlo: %5.1f%%  t = %g s, %zu vehicles, %.3g vehicle-steps/s in the loop\n",
          100.0 * double(o + 1) / double(outputs), r.t.back(), opt.n,
          double(opt.n) * double((o + 1) * block) / double(K::kSamples) / r.engine_seconds);
    }
  }
  r.engine_seconds = parallel::max(r.engine_seconds);  // the slowest rank's
  if (!root)
    return r;
  // The agreement test.
  const double k = double(opt.n - 1);
  r.checks = 7 * (r.t.size() - 1);
  r.per_check_level = 1.0 - 0.01 / double(r.checks);
  const double tail = 0.5 * (1.0 - r.per_check_level);
  r.ratio_lo = std::sqrt(chi2_quantile(tail, k) / k);
  r.ratio_hi = std::sqrt(chi2_quantile(1.0 - tail, k) / k);
  for (std::size_t i = 1; i < r.t.size(); ++i)
    for (int c : kChecked) {
      const double q = r.sigma_mc[i][c] / r.sigma_p[i][c];
      if (!(q >= r.ratio_lo && q <= r.ratio_hi)) {
        ++r.outside;
        if (r.first_outside_t < 0.0)
          r.first_outside_t = r.t[i], r.first_outside_component = kComponents[c];
      }
    }
  r.total_seconds = std::chrono::duration<double>(clock::now() - t_start).count();
  return r;
}

}  // namespace

double chi2_quantile(double p, double k) {
  const double z = normal_quantile(p), h = 2.0 / (9.0 * k);
  const double c = 1.0 - h + z * std::sqrt(h);
  return k * c * c * c;
}

void check(const Options& opt) {
  if (!reference::find_motion(opt.motion))
    reference::make_motion(opt.motion, opt.params, nullptr);  // throws with the list of motions
  reference::ParamValues p;
  reference::make_motion(opt.motion, opt.params, &p);  // unknown parameter or unit
  if (!find_kernel_info(opt.kernel))
    throw io::InputError("--kernel: unknown kernel '" + opt.kernel + "' (see `strapbench kernels`)");
  if (!(opt.rate >= 1.0 && opt.rate <= 1e5))
    throw io::InputError("--rate: 1 to 1e5 Hz");
  if (!(opt.duration > 0.0 && opt.duration * opt.rate < 4e9))
    throw io::InputError("--duration: must be > 0 (and below 2^32 samples)");
  reference::sample_count(opt.rate, opt.duration);
  if (opt.n < 2 || opt.n > 100000000)
    throw io::InputError("--n: 2 to 1e8 vehicles");
  if (!(opt.every > 0.0) || opt.every > opt.duration)
    throw io::InputError("--every: must be > 0 and at most the duration");
  if (opt.threads < 1)
    throw io::InputError("--threads: at least 1");
  if (opt.vehicle_block < 8 || opt.vehicle_block % 8 != 0 || opt.vehicle_block > 100000000)
    throw io::InputError("--vehicle-block: a multiple of 8, 8 to 1e8 (" + std::to_string(opt.vehicle_block) +
                         ")");
}

Result run(const Options& opt) {
  check(opt);
  Result r;
  with_kernel(opt.kernel, [&]<class K>() { r = run_kernel<K>(opt); });
  return r;
}

io::Json result_json(const Options& opt, const Result& r) {
  using io::Json;
  Json j = {{"tool", "strapbench " STRAPBENCH_VERSION " montecarlo"},
            {"motion", opt.motion},
            {"motion_params", opt.params},
            {"rate_hz", opt.rate},
            {"duration_s", opt.duration},
            {"kernel", opt.kernel},
            {"vehicles", opt.n},
            {"seed", opt.seed},
            {"threads", opt.threads},
            {"ranks", r.ranks},
            {"vehicle_block", opt.vehicle_block},
            {"grade", sensors::imu_grade_json(opt.grade)},
            {"model", "errorstate/model.hpp: 42 states, Phi second order over 10-sample intervals"},
            {"components", kComponents},
            {"units", {"m", "m", "m", "m/s", "m/s", "m/s", "rad", "rad", "rad"}}};
  j["test"] = {{"checked", {"dr_N", "dr_E", "dv_N", "dv_E", "phi_N", "phi_E", "phi_D"}},
               {"family_level", 0.99},
               {"per_check_level", r.per_check_level},
               {"ratio_lo", r.ratio_lo},
               {"ratio_hi", r.ratio_hi},
               {"checks", r.checks},
               {"outside", r.outside},
               {"first_outside_t", r.first_outside_t},
               {"first_outside_component", r.first_outside_component}};
  j["engine_seconds"] = r.engine_seconds;
  j["total_seconds"] = r.total_seconds;
  j["vehicle_steps_per_s"] = double(opt.n) * double(r.epochs) / r.engine_seconds;
  Json epochs = Json::array();
  for (std::size_t i = 0; i < r.t.size(); ++i)
    epochs.push_back({{"t", r.t[i]},
                      {"nonfinite", r.nonfinite[i]},
                      {"mean", r.mean[i]},
                      {"sigma_mc", r.sigma_mc[i]},
                      {"sigma_p", r.sigma_p[i]},
                      {"cov_mc", r.cov_mc[i]}});
  j["epochs"] = std::move(epochs);
  return j;
}

std::string statistics_text(const Result& r) {
  std::string s =
      "# t nonfinite mean[9] cov[81] (row-major); components dr_N dr_E dr_D dv_N dv_E dv_D phi_N phi_E "
      "phi_D [m, m/s, rad]\n";
  char buf[32];
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.17g %llu", r.t[i], (unsigned long long)r.nonfinite[i]);
    s += buf;
    for (double x : r.mean[i])
      std::snprintf(buf, sizeof buf, " %.17g", x), s += buf;
    for (double x : r.cov_mc[i])
      std::snprintf(buf, sizeof buf, " %.17g", x), s += buf;
    s += "\n";
  }
  return s;
}

std::string summary_text(const Options& opt, const Result& r) {
  std::string s;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "strapbench montecarlo: %s, %g s at %g Hz, kernel %s, grade %s, %zu vehicles, seed %llu\n"
                "engine loop %.2f s (%.3g vehicle-steps/s, %d rank(s) x %d thread(s)); total %.2f s\n\n",
                opt.motion.c_str(), opt.duration, opt.rate, opt.kernel.c_str(), opt.grade.name.c_str(), opt.n,
                (unsigned long long)opt.seed, r.engine_seconds,
                double(opt.n) * double(r.epochs) / r.engine_seconds, r.ranks, opt.threads, r.total_seconds);
  s += buf;
  s += "   t [s]   component      mean       sigma_MC     sqrt(P)    ratio\n";
  const std::size_t step = std::max<std::size_t>(1, (r.t.size() - 1) / 10);
  for (std::size_t i = step; i < r.t.size(); i += step)
    for (int c = 0; c < 9; ++c) {
      std::snprintf(buf, sizeof buf, "%8.1f   %-8s  %11.4g  %11.4g  %11.4g  %7.4f\n", r.t[i], kComponents[c],
                    r.mean[i][c], r.sigma_mc[i][c], r.sigma_p[i][c], r.sigma_mc[i][c] / r.sigma_p[i][c]);
      s += buf;
    }
  std::snprintf(
      buf, sizeof buf,
      "\nTest: sigma_MC/sqrt(P) of dr_N, dr_E, dv_N, dv_E, phi_N, phi_E, phi_D at every output time\n"
      "inside [%.4f, %.4f], the two-sided %.6f interval of sqrt(chi2_{N-1}/(N-1)) (family-wise 99%%,\n"
      "Bonferroni over %zu checks): %zu outside",
      r.ratio_lo, r.ratio_hi, r.per_check_level, r.checks, r.outside);
  s += buf;
  if (r.outside) {
    std::snprintf(buf, sizeof buf,
                  ", the first at t = %g s (%s): the linear model and the Monte Carlo part there.\n",
                  r.first_outside_t, r.first_outside_component.c_str());
    s += buf;
  } else {
    s += ": agreement over the whole run.\n";
  }
  return s;
}

}  // namespace strapbench::montecarlo
