// Kernels that are one call over a reference (callable_kernel.hpp).
#include "strapbench/validate/callable_kernel.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>

#include "strapbench/io/error.hpp"
#include "strapbench/validate/record_score.hpp"

namespace strapbench::validate {

namespace {

struct Loaded {
  CallableSpec spec;
  std::string description;
  KernelInfo info;
};

/// The reference's samples as the IMU file holds them: the time tag of each sample's end.
std::vector<io::ImuRecord> imu_records(const Reference& ref) {
  std::vector<io::ImuRecord> r(ref.samples.size());
  for (std::size_t k = 0; k < r.size(); ++k)
    r[k] = {ref.t[k + 1], ref.samples[k].dtheta, ref.samples[k].dvel};
  return r;
}

struct TimedRun {
  NavMetrics nav;
  double seconds = 0;  ///< wall time of the call
  bool completed = false;
};

TimedRun run_once(const CallableSpec& spec, const Reference& ref, int series_points) {
  const std::vector<io::ImuRecord> imu = imu_records(ref);
  const auto t0 = std::chrono::steady_clock::now();
  CallableRun r;
  try {
    r = spec.fn(imu, ref.initial_record);
  } catch (const std::exception& e) {
    r.problem = e.what();
  }
  TimedRun out;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.completed = r.problem.empty();
  out.nav = out.completed ? score_records(r.records, ref, std::size_t(spec.samples), series_points, r.unread)
                          : failed_run(ref.t[0], r.problem);
  return out;
}

}  // namespace

void add_callable_kernel(CallableSpec spec) {
  if (spec.samples < 1 || spec.samples > 1024)
    throw io::InputError("kernel '" + spec.name + "': samples per update must be 1 to 1024, not " +
                         std::to_string(spec.samples));
  if (spec.name.empty())
    throw io::InputError("a kernel of " + spec.origin + ": empty name");
  static std::deque<Loaded> loaded;  // the kernels' metadata, at stable addresses (a few per process)
  Loaded& l = loaded.emplace_back(Loaded{std::move(spec), {}, {}});
  l.description =
      std::string(l.spec.kind == KernelKind::python ? "Python function: " : "function: ") + l.spec.origin;
  l.info = {.name = l.spec.name,
            .description = l.description,
            .source = l.spec.kind == KernelKind::python ? "the Python module" : "a callable",
            .coning_order = -1,  // not declared: no order row compares with it
            .sculling_order = -1,
            .samples = l.spec.samples,
            .max_phi = std::numeric_limits<double>::infinity(),
            .pole_distance_m = KernelInfo::kNedPoleDistance};
  const CallableSpec& s = l.spec;
  KernelEntry e{
      .info = &l.info,
      .kind = s.kind,
      .origin = s.origin,
      .rotation_exact = false,
      .nav = [&s](const Reference& ref, int series_points) { return run_once(s, ref, series_points).nav; },
      .nav_lanes = {},
      .algorithm = {},
      .census = {},
      .has_census = false,
      .time_scalar_ns =
          [&s](const Reference& ref, int repeats) {
            return best_ns_per_update(ref, std::size_t(s.samples), repeats, [&] {
              const TimedRun r = run_once(s, ref, 0);
              return r.completed ? r.seconds : std::numeric_limits<double>::quiet_NaN();
            });
          },
      .time_batch_ns = {},
      .run = {}};
  try {
    add_kernel(std::move(e));
  } catch (...) {
    loaded.pop_back();
    throw;
  }
}

}  // namespace strapbench::validate
