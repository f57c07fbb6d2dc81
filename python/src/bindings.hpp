// The parts of the Python module, each bound in its own file (python/src/bind_*.cpp).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <string_view>

#include "crowdwalk/core/types.hpp"

namespace crowdwalk::python {

namespace py = pybind11;

void bind_lexls(py::module_& m);  // Hierarchy, Solver, solve, read_lexls, write_lexls
void bind_sim(py::module_& m);    // Scenario, run, sweep
void bind_env(py::module_& m);    // the step-by-step environment's C++ half

/// A read-only numpy view of `size` doubles at `data`, kept alive by `owner`.
py::array_t<double> view(const double* data, Index size, py::handle owner);
/// A numpy copy of an Eigen vector.
py::array_t<double> copy(const Vector& v);
/// A (rows × cols) row-major numpy copy.
py::array_t<double> copy_rows(const double* data, Index rows, Index cols);

/// CSV text with a header line (as the run's writers produce it) as {column: numpy array}: a
/// column whose every cell reads as a number is float64 (an empty cell is NaN), any other is an
/// array of str. The numbers are those of the file, bit for bit (the writers print round-trip text).
py::dict csv_columns(std::string_view text, std::string_view source);

}  // namespace crowdwalk::python
