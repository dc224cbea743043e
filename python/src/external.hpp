// Python functions as kernels (issue 36): strapbench.report(..., external={"mine": fn}) and
// strapbench.gate_accuracy(..., external=...) run each fn(imu (S, 7), init (10,)) -> (M, 10) once per
// reference, scored as a --program's output (validate/callable_kernel.hpp), with the CLI's rows, verdicts
// and files (validate/report_job.hpp, gates/run.hpp).
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace strapbench::python {

namespace py = pybind11;

/// The Python functions of one call, in the kernel table for its duration (removed by the destructor).
class ExternalKernels {
 public:
  /// external: {name: callable}; samples: {name: IMU samples per update} (1 for a name not in it).
  /// io::InputError for a name that is not a string, is taken, or a value that is not callable.
  ExternalKernels(const py::handle& external, const py::handle& samples);
  ~ExternalKernels();
  ExternalKernels(const ExternalKernels&) = delete;
  ExternalKernels& operator=(const ExternalKernels&) = delete;
  bool any() const { return !names_.empty(); }
  /// "{'mine': module.function, ...}": the functions by name, for the report's command line.
  const std::string& text() const { return text_; }
  const std::vector<std::string>& names() const { return names_; }

 private:
  void drop();  ///< out of the table, and the functions released (with the GIL)
  std::vector<std::string> names_;
  std::string text_;
  std::vector<std::shared_ptr<py::object>> functions_;  ///< the kernels' own references are weak
};

/// strapbench.report: the accuracy study into `out` (what `strapbench report` writes); its summary line.
std::string report(const std::string& out, const std::string& preset, const std::vector<std::string>& kernels,
                   const py::handle& external, const py::handle& samples, bool plots,
                   const std::string& bench_json);

/// strapbench.gate_accuracy: 0 pass, 1 regression (io::InputError: could not run), as `strapbench gate
/// accuracy`.
int gate_accuracy(const std::optional<std::string>& baseline, const std::vector<std::string>& kernels,
                  const py::handle& external, const py::handle& samples, bool update,
                  const std::string& json);

}  // namespace strapbench::python
