// Columns of numbers for Python (python_bindings.hpp): numpy arrays where numpy imports,
// else lists of floats, so that the module also works in an interpreter without numpy
// (docs/python.md, "Without numpy"). The same doubles either way.
#include <pybind11/numpy.h>

#include "python_bindings.hpp"

namespace py = pybind11;

namespace smctune::python {

bool numpy_available() {
  static const bool available = [] {
    try {
      py::module_::import("numpy");
      return true;
    } catch (const py::error_already_set&) {
      return false;
    }
  }();
  return available;
}

py::object number_column(const std::vector<double>& values) {
  if (numpy_available()) return py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
  py::list out;
  for (double v : values) out.append(py::float_(v));
  return out;
}

py::object flag_column(const std::vector<bool>& values) {
  if (numpy_available()) {
    py::array_t<bool> out(static_cast<py::ssize_t>(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i) out.mutable_data()[i] = values[i];
    return out;
  }
  py::list out;
  for (bool v : values) out.append(py::bool_(v));
  return out;
}

std::optional<std::vector<double>> numbers_of(const py::handle& sequence) {
  if (numpy_available()) {
    const auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(sequence);
    if (!array || array.ndim() != 1) return std::nullopt;
    return std::vector<double>(array.data(), array.data() + array.size());
  }
  try {
    return sequence.cast<std::vector<double>>();
  } catch (const py::cast_error&) {
    return std::nullopt;
  }
}

}  // namespace smctune::python
