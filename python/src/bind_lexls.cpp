// The solver from Python: crowdwalk.Hierarchy (levels of rows lower ≤ A x − v ≤ upper, paper
// eq. 1–3), crowdwalk.Solver (keeps its warm start), crowdwalk.solve, and the LexLS text format.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "bindings.hpp"
#include "crowdwalk/core/error.hpp"
#include "crowdwalk/lexls/hierarchy.hpp"
#include "crowdwalk/lexls/io.hpp"
#include "crowdwalk/lexls/solver.hpp"

namespace crowdwalk::python {

py::array_t<double> view(const double* data, Index size, py::handle owner) {
  py::array_t<double> a({size}, {static_cast<Index>(sizeof(double))}, data, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

py::array_t<double> copy(const Vector& v) { return py::array_t<double>(v.size(), v.data()); }

py::array_t<double> copy_rows(const double* data, Index rows, Index cols) {
  py::array_t<double> a({rows, cols});
  if (rows * cols > 0) std::memcpy(a.mutable_data(), data, static_cast<std::size_t>(rows * cols) * sizeof(double));
  return a;
}

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

Array as_array(py::handle object, py::ssize_t ndim, const std::string& what) {
  Array a = Array::ensure(object);
  if (!a) {
    PyErr_Clear();
    throw InvalidInput(what + ": expected an array of numbers, got " + std::string(py::str(py::type::handle_of(object).attr("__name__"))));
  }
  if (a.ndim() != ndim) {
    throw InvalidInput(what + ": expected a " + std::to_string(ndim) + "-D array, got " + std::to_string(a.ndim()) + "-D");
  }
  return a;
}

// levels: a sequence of (A, lower, upper) or (A, b) (an equality level); None bounds are ±∞.
lexls::Hierarchy hierarchy_from_levels(py::handle object) {
  if (!py::isinstance<py::sequence>(object) || py::isinstance<py::str>(object)) {
    throw InvalidInput("levels: expected a sequence of (A, lower, upper) or (A, b) tuples");
  }
  const auto levels = py::reinterpret_borrow<py::sequence>(object);
  require(!levels.empty(), "levels: expected at least one level (A, lower, upper), got none");
  struct Level {
    Array A;
    std::optional<Array> lower, upper;
  };
  std::vector<Level> parsed;
  std::vector<Index> sizes;
  Index n = -1;
  for (std::size_t j = 0; j < levels.size(); ++j) {
    const std::string name = "levels[" + std::to_string(j) + "]";
    const py::handle item = levels[j];
    if (!py::isinstance<py::sequence>(item) || (py::len(item) != 2 && py::len(item) != 3)) {
      throw InvalidInput(name + ": expected a tuple (A, lower, upper) or (A, b)");
    }
    const auto t = py::reinterpret_borrow<py::sequence>(item);
    Level level{as_array(t[0], 2, name + ".A"), std::nullopt, std::nullopt};
    const Index m = level.A.shape(0);
    if (n < 0) n = level.A.shape(1);
    if (level.A.shape(1) != n) {
      throw InvalidInput(name + ".A: expected " + std::to_string(n) + " columns (the variables of levels[0]), got " +
                         std::to_string(level.A.shape(1)));
    }
    const auto bound = [&](py::handle b, const char* which) -> std::optional<Array> {
      if (b.is_none()) return std::nullopt;
      Array a = as_array(b, 1, name + "." + which);
      require_size(name + "." + which, a.shape(0), m);
      return a;
    };
    if (t.size() == 2) {
      level.lower = bound(t[1], "b");
      level.upper = level.lower;
    } else {
      level.lower = bound(t[1], "lower");
      level.upper = bound(t[2], "upper");
    }
    sizes.push_back(m);
    parsed.push_back(std::move(level));
  }
  lexls::Hierarchy h(n, sizes);
  for (std::size_t j = 0; j < parsed.size(); ++j) {
    const Index begin = h.level_begin(static_cast<Index>(j));
    const Index m = sizes[j];
    if (m * n > 0) std::memcpy(h.A.row(begin).data(), parsed[j].A.data(), static_cast<std::size_t>(m * n) * sizeof(double));
    if (parsed[j].lower) h.lower.segment(begin, m) = Eigen::Map<const Vector>(parsed[j].lower->data(), m);
    if (parsed[j].upper) h.upper.segment(begin, m) = Eigen::Map<const Vector>(parsed[j].upper->data(), m);
  }
  return h;
}

std::vector<lexls::RowState> working_set_from(py::handle object, Index rows, const std::string& what) {
  const auto a = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(object);
  if (!a || a.ndim() != 1) {
    PyErr_Clear();
    throw InvalidInput(what + ": expected a 1-D array of row states 0..3");
  }
  require_size(what, a.shape(0), rows);
  std::vector<lexls::RowState> out(static_cast<std::size_t>(rows));
  for (Index i = 0; i < rows; ++i) {
    const long long s = a.data()[i];
    if (s < 0 || s > 3) throw InvalidInput(what + "[" + std::to_string(i) + "]: expected a row state 0..3, got " + std::to_string(s));
    out[static_cast<std::size_t>(i)] = static_cast<lexls::RowState>(s);
  }
  return out;
}

py::array_t<std::int8_t> working_set_array(const std::vector<lexls::RowState>& ws) {
  py::array_t<std::int8_t> a(static_cast<py::ssize_t>(ws.size()));
  for (std::size_t i = 0; i < ws.size(); ++i) a.mutable_data()[i] = static_cast<std::int8_t>(ws[i]);
  return a;
}

std::optional<Vector> vector_from(py::handle object, const std::string& what) {
  if (object.is_none()) return std::nullopt;
  const Array a = as_array(object, 1, what);
  return Vector(Eigen::Map<const Vector>(a.data(), a.shape(0)));
}

// Settings from a dict, through Settings::visit (every field by its name).
lexls::Settings settings_from(py::handle object) {
  lexls::Settings settings;
  if (object.is_none()) return settings;
  if (!py::isinstance<py::dict>(object)) throw InvalidInput("settings: expected a dict of solver settings");
  std::string names;
  settings.visit([&](const char* name, auto&) { names += (names.empty() ? "" : ", ") + std::string(name); });
  for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(object)) {
    const std::string k = py::str(key);
    bool found = false;
    settings.visit([&](const char* name, auto& field) {
      if (k != name) return;
      found = true;
      using T = std::remove_reference_t<decltype(field)>;
      const std::string what = "settings." + k;
      if constexpr (std::is_same_v<T, bool>) {
        if (!py::isinstance<py::bool_>(value)) throw InvalidInput(what + ": expected true or false");
        field = value.template cast<bool>();
      } else if constexpr (std::is_integral_v<T>) {
        if (!py::isinstance<py::int_>(value) || py::isinstance<py::bool_>(value)) throw InvalidInput(what + ": expected an integer");
        field = value.template cast<T>();
      } else {
        if (!(py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value)) || py::isinstance<py::bool_>(value)) {
          throw InvalidInput(what + ": expected a number");
        }
        field = value.template cast<double>();
      }
    });
    if (!found) throw InvalidInput("settings: unknown key '" + k + "' (expected one of: " + names + ")");
  }
  settings.validate();
  return settings;
}

py::dict settings_dict(lexls::Settings settings) {
  py::dict d;
  settings.visit([&](const char* name, auto& field) { d[name] = field; });
  return d;
}

py::dict info_dict(const lexls::Info& info) {
  py::dict d;
  d["status"] = std::string(lexls::to_string(info.status));
  d["iterations"] = info.iterations;
  d["factorization_updates"] = info.factorization_updates;
  d["refactorizations"] = info.refactorizations;
  d["degenerate_steps"] = info.degenerate_steps;
  d["cycling_detected"] = info.cycling_detected;
  d["levels_with_freedom"] = info.levels_with_freedom;
  d["free_dimension"] = info.free_dimension;
  d["least_norm_reverted"] = info.least_norm_reverted;
  d["dual_path"] = info.dual_path;
  d["dual_abandoned"] = info.dual_abandoned;
  d["dual_probed"] = info.dual_probed;
  d["dual_resumed"] = info.dual_resumed;
  d["dual_skipped"] = info.dual_skipped;
  d["levels_conflict"] = info.levels_conflict;
  d["warm_restarted"] = info.warm_restarted;
  d["dual_factor_kept"] = info.dual_factor_kept;
  d["dual_joins_kept"] = info.dual_joins_kept;
  d["solve_time_us"] = info.solve_time_us;
  return d;
}

// A Python-owned copy of a lexls::Result; its arrays are read-only views kept alive by it.
struct PyResult {
  lexls::Result result;
};

// A hierarchy given as a Hierarchy, a LexlsProblem or levels.
const lexls::Hierarchy& hierarchy_of(py::handle object, std::optional<lexls::Hierarchy>& storage) {
  if (py::isinstance<lexls::Hierarchy>(object)) return object.cast<const lexls::Hierarchy&>();
  if (py::isinstance<lexls::LexlsProblem>(object)) return object.cast<const lexls::LexlsProblem&>().hierarchy;
  storage = hierarchy_from_levels(object);
  return *storage;
}

// The solver with its warm start: each solve starts from the previous solution (x and working
// set) when the sizes match, unless an explicit start is given; as the controller does.
class PySolver {
 public:
  PySolver(py::handle settings, bool warm_start) : solver_(settings_from(settings)), warm_start_(warm_start) {}

  PyResult solve(py::handle problem, py::handle x0, py::handle working_set) {
    std::optional<lexls::Hierarchy> storage;
    const lexls::Hierarchy& h = hierarchy_of(problem, storage);
    const Index n = h.num_variables(), m = h.num_rows();
    if (!x0.is_none() || !working_set.is_none()) {
      x_ = x0.is_none() ? Vector::Zero(n) : *vector_from(x0, "x0");
      require_size("x0", x_.size(), n);
      working_set_ = working_set.is_none() ? std::vector<lexls::RowState>{} : working_set_from(working_set, m, "working_set");
      solver_.solve(h, lexls::WarmStart{x_, working_set_});
    } else if (warm_start_ && has_previous_ && x_.size() == n && static_cast<Index>(working_set_.size()) == m) {
      solver_.solve(h, lexls::WarmStart{x_, working_set_});
    } else {
      solver_.solve(h);
    }
    const lexls::Result& r = solver_.result();
    x_ = r.x;  // copies: the next warm start must not alias the result it overwrites
    working_set_ = r.working_set;
    has_previous_ = true;
    return PyResult{r};
  }

  void reset() {
    solver_.reset();
    has_previous_ = false;
  }
  [[nodiscard]] py::dict settings() const { return settings_dict(solver_.settings()); }
  void set_settings(py::handle settings) { solver_.set_settings(settings_from(settings)); }
  [[nodiscard]] bool warm_start() const { return warm_start_; }

 private:
  lexls::Solver solver_;
  bool warm_start_;
  bool has_previous_ = false;
  Vector x_;
  std::vector<lexls::RowState> working_set_;
};

}  // namespace

void bind_lexls(py::module_& m) {
  py::class_<lexls::Hierarchy>(m, "Hierarchy",
                               "Levels of rows lower <= A x - v <= upper (paper eq. 1-3), level 0 the most important.")
      .def(py::init([](py::handle levels) { return hierarchy_from_levels(levels); }), py::arg("levels"),
           "From a sequence of (A, lower, upper) or (A, b) (an equality level); None bounds are unbounded.")
      .def_property_readonly("num_variables", &lexls::Hierarchy::num_variables)
      .def_property_readonly("num_rows", &lexls::Hierarchy::num_rows)
      .def_property_readonly("num_levels", &lexls::Hierarchy::num_levels)
      .def_property_readonly("level_offsets", &lexls::Hierarchy::level_offsets)
      .def_property_readonly(
          "A",
          [](py::object self) {
            auto& h = self.cast<lexls::Hierarchy&>();
            const Index cols = h.A.cols();
            return py::array_t<double>({h.A.rows(), cols}, {cols * static_cast<Index>(sizeof(double)), static_cast<Index>(sizeof(double))},
                                       h.A.data(), self);
          },
          "(m, n) view of the stacked rows (writable; kept alive by the Hierarchy)")
      .def_property_readonly(
          "lower", [](py::object self) { auto& h = self.cast<lexls::Hierarchy&>(); return py::array_t<double>({h.lower.size()}, {8}, h.lower.data(), self); },
          "(m) view of the lower bounds (writable)")
      .def_property_readonly(
          "upper", [](py::object self) { auto& h = self.cast<lexls::Hierarchy&>(); return py::array_t<double>({h.upper.size()}, {8}, h.upper.data(), self); },
          "(m) view of the upper bounds (writable)")
      .def("levels",
           [](const lexls::Hierarchy& h) {
             py::list out;
             for (Index j = 0; j < h.num_levels(); ++j) {
               const Index b = h.level_begin(j), s = h.level_size(j);
               out.append(py::make_tuple(copy_rows(h.A.row(b).data(), s, h.num_variables()), copy(h.lower.segment(b, s)),
                                         copy(h.upper.segment(b, s))));
             }
             return out;
           },
           "The levels as a list of (A, lower, upper) copies.")
      .def("validate", &lexls::Hierarchy::validate, "Raises crowdwalk.Error naming the level and row of a malformed entry.");

  py::class_<lexls::LexlsProblem>(m, "LexlsProblem", "Everything a LexLS file holds (doc/lexls-format.md).")
      .def(py::init([](py::handle hierarchy, py::handle working_set, py::handle solution_guess, py::handle solution) {
             lexls::LexlsProblem p;
             std::optional<lexls::Hierarchy> storage;
             p.hierarchy = hierarchy_of(hierarchy, storage);
             const Index n = p.hierarchy.num_variables();
             if (!working_set.is_none()) p.working_set = working_set_from(working_set, p.hierarchy.num_rows(), "working_set");
             p.solution_guess = vector_from(solution_guess, "solution_guess");
             p.solution = vector_from(solution, "solution");
             if (p.solution_guess) require_size("solution_guess", p.solution_guess->size(), n);
             if (p.solution) require_size("solution", p.solution->size(), n);
             return p;
           }),
           py::arg("hierarchy"), py::arg("working_set") = py::none(), py::arg("solution_guess") = py::none(),
           py::arg("solution") = py::none())
      .def_readonly("hierarchy", &lexls::LexlsProblem::hierarchy)
      .def_property_readonly("working_set", [](const lexls::LexlsProblem& p) -> py::object {
        if (p.working_set.empty()) return py::none();
        return working_set_array(p.working_set);
      })
      .def_property_readonly("solution_guess", [](const lexls::LexlsProblem& p) -> py::object {
        if (!p.solution_guess) return py::none();
        return copy(*p.solution_guess);
      })
      .def_property_readonly("solution", [](const lexls::LexlsProblem& p) -> py::object {
        if (!p.solution) return py::none();
        return copy(*p.solution);
      });

  py::class_<PyResult>(m, "Result", "x, the violations per row and per level, the working set and the solver's info.")
      .def_property_readonly("x", [](py::object self) { const auto& r = self.cast<const PyResult&>().result; return view(r.x.data(), r.x.size(), self); })
      .def_property_readonly("violation", [](py::object self) { const auto& r = self.cast<const PyResult&>().result; return view(r.violation.data(), r.violation.size(), self); })
      .def_property_readonly("level_violation_sq", [](py::object self) { const auto& r = self.cast<const PyResult&>().result; return view(r.level_violation_sq.data(), r.level_violation_sq.size(), self); })
      .def_property_readonly("working_set", [](const PyResult& r) { return working_set_array(r.result.working_set); })
      .def_property_readonly("status", [](const PyResult& r) { return std::string(lexls::to_string(r.result.info.status)); })
      .def_property_readonly("iterations", [](const PyResult& r) { return r.result.info.iterations; })
      .def_property_readonly("is_success", [](const PyResult& r) { return r.result.is_success(); })
      .def_property_readonly("info", [](const PyResult& r) { return info_dict(r.result.info); })
      .def("__repr__", [](const PyResult& r) {
        return "<crowdwalk.Result status=" + std::string(lexls::to_string(r.result.info.status)) + " n=" +
               std::to_string(r.result.x.size()) + " iterations=" + std::to_string(r.result.info.iterations) + ">";
      });

  py::class_<PySolver>(m, "Solver",
                       "The lexicographic solver; by default each solve is warm-started from the previous solution "
                       "(x and working set) when the sizes match.")
      .def(py::init<py::handle, bool>(), py::arg("settings") = py::none(), py::arg("warm_start") = true)
      .def("solve", &PySolver::solve, py::arg("problem"), py::arg("x0") = py::none(), py::arg("working_set") = py::none(),
           "Solves levels, a Hierarchy or a LexlsProblem; x0/working_set give an explicit warm start.")
      .def("reset", &PySolver::reset, "Forgets the previous solution: the next solve is cold.")
      .def_property("settings", &PySolver::settings, &PySolver::set_settings)
      .def_property_readonly("warm_start", &PySolver::warm_start);

  m.def("read_lexls", [](const std::filesystem::path& path) { return lexls::read_lexls(path); }, py::arg("path"),
        "Reads a LexLS text file (crowdwalk.Error '<file>:<line>: ...' on malformed content).");
  m.def("write_lexls", [](const std::filesystem::path& path, const lexls::LexlsProblem& p) { lexls::write_lexls(path, p); },
        py::arg("path"), py::arg("problem"), "Writes a LexlsProblem atomically; numbers round-trip exactly.");
}

}  // namespace crowdwalk::python
