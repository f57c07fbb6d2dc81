// The extension module crowdwalk._crowdwalk: bad input (crowdwalk::InvalidInput) becomes
// crowdwalk.Error, a ValueError carrying the C++ message; each part is bound in its own file.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "crowdwalk/core/error.hpp"
#include "crowdwalk/eval/version.hpp"

PYBIND11_MODULE(_crowdwalk, m) {
  m.doc() = "crowdwalk: safe navigation of a biped robot walking in a crowd (doc/python.md)";
  pybind11::register_exception<crowdwalk::InvalidInput>(m, "Error", PyExc_ValueError);
  m.attr("__version__") = crowdwalk::eval::program_version();
  crowdwalk::python::bind_lexls(m);
  crowdwalk::python::bind_sim(m);
  crowdwalk::python::bind_env(m);
}
