// overtake.backends(), overtake.Backend, overtake.Solution and overtake.solve(): the registry
// (solvers/registry.h) and Backend::Solve, which validates, times and checks every plan on
// (C1)-(C4). Solve runs without the GIL, so Python threads solve in parallel.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "formulation/instance.h"
#include "python/bindings.h"
#include "python/python_json.h"
#include "solvers/registry.h"
#include "solvers/solution.h"

namespace py = pybind11;

namespace overtake::python {
namespace {

// The default of a setting as its Python type (the registry keeps the text a config holds).
py::object DefaultValue(const solvers::SettingDescription& s) {
  if (s.type == "number") return py::float_(std::stod(s.default_value));
  if (s.type == "integer") return py::int_(std::stoll(s.default_value));
  if (s.type == "boolean") return py::bool_(s.default_value == "true");
  return py::str(s.default_value);
}

// [{"name", "exactness", "description", "settings": {name: {"type", "default", "help", "choices"}}}]
py::list Backends() {
  py::list out;
  for (const solvers::BackendInfo& info : solvers::ListBackends()) {
    py::dict settings;
    for (const solvers::SettingDescription& s : info.settings) {
      py::object choices = py::none();
      if (!s.options.empty()) {
        py::dict options;
        for (const auto& option : s.options) options[py::str(option.name)] = option.help;
        choices = options;
      }
      settings[py::str(s.name)] = py::dict(py::arg("type") = s.type, py::arg("default") = DefaultValue(s),
                                           py::arg("help") = s.help, py::arg("choices") = choices);
    }
    out.append(py::dict(py::arg("name") = info.name, py::arg("exactness") = info.exactness,
                        py::arg("description") = info.description, py::arg("settings") = settings,
                        py::arg("default") = info.name == solvers::DefaultBackendName()));
  }
  return out;
}

// A setting's value as the text `--set solver.<backend>.<key>=...` would carry; the backend's
// own parser (SettingField::Assign) then accepts or rejects it with the CLI's message.
std::string SettingText(const std::string& key, py::handle value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)) return py::repr(value).cast<std::string>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::hasattr(value, "item")) return SettingText(key, value.attr("item")());  // numpy scalars
  throw solvers::SettingsError(key + ": expected a number, an integer, a boolean or an option name, got a " +
                               py::type::handle_of(value).attr("__name__").cast<std::string>());
}

// A backend created once with its settings, kept between solves (the MPC loop's solver).
class PyBackend {
 public:
  PyBackend(const std::string& name, const py::kwargs& settings) {
    const std::string canonical = solvers::CanonicalBackendName(name);
    solvers::SettingValues values;
    for (const auto& [key, value] : settings) {
      const std::string k = key.cast<std::string>();
      values[k] = SettingText("solver." + canonical + "." + k, value);
    }
    backend_ = solvers::Create(canonical, values);
  }

  std::string name() const { return std::string(backend_->name()); }
  bool IsExact(const formulation::Instance& instance) const { return backend_->IsExact(instance); }

  // `warm_start`: None or (u, lanes), H values each, a hint the backend may use.
  solvers::Solution Solve(const formulation::Instance& instance, const py::object& warm_start) {
    std::optional<formulation::Plan> hint;
    if (!warm_start.is_none()) {
      try {
        auto [u, lanes] = warm_start.cast<std::pair<std::vector<double>, std::vector<int>>>();
        hint = formulation::Plan{std::move(u), std::move(lanes)};
      } catch (const py::cast_error&) {
        throw py::type_error("warm_start: expected (u, lanes): a sequence of numbers and one of integers");
      }
    }
    solvers::SolveOptions options;
    if (hint) options.warm_start = &*hint;
    py::gil_scoped_release no_gil;      // `instance` is immutable from Python; the backend is ours
    std::lock_guard<std::mutex> lock(mutex_);  // one solve at a time on one backend object
    return backend_->Solve(instance, options);
  }

 private:
  std::unique_ptr<solvers::Backend> backend_;
  std::mutex mutex_;
};

py::object OptionalNumber(const std::optional<double>& x) { return x ? py::object(py::float_(*x)) : py::none(); }

}  // namespace

void BindSolve(py::module_& m) {
  m.def("backends", &Backends,
        "Every backend: name, exactness, description, whether it is the default, and its settings "
        "{name: {type, default, help, choices}} (choices: {option: help} for a choice, else None).");
  m.def("default_backend", &solvers::DefaultBackendName, "The fastest exact backend (the CLI's default).");

  py::class_<solvers::Solution>(m, "Solution", "The result of a solve (format overtake-solution/1).")
      .def_property_readonly("status", [](const solvers::Solution& s) { return std::string(solvers::ToString(s.status)); },
                             "optimal | feasible | infeasible | no_solution | time_limit | error (docs/formulation.md)")
      .def_property_readonly("has_plan", [](const solvers::Solution& s) { return solvers::HasPlan(s.status); })
      .def_readonly("message", &solvers::Solution::message)
      .def_readonly("backend", &solvers::Solution::backend)
      .def_readonly("exact", &solvers::Solution::exact)
      .def_readonly("objective", &solvers::Solution::objective, "objective of the plan (NaN without one)")
      .def_property_readonly("bound", [](const solvers::Solution& s) { return OptionalNumber(s.bound); },
                             "proven lower bound on the global minimum, or None")
      .def_property_readonly("u", [](const solvers::Solution& s) { return py::array_t<double>(static_cast<py::ssize_t>(s.plan.u.size()), s.plan.u.data()); },
                             "commanded speeds u(1..H), m/s (empty without a plan)")
      .def_property_readonly("lanes", [](const solvers::Solution& s) { return py::array_t<int>(static_cast<py::ssize_t>(s.plan.lane.size()), s.plan.lane.data()); },
                             "lanes D(1..H), 0 own, 1 oncoming (empty without a plan)")
      .def_readonly("nodes", &solvers::Solution::nodes)
      .def_readonly("solve_time_ms", &solvers::Solution::solve_time_ms, "wall time of the solve alone, ms")
      .def_readonly("cpu_time_ms", &solvers::Solution::cpu_time_ms, "CPU time of the solving thread over it, ms")
      .def_property_readonly("stats", [](const solvers::Solution& s) { return PythonFromJson(solvers::SearchStatsToJson(s.stats)); },
                             "search statistics (nodes_explored, qps_solved, root_bound, ...; docs/formulation.md)")
      .def("to_json", [](const solvers::Solution& s, const std::string& instance) { return solvers::SolutionToJson(s, instance).dump(); },
           py::arg("instance") = "", "The overtake-solution/1 line `overtake solve` prints.")
      .def("__repr__", [](const solvers::Solution& s) { return "<Solution " + s.BriefReport() + ">"; });

  py::class_<PyBackend>(m, "Backend", R"doc(
A solver backend created once with its settings: Backend(name="bnb", **settings).

Settings are the fields `overtake backends` lists (solver.<name>.<field> in a config), e.g.
Backend("enum", max_switches=4); an unknown backend, unknown setting or bad value raises
overtake.SettingsError with the C++ message. solve() releases the GIL; one Backend solves one
instance at a time (use one per thread).
)doc")
      .def(py::init<const std::string&, const py::kwargs&>(), py::arg("name") = "bnb")
      .def_property_readonly("name", &PyBackend::name)
      .def("is_exact", &PyBackend::IsExact, py::arg("instance"), "Whether a solve of `instance` searches the whole problem.")
      .def("solve", &PyBackend::Solve, py::arg("instance"), py::kw_only(), py::arg("warm_start") = py::none(),
           "Solves `instance`; warm_start=(u, lanes) is a hint (e.g. the previous plan shifted by one step).");

  m.def("solve",
        [](const formulation::Instance& instance, const std::string& backend, const py::object& warm_start,
           const py::kwargs& settings) { return PyBackend(backend, settings).Solve(instance, warm_start); },
        py::arg("instance"), py::arg("backend") = "bnb", py::kw_only(), py::arg("warm_start") = py::none(),
        R"doc(solve(instance, backend="bnb", *, warm_start=None, **settings) -> Solution

Creates the backend with the settings and solves (as `overtake solve --backend NAME --set
solver.NAME.KEY=VALUE`), without the GIL.)doc");
}

}  // namespace overtake::python
