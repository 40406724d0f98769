// overtake.check(): the independent (C1)-(C4) checker every backend's plan passes through
// (formulation/feasibility.h), for plans from any solver; objective() and ego_positions() of a plan.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "formulation/feasibility.h"
#include "formulation/plan.h"
#include "python/bindings.h"

namespace py = pybind11;

namespace overtake::python {
namespace {

using formulation::FeasibilityReport;

// objective() and ego_positions() need H values (check() reports a wrong shape instead).
void RequireHorizon(const formulation::Instance& instance, std::size_t size, const char* name) {
  if (size != static_cast<std::size_t>(instance.horizon))
    throw py::value_error(std::string(name) + ": expected " + std::to_string(instance.horizon) +
                          " values (horizon), got " + std::to_string(size));
}

formulation::Plan PlanOf(const formulation::Instance& instance, const std::vector<double>& u,
                         const std::vector<int>& lanes) {
  RequireHorizon(instance, u.size(), "u");
  RequireHorizon(instance, lanes.size(), "lanes");
  return {u, lanes};
}

}  // namespace

void BindCheck(py::module_& m) {
  py::class_<FeasibilityReport>(m, "CheckReport", "The feasibility check of a plan on (C1)-(C4); truthy when feasible.")
      .def_readonly("feasible", &FeasibilityReport::feasible)
      .def_readonly("worst_violation", &FeasibilityReport::worst_violation, "largest violation, m or m/s (0 when none)")
      .def_readonly("constraint", &FeasibilityReport::constraint, "C1 | C2 | C3 | C4 | shape of the worst violation")
      .def_readonly("vehicle", &FeasibilityReport::vehicle, "vehicle index for C3/C4, else -1")
      .def_readonly("step", &FeasibilityReport::step, "step j (1..H) of the worst violation, else -1")
      .def_readonly("message", &FeasibilityReport::message)
      .def("__bool__", [](const FeasibilityReport& r) { return r.feasible; })
      .def("__repr__", [](const FeasibilityReport& r) { return "<CheckReport " + r.BriefReport() + ">"; });

  m.def("check",
        [](const formulation::Instance& instance, const std::vector<double>& u, const std::vector<int>& lanes,
           double tolerance) { return formulation::CheckFeasibility(instance, {u, lanes}, tolerance); },
        py::arg("instance"), py::arg("u"), py::arg("lanes"), py::arg("tolerance") = formulation::kFeasibilityTolerance,
        R"doc(check(instance, u, lanes, tolerance=1e-6) -> CheckReport

(C1) 0 <= u(j) <= v_max, (C2) a_min Ts <= u(j) - u(j-1) <= a_max Ts, (C3) D(j) = 0 =>
|s_p(j) - s(j)| >= L_p + m_p(j) for own-lane p, (C4) D(j) = 1 => |s_q(j) - s(j)| >= L_q + m_q(j)
+ (Ml/v_max) u(j) for oncoming q, and H values each with lanes in {0, 1} ("shape").)doc");
  m.def("objective",
        [](const formulation::Instance& instance, const std::vector<double>& u, const std::vector<int>& lanes) {
          return formulation::Objective(instance, PlanOf(instance, u, lanes));
        },
        py::arg("instance"), py::arg("u"), py::arg("lanes"),
        "sum_j [-g1 u(j) + g2 D(j) + g3 (u(j) - u(j-1))^2] of a plan (H values each).");
  m.def("ego_positions",
        [](const formulation::Instance& instance, const std::vector<double>& u) {
          RequireHorizon(instance, u.size(), "u");
          const std::vector<double> s = formulation::EgoPositions(instance, u);
          return py::array_t<double>(static_cast<py::ssize_t>(s.size()), s.data());
        },
        py::arg("instance"), py::arg("u"), "s(0..H) by s(j) = s(j-1) + Ts (u(j-1) + u(j)) / 2 from s(0) = ego.s.");
}

}  // namespace overtake::python
