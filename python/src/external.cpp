// Python functions as kernels of the report and the accuracy gate (external.hpp).
#include "external.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "arrays.hpp"
#include "strapbench/gates/run.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/validate/callable_kernel.hpp"
#include "strapbench/validate/report_job.hpp"

#ifndef STRAPBENCH_BUILD_TYPE
#define STRAPBENCH_BUILD_TYPE "unknown"
#endif
#ifndef STRAPBENCH_PLOT_SCRIPT
#define STRAPBENCH_PLOT_SCRIPT ""
#endif

namespace strapbench::python {

namespace {

/// The first line of `s`, at most 300 characters: an exception's type and message, not its traceback.
std::string first_line(const std::string& s) {
  std::string line = s.substr(0, s.find('\n'));
  return line.size() > 300 ? line.substr(0, 300) + "..." : line;
}

std::string shortest(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

/// What the function returned, as navigation records: a (M, 10) array of numbers (converted to float64).
/// A row that is not a navigation record (not finite, a latitude past ±90°) ends the records there: the
/// epochs before it are scored, the run fails at the first one it stands for.
validate::CallableRun records_of(const py::object& r) {
  validate::CallableRun out;
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(r);
  if (!a || a.ndim() != 2 || a.shape(1) != 10) {
    PyErr_Clear();  // ensure() leaves the conversion's error set
    out.problem = "returned " + describe(r) +
                  ", expected an array of shape (M, 10) [time, lat, lon, h, vN, vE, vD, roll, pitch, yaw]";
    return out;
  }
  out.records.reserve(std::size_t(a.shape(0)));
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    io::NavRecord rec;
    std::memcpy(&rec, a.data(i, 0), sizeof rec);
    bool finite = true;
    for (py::ssize_t j = 0; j < 10; ++j)
      finite = finite && std::isfinite(a.at(i, j));
    if (!finite || std::abs(rec.lat_deg) > 90.0) {
      out.unread = "its row " + std::to_string(i) + " (t = " + shortest(rec.t) +
                   " s): " + (finite ? "a latitude past ±90°" : "not finite");
      break;
    }
    out.records.push_back(rec);
  }
  return out;
}

/// fn(imu, init) from any thread: the GIL taken for the call. `fn` is weak: the ExternalKernels that owns
/// it drops it (with the GIL) when its call ends, before the kernel table's copies of this function go.
validate::CallableFn wrap(std::weak_ptr<py::object> weak) {
  return [weak](std::span<const io::ImuRecord> imu, const io::NavRecord& init) {
    py::gil_scoped_acquire hold;
    validate::CallableRun out;
    const std::shared_ptr<py::object> fn = weak.lock();
    if (!fn) {
      out.problem = "the function is no longer loaded";
      return out;
    }
    try {
      py::array_t<double> imu_a({imu.size(), std::size_t(7)});
      std::memcpy(imu_a.mutable_data(), imu.data(), imu.size_bytes());
      py::array_t<double> init_a(10);
      std::memcpy(init_a.mutable_data(), &init, sizeof init);
      out = records_of((*fn)(imu_a, init_a));
    } catch (py::error_already_set& e) {
      out.problem = "raised " + first_line(e.what());
    }
    return out;
  };
}

void progress(const std::string& prefix, const std::string& line) {
  std::fprintf(stderr, "%s%s\n", prefix.c_str(), line.c_str());
  std::fflush(stderr);
}

}  // namespace

ExternalKernels::ExternalKernels(const py::handle& external, const py::handle& samples) {
  if (external.is_none())
    return;
  if (!py::isinstance<py::dict>(external))
    throw io::InputError("external: expected a dict {name: function}, got " + describe(external));
  const auto per = samples.is_none() ? py::dict() : py::reinterpret_borrow<py::dict>(samples);
  if (!samples.is_none() && !py::isinstance<py::dict>(samples))
    throw io::InputError("samples: expected a dict {name: IMU samples per update}, got " + describe(samples));
  for (const auto& [key, value] : per)
    if (!py::isinstance<py::str>(key) || !external.contains(key))
      throw io::InputError("samples: '" + std::string(py::str(key)) + "' is not a name of external");
  try {
    for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(external)) {
      if (!py::isinstance<py::str>(key))
        throw io::InputError("external: the name " + std::string(py::repr(key)) + " is not a string");
      const std::string name = py::str(key);
      if (!PyCallable_Check(value.ptr()))
        throw io::InputError("external['" + name + "']: not callable (" + describe(value) + ")");
      int n = 1;
      if (per.contains(key)) {
        if (!py::isinstance<py::int_>(per[key]))
          throw io::InputError("samples['" + name + "']: expected a whole number, got " + describe(per[key]));
        n = per[key].cast<int>();
      }
      auto fn = std::make_shared<py::object>(py::reinterpret_borrow<py::object>(value));
      const std::string origin =
          py::str(py::getattr(value, "__module__", py::str("?"))).cast<std::string>() + "." +
          py::str(py::getattr(value, "__qualname__", py::repr(value))).cast<std::string>();
      validate::add_callable_kernel({.name = name,
                                     .origin = origin,
                                     .samples = n,
                                     .kind = validate::KernelKind::python,
                                     .fn = wrap(fn)});
      names_.push_back(name);
      functions_.push_back(std::move(fn));
      text_ += (text_.empty() ? "{'" : ", '") + name + "': " + origin;
    }
  } catch (...) {
    drop();
    throw;
  }
  if (!text_.empty())
    text_ += "}";
}

ExternalKernels::~ExternalKernels() {
  drop();
}

void ExternalKernels::drop() {
  for (const std::string& name : names_)
    validate::remove_kernel(name);
  names_.clear();
  functions_.clear();  // with the GIL: the module's functions hold it when they end
}

std::string report(const std::string& out, const std::string& preset, const std::vector<std::string>& kernels,
                   const py::handle& external, const py::handle& samples, bool plots,
                   const std::string& bench_json) {
  if (preset != "quick" && preset != "default" && preset != "full")
    throw io::InputError("preset: 'quick', 'default' or 'full', not '" + preset + "'");
  const ExternalKernels loaded(external, samples);
  validate::ReportJob job;
  job.out = out;
  job.preset = preset;
  job.kernels = kernels;
  if (!kernels.empty())  // the functions run beside the kernels asked for
    job.kernels.insert(job.kernels.end(), loaded.names().begin(), loaded.names().end());
  job.plots = plots;
  job.bench_json = bench_json;
  job.command = "strapbench.report(" + std::string(py::repr(py::str(out))) + ", preset='" + preset + "'" +
                (kernels.empty() ? "" : ", kernels=" + std::string(py::repr(py::cast(kernels)))) +
                (loaded.any() ? ", external=" + loaded.text() : "") + ")";
  job.build = std::string("g++ ") + __VERSION__ + ", " + STRAPBENCH_BUILD_TYPE;
  job.plot_script = STRAPBENCH_PLOT_SCRIPT;
  job.python3 = "/usr/bin/python3";
  job.kernels_flag = "kernels";
  job.out_flag = "out";
  py::gil_scoped_release free;
  return validate::run_report_job(job, [](const std::string& line) { progress("report: ", line); });
}

int gate_accuracy(const std::optional<std::string>& baseline, const std::vector<std::string>& kernels,
                  const py::handle& external, const py::handle& samples, bool update,
                  const std::string& json) {
  const ExternalKernels loaded(external, samples);
  // The loaded kernels go against their own baseline: the committed one holds the catalogue's rows.
  if (loaded.any() && !baseline)
    throw io::InputError("external: give your kernels' own baseline (baseline=FILE; update=True writes it)");
  gates::AccuracyJob job;
  job.baseline = baseline.value_or("ci/baselines/accuracy.json");
  job.update = update;
  job.json = json;
  job.kernels = kernels;
  job.loaded_only = loaded.any();
  job.made_by = std::string("strapbench.gate_accuracy(update=True) (") + STRAPBENCH_BUILD_TYPE + ", GCC " +
                __VERSION__ + ")";
  job.kernels_flag = "kernels";
  py::gil_scoped_release free;
  return gates::run_accuracy_gate(job, [](const std::string& line) { progress("", line); });
}

}  // namespace strapbench::python
