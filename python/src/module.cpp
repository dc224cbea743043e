// The `strapbench` Python module: kernels(), motions(), reference(), mechanize(), propagate() on numpy
// arrays in the CLI's file layouts, and report() and gate_accuracy() with Python functions beside the
// catalogue (external.hpp), with the CLI's checks and messages (strapbench.InputError, a
// ValueError; strapbench.NonFiniteError, an ArithmeticError). The GIL is released while a run computes.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "arrays.hpp"
#include "external.hpp"
#include "runs.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/record_checks.hpp"
#include "strapbench/kernels/catalogue.hpp"
#include "strapbench/reference/catalogue.hpp"
#include "strapbench/reference/generator.hpp"

namespace py = pybind11;
using namespace strapbench;
using python::check_records;
using python::records;

namespace {

/// The navigation became non-finite (what makes the CLI exit with code 1).
class NonFiniteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

constexpr const char* kImuShape = "(N, 7) [time, dtheta_xyz, dvel_xyz]";
constexpr const char* kInitShape = "(10,) or (M, 10) [time, lat, lon, h, vN, vE, vD, roll, pitch, yaw]";

/// `init` as one record: (10,), or the first row of (M, 10) (as --init-file takes a file's first line).
io::NavRecord one_init(const py::handle& init) {
  const auto shape = check_records(init, "init", 10, {1, 2}, kInitShape);
  if (shape[0] == 0)
    throw io::InputError("init: no initial state (shape (0, 10))");
  return records<io::NavRecord>(init)[0];
}

void warn(const std::string& message) {
  if (PyErr_WarnEx(PyExc_UserWarning, message.c_str(), 1) != 0)
    throw py::error_already_set();
}

py::list kernels() {
  py::list out;
  for_each_kernel([&]<class K>() {
    const KernelInfo& k = K::kInfo;
    py::dict d;
    d["name"] = std::string(k.name);
    d["samples"] = k.samples;
    d["coning_order"] = k.coning_order;
    d["sculling_order"] = k.sculling_order;
    d["description"] = std::string(k.description);
    d["source"] = std::string(k.source);
    out.append(d);
  });
  return out;
}

py::list motions() {
  py::list out;
  for (const auto& m : reference::motions()) {
    py::dict params;
    for (const auto& p : m.params)
      params[py::str(p.name)] = py::make_tuple(p.default_si, reference::format_param(p, p.default_si), p.doc);
    py::dict d;
    d["name"] = m.name;
    d["physics"] = m.physics;
    d["default_duration"] = m.default_duration;
    d["params"] = params;
    out.append(d);
  }
  return out;
}

/// A vector's records as a numpy array of shape (size, columns) that owns them (no copy).
template <class Record>
py::array_t<double> owning_array(std::vector<Record>&& v) {
  constexpr std::size_t columns = sizeof(Record) / sizeof(double);
  auto* owner = new std::vector<Record>(std::move(v));
  py::capsule free(owner, [](void* p) { delete static_cast<std::vector<Record>*>(p); });
  return py::array_t<double>({owner->size(), columns}, reinterpret_cast<const double*>(owner->data()), free);
}

py::tuple make_reference(const std::string& motion, double rate, std::optional<double> duration,
                         const std::string& params) {
  reference::ParamValues resolved;
  const auto trajectory = reference::make_motion(motion, params, &resolved);
  reference::GenerateOptions opt;
  opt.rate = rate;
  opt.duration = duration.value_or(reference::find_motion(motion)->default_duration);
  reference::sample_count(opt.rate, opt.duration);  // range checks before any work
  reference::ReferenceData data;
  {
    py::gil_scoped_release free;
    data = reference::generate(*trajectory, opt);
  }
  return py::make_tuple(owning_array(std::move(data.imu)), owning_array(std::move(data.truth)));
}

py::array_t<double> mechanize(const py::handle& imu, const py::handle& init, const std::string& kernel,
                              double max_gap, double max_rate_dps, double max_accel, double max_height) {
  check_records(imu, "imu", 7, {2}, kImuShape);
  const io::NavRecord start = one_init(init);
  const auto samples = records<io::ImuRecord>(imu);
  const std::size_t rows =
      python::check_mechanize(samples, start, kernel, {max_gap, max_rate_dps, max_accel, max_height});
  std::span<io::NavRecord> out;
  py::array_t<double> result = python::new_records(rows, out);
  std::string nonfinite;
  std::size_t used = 0;
  {
    py::gil_scoped_release free;
    used = python::mechanize_into(samples, start, kernel, out, &nonfinite);
  }
  if (!nonfinite.empty())
    throw NonFiniteError(nonfinite);
  if (used < samples.size())
    warn("the last " + std::to_string(samples.size() - used) + " sample(s) of imu do not fill a " + kernel +
         " update; unused");
  return result;
}

py::object propagate(const py::handle& imu, const py::handle& init, const std::string& kernel,
                     std::optional<long> n, int threads, const std::string& order, std::optional<long> block,
                     double max_gap, bool allow_nonfinite, bool timing) {
  const auto imu_shape = check_records(imu, "imu", 7, {2, 3}, "(S, 7) shared, or (V, S, 7) one per vehicle");
  const auto init_shape = check_records(init, "init", 10, {1, 2}, "(10,) with n, or (V, 10) one per vehicle");
  const bool shared = imu_shape.size() == 2, one_init = init_shape.size() == 1;
  if (!one_init && n)
    throw io::InputError(
        "n: only with one initial state of shape (10,) (init of shape (V, 10) gives one "
        "vehicle per row)");
  if (n && !(*n >= 1))
    throw io::InputError("n: must be a whole number >= 1");
  const std::size_t vehicles = one_init ? (n ? std::size_t(*n) : shared ? 1 : imu_shape[0]) : init_shape[0];
  if (vehicles == 0)
    throw io::InputError("init: no initial state (shape (0, 10))");
  if (!shared && imu_shape[0] != vehicles)
    throw io::InputError("imu: " + std::to_string(imu_shape[0]) + " streams for " + std::to_string(vehicles) +
                         " vehicles (shape (V, S, 7) needs V = the vehicles)");
  if (order != "vehicle" && order != "epoch")
    throw io::InputError("order: 'vehicle' or 'epoch'");
  if (threads < 0)
    throw io::InputError("threads: must be a whole number >= 0");
  if (block && *block < 1)
    throw io::InputError("block: must be a whole number >= 1");
  const python::ImuStreams streams{records<io::ImuRecord>(imu), shared ? 1 : vehicles,
                                   shared ? imu_shape[0] : imu_shape[1]};
  const auto inits = records<io::NavRecord>(init);
  python::PropagateOptions opt;
  opt.threads = threads;
  opt.order = order == "epoch" ? batch::Order::epoch_major : batch::Order::vehicle_major;
  opt.block = block ? std::size_t(*block) : 0;
  opt.max_gap = max_gap;
  python::check_propagate(streams, inits, kernel, opt);

  std::span<io::NavRecord> finals;
  py::array_t<double> result = python::new_records(vehicles, finals);
  std::vector<bool> bad;
  python::Timing time;
  std::size_t used = 0;
  {
    py::gil_scoped_release free;
    used = python::propagate_into(streams, inits, vehicles, kernel, opt, finals, bad, time);
  }
  if (used < streams.samples) {
    const std::size_t s = std::size_t(io::require_kernel(kernel, "kernel").samples);
    warn(std::to_string(used) + " sample(s) per vehicle used (" + std::to_string(used / s) + " epochs of " +
         std::to_string(s) + ")");
  }
  std::size_t count = 0;
  std::string list;
  for (std::size_t i = 0; i < bad.size(); ++i)
    if (bad[i] && count++ < 20)
      list += (count > 1 ? ", " : "") + std::to_string(i);
  if (count && !allow_nonfinite)
    throw NonFiniteError(std::to_string(count) + " vehicle(s) became non-finite: " + list +
                         (count > 20 ? ", ..." : "") + " (allow_nonfinite=True returns their states)");
  if (!timing)
    return result;
  py::dict t;
  t["engine_s"] = time.engine;
  t["total_s"] = time.total;
  t["epochs"] = used / std::size_t(io::require_kernel(kernel, "kernel").samples);
  t["vehicles"] = vehicles;
  t["block"] = opt.block ? opt.block
                         : python::auto_block(streams.streams == 1 ? 1 : vehicles,
                                              io::require_kernel(kernel, "kernel").samples);
  return py::make_tuple(result, t);
}

}  // namespace

PYBIND11_MODULE(strapbench, m) {
  m.doc() = "strapbench: strapdown INS kernels on numpy arrays (the CLI's file layouts and checks)";
  py::register_exception<io::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<NonFiniteError>(m, "NonFiniteError", PyExc_ArithmeticError);

  m.def("kernels", &kernels,
        "The catalogue, in order: dicts of name, samples (N per update), coning_order, sculling_order, "
        "description, source (what `strapbench kernels` prints).");
  m.def("motions", &motions,
        "The reference motions: dicts of name, physics, default_duration [s], params {name: (default SI, "
        "shown, doc)} (what `strapbench reference list` prints).");
  m.def("reference", &make_reference, py::arg("motion"), py::arg("rate") = 1000.0,
        py::arg("duration") = py::none(), py::arg("params") = "",
        "Exact IMU increments and truth of a motion, as `strapbench reference MOTION --rate --duration "
        "--param` writes them: (imu (S, 7), truth (S + 1, 10)), the truth's first row the initial epoch.");
  m.def("mechanize", &mechanize, py::arg("imu"), py::arg("init"), py::arg("kernel") = "seed", py::kw_only(),
        py::arg("max_gap") = 5.0, py::arg("max_rate_dps") = 10000.0, py::arg("max_accel") = 2000.0,
        py::arg("max_height") = 100000.0,
        "One kernel, scalar path, as `strapbench mechanize`: imu (S, 7) float64 C-contiguous [t, dtheta_xyz "
        "rad, dvel_xyz m/s]; init (10,) [t, lat, lon deg, h m, vN, vE, vD m/s, roll, pitch, yaw deg] or "
        "(M, 10) (its first row). Returns (1 + S // N, 10): the initial epoch, then every update.");
  m.def("propagate", &propagate, py::arg("imu"), py::arg("init"), py::arg("kernel") = "seed", py::kw_only(),
        py::arg("n") = py::none(), py::arg("threads") = 0, py::arg("order") = "vehicle",
        py::arg("block") = py::none(), py::arg("max_gap") = 5.0, py::arg("allow_nonfinite") = false,
        py::arg("timing") = false,
        "Many vehicles on the batch engine, as `strapbench propagate`: imu (S, 7) shared or (V, S, 7) one "
        "per vehicle; init (10,) (n copies) or (V, 10); block: epochs per increment block (default: about "
        "4 MiB of increments). Returns the final states (V, 10); with timing=True "
        "also {engine_s, total_s, epochs, vehicles}. A vehicle that went non-finite raises NonFiniteError "
        "unless allow_nonfinite.");
  m.def("report", &python::report, py::arg("out"), py::kw_only(), py::arg("preset") = "default",
        py::arg("kernels") = std::vector<std::string>{}, py::arg("external") = py::none(),
        py::arg("samples") = py::none(), py::arg("plots") = true, py::arg("bench_json") = "",
        "The accuracy study into the directory `out`, as `strapbench report` writes it (report.md, "
        "results.json, ...): preset 'quick', 'default' or 'full'; kernels: only these (and the seed); "
        "external: {name: fn}, each fn(imu (S, 7), init (10,)) -> (M, 10) navigation records (one per "
        "update of samples[name] IMU samples, default 1; a first row at the initial epoch is allowed), "
        "called once per reference and scored beside the catalogue. A function that raises or returns "
        "something else is a finding of that run (report.md says why), not an error. Returns the summary "
        "line.");
  m.def("gate_accuracy", &python::gate_accuracy, py::kw_only(), py::arg("baseline") = py::none(),
        py::arg("kernels") = std::vector<std::string>{}, py::arg("external") = py::none(),
        py::arg("samples") = py::none(), py::arg("update") = false, py::arg("json") = "",
        "The accuracy gate, as `strapbench gate accuracy`: 0 pass, 1 regression (the verdict printed; "
        "json: also as a file); InputError where the CLI exits 2. With external (as report's), those "
        "functions alone against baseline, their own (update=True writes it).");
}
