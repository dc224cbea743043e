// numpy arrays as the CLI's records, without copies: float64, C-contiguous, the last axis the file's columns
// (7 for IMU samples, 10 for navigation records). Anything else is refused with a message that names the
// argument, the shape expected and what was given.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "strapbench/io/error.hpp"

namespace strapbench::python {

namespace py = pybind11;

/// "float64 array of shape (3, 7)", "int64 array of shape (3, 7) (not C-contiguous)", "list".
inline std::string describe(const py::handle& obj) {
  if (!py::isinstance<py::array>(obj))
    return std::string(py::str(py::type::handle_of(obj).attr("__name__")));
  const auto a = py::reinterpret_borrow<py::array>(obj);
  std::string shape = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d)
    shape += (d ? ", " : "") + std::to_string(a.shape(d));
  shape += a.ndim() == 1 ? ",)" : ")";
  std::string out = std::string(py::str(a.dtype())) + " array of shape " + shape;
  if (!(a.flags() & py::array::c_style))
    out += " (not C-contiguous)";
  return out;
}

/// A read-only view of `obj` as records of `columns` doubles, if `obj` is a float64 C-contiguous array
/// whose number of dimensions is one of `ndims` and whose last axis is `columns`; otherwise InputError
/// "`name`: expected a float64 C-contiguous array of shape `expected`, got …". Returns the array's shape.
inline std::vector<std::size_t> check_records(const py::handle& obj, const std::string& name, int columns,
                                              std::initializer_list<int> ndims, const std::string& expected) {
  const auto refuse = [&] {
    throw io::InputError(name + ": expected a float64 C-contiguous array of shape " + expected + ", got " +
                         describe(obj) +
                         " (numpy.ascontiguousarray(x, dtype=numpy.float64) makes one, with a copy)");
  };
  if (!py::isinstance<py::array>(obj))
    refuse();
  const auto a = py::reinterpret_borrow<py::array>(obj);
  bool ndim_ok = false;
  for (int d : ndims)
    ndim_ok = ndim_ok || a.ndim() == d;
  if (!ndim_ok || !a.dtype().is(py::dtype::of<double>()) || !(a.flags() & py::array::c_style) ||
      a.shape(a.ndim() - 1) != columns || reinterpret_cast<std::uintptr_t>(a.data()) % alignof(double) != 0)
    refuse();
  std::vector<std::size_t> shape;
  for (py::ssize_t d = 0; d < a.ndim(); ++d)
    shape.push_back(std::size_t(a.shape(d)));
  return shape;
}

/// The records of a checked array (check_records first).
template <class Record>
std::span<const Record> records(const py::handle& obj) {
  static_assert(sizeof(Record) % sizeof(double) == 0, "a record is its doubles");
  const auto a = py::reinterpret_borrow<py::array>(obj);
  return {static_cast<const Record*>(a.data()), std::size_t(a.size()) * sizeof(double) / sizeof(Record)};
}

/// A new float64 array of `rows` records of `Record` (shape (rows, columns)), and its records.
template <class Record>
py::array_t<double> new_records(std::size_t rows, std::span<Record>& view) {
  constexpr std::size_t columns = sizeof(Record) / sizeof(double);
  py::array_t<double> a({rows, columns});
  view = {reinterpret_cast<Record*>(a.mutable_data()), rows};
  return a;
}

}  // namespace strapbench::python
