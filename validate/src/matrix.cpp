#include "strapbench/validate/matrix.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>

#include "strapbench/io/error.hpp"
#include "strapbench/validate/kernel_table.hpp"
#include "strapbench/validate/reference_set.hpp"

namespace strapbench::validate {

namespace {

// The motion cases of each preset. Coning: the README's default (1°, 2 Hz) and three (α, Ω) pairs chosen
// so that each N-sample closed form holds somewhere in the sweep (theory.hpp: α ≤ 0.02 for N ≤ 2,
// 3e-3 for N = 3, 3e-4 for N = 4, with ΩT up to 0.4, 0.8, 1.3). The flight case starts at 90 s, so that its
// first 360° roll (peak 360°/s at 100 s) is inside it.
std::vector<MotionCase> cases(double scale, bool full) {
  // Whole seconds: a whole number of periods of every motion's oscillation (2, 5, 10, 20 Hz, …), so that the
  // oscillating part of a per-update error sums to zero and only its rectified part (the drift) remains.
  auto d = [&](double s) { return std::max(1.0, std::round(s * scale)); };
  std::vector<MotionCase> c = {
      {"coning-1deg-2Hz", "coning", "alpha=1deg,omega=2Hz", "classical coning, 1 deg half-angle at 2 Hz",
       d(10), 0, true, true, false},
      {"coning-0.02rad-2Hz", "coning", "alpha=0.02rad,omega=2Hz", "classical coning, 0.02 rad at 2 Hz", d(10),
       0, true, true, false},
      {"coning-3e-3rad-10Hz", "coning", "alpha=3e-3rad,omega=10Hz", "classical coning, 3e-3 rad at 10 Hz",
       d(5), 0, true, true, false},
      {"coning-3e-4rad-20Hz", "coning", "alpha=3e-4rad,omega=20Hz", "classical coning, 3e-4 rad at 20 Hz",
       d(5), 0, true, true, false},
      {"sculling", "sculling", "", "classical sculling, 1 deg roll and 1 m/s2 at 5 Hz", d(10), 0, true, false,
       true},
      {"spin-cone", "spin-cone", "", "2 deg coning at 1 Hz under a 10 Hz spin", d(5), 0, true, false, false},
      {"high-dynamics", "high-dynamics", "", "3000 deg/s spin, 20 g corkscrew at 300 m/s", d(5), 0, true,
       false, false},
      {"stationary", "stationary", "", "at rest at 45 deg latitude", d(60), 0, false, false, false},
      {"cruise", "cruise", "", "straight and level, 250 m/s at 10 km", d(60), 0, false, false, false},
      {"drive", "drive", "", "land vehicle, stop-and-go ring road with 1.5 m/s2 vibration at 12 Hz", d(30), 0,
       false, false, false},
      {"flight", "flight", "", "aircraft S-turns with a 360 deg/s roll (90 s onwards)", d(40), 90, false,
       false, false},
  };
  if (full) {
    c.push_back({"coning-5deg-1Hz", "coning", "alpha=5deg,omega=1Hz", "classical coning, 5 deg at 1 Hz",
                 d(10), 0, true, true, false});
    c.push_back({"drive-rough", "drive", "vib_accel=6m/s2,vib_freq=30Hz,vib_angle=0.5deg",
                 "drive with 6 m/s2, 0.5 deg vibration at 30 Hz", d(30), 0, true, false, false});
  }
  return c;
}

}  // namespace

MatrixSpec matrix_spec(const std::string& preset) {
  MatrixSpec s;
  s.preset = preset;
  if (preset == "quick") {
    s.cases = cases(0.25, false);
    s.rates = {100, 200, 400, 800};
    s.nav_rates = {100, 200};
  } else if (preset == "default") {
    s.cases = cases(1.0, false);
    s.rates = {100, 200, 400, 800, 1600, 3200};
    s.nav_rates = {100, 200, 400, 800};
  } else if (preset == "full") {
    s.cases = cases(2.0, true);
    s.rates = {100, 200, 400, 800, 1600, 3200, 6400, 12800};
    s.nav_rates = {100, 200, 400, 800, 1600};
  } else {
    throw io::InputError("matrix preset '" + preset + "': must be quick, default or full");
  }
  return s;
}

namespace {

std::vector<int> selected_kernels(const MatrixSpec& spec) {
  const auto& table = kernel_table();
  std::vector<int> out;
  for (std::size_t k = 0; k < table.size(); ++k) {
    const bool wanted =
        spec.kernels.empty() || std::find(spec.kernels.begin(), spec.kernels.end(),
                                          std::string(table[k].info->name)) != spec.kernels.end();
    if (wanted)
      out.push_back(int(k));
  }
  if (out.empty())
    throw io::InputError("--kernels: no catalogue kernel selected");
  return out;
}

/// One run of a case: a kernel at an IMU rate.
struct Task {
  int kernel;
  double imu_rate;
};

/// A case's runs: every kernel at the equal IMU rates and at N × the equal update rates, by kernel and rate.
std::vector<Task> case_tasks(const MatrixSpec& spec, const std::vector<int>& kernels) {
  std::vector<Task> tasks;
  for (int k : kernels) {
    const int n = kernel_table()[k].info->samples;
    std::set<double> r(spec.rates.begin(), spec.rates.end());
    for (double nr : spec.nav_rates)
      r.insert(n * nr);
    for (double x : r)
      tasks.push_back({k, x});
  }
  std::sort(tasks.begin(), tasks.end(), [](const Task& a, const Task& b) {
    return a.kernel != b.kernel ? a.kernel < b.kernel : a.imu_rate < b.imu_rate;
  });
  return tasks;
}

/// Generates case `mc`'s references (and the body-frame sums its kernels need) before the parallel runs;
/// the reference of each task.
std::vector<Reference*> case_references(const MotionCase& mc, const std::vector<Task>& tasks,
                                        const std::set<double>& rates, ReferenceSet& refs) {
  std::vector<Reference*> by_task(tasks.size());
  for (double r : rates) {
    Reference& ref = refs.get(mc.motion, mc.params, r, mc.duration, mc.t0);
    if (mc.algorithm) {
      std::set<int> ns;
      for (const Task& t : tasks)
        if (t.imu_rate == r)
          ns.insert(kernel_table()[t.kernel].info->samples);
      for (int n : ns)
        ReferenceSet::body(ref, n);  // computed here, read-only in the parallel runs below
    }
    for (std::size_t i = 0; i < tasks.size(); ++i)
      if (tasks[i].imu_rate == r)
        by_task[i] = &ref;
  }
  return by_task;
}

bool in_list(const std::vector<double>& v, double x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

RunResult run_task(const MatrixSpec& spec, int c, const Task& t, Reference& ref) {
  const KernelEntry& e = kernel_table()[t.kernel];
  const MotionCase& mc = spec.cases[c];
  RunResult r;
  r.kernel = t.kernel;
  r.case_index = c;
  r.imu_rate = t.imu_rate;
  r.nav_rate = t.imu_rate / e.info->samples;
  r.imu_view = in_list(spec.rates, r.imu_rate);
  r.nav_view = in_list(spec.nav_rates, r.nav_rate);
  r.nav = e.nav(ref, t.imu_rate == spec.series_rate ? spec.series_points : 0);
  if (mc.algorithm && e.algorithm) {
    r.has_algorithm = true;
    r.algorithm = e.algorithm(ref);
  }
  r.flops_per_second = e.has_census ? double(e.census.flops) * r.nav_rate : 0.0;
  return r;
}

/// Runs case `c`'s tasks in parallel and appends them to `out` in task order.
void run_case(const MatrixSpec& spec, std::size_t c, const std::vector<Task>& tasks, const Progress& progress,
              MatrixResults& out, ReferenceSet& refs) {
  const MotionCase& mc = spec.cases[c];
  std::set<double> rates;
  for (const Task& t : tasks)
    rates.insert(t.imu_rate);
  if (progress)
    progress("[" + std::to_string(c + 1) + "/" + std::to_string(spec.cases.size()) + "] " + mc.id + ": " +
             std::to_string(rates.size()) + " references, " + std::to_string(tasks.size()) + " runs");
  const std::vector<Reference*> by_task = case_references(mc, tasks, rates, refs);
  std::vector<RunResult> runs(tasks.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (long i = 0; i < long(tasks.size()); ++i)
    runs[i] = run_task(spec, int(c), tasks[i], *by_task[i]);
  for (RunResult& r : runs)
    out.runs.push_back(std::move(r));
  refs.clear();
}

}  // namespace

MatrixResults run_matrix(const MatrixSpec& spec, const Progress& progress) {
  using Clock = std::chrono::steady_clock;
  const auto t_start = Clock::now();
  MatrixResults out;
  out.spec = spec;
  out.kernels = selected_kernels(spec);
  // Per case: the (kernel, IMU rate) runs, and the work (samples) for the time-left estimate.
  std::vector<std::vector<Task>> tasks(spec.cases.size());
  std::vector<double> work(spec.cases.size(), 0.0);
  for (std::size_t c = 0; c < spec.cases.size(); ++c) {
    tasks[c] = case_tasks(spec, out.kernels);
    for (const Task& t : tasks[c])
      work[c] += t.imu_rate * spec.cases[c].duration;
  }
  double work_total = 0, work_done = 0;
  for (double w : work)
    work_total += w;
  ReferenceSet refs;
  for (std::size_t c = 0; c < spec.cases.size(); ++c) {
    run_case(spec, c, tasks[c], progress, out, refs);
    work_done += work[c];
    if (progress) {
      const double elapsed = std::chrono::duration<double>(Clock::now() - t_start).count();
      char line[160];
      std::snprintf(line, sizeof line, "      done in %.1f s total; about %.0f s left", elapsed,
                    elapsed * (work_total - work_done) / std::max(1.0, work_done));
      progress(line);
    }
  }
  out.reference_seconds = refs.generation_seconds();
  out.total_seconds = std::chrono::duration<double>(Clock::now() - t_start).count();
  return out;
}

}  // namespace strapbench::validate
