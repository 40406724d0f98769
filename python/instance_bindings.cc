// overtake.Instance: an immutable formulation::Instance. Every way in (file, JSON text, dict,
// keyword arguments with numpy arrays) ends in formulation::InstanceFromJson, the reader of
// `overtake solve`, so the validation and its field-named errors are the C++ ones.
#include <pybind11/numpy.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "formulation/instance.h"
#include "formulation/instance_io.h"
#include "io/atomic_file.h"
#include "python/bindings.h"
#include "python/python_json.h"

namespace py = pybind11;
using overtake::formulation::Instance;

namespace overtake::python {
namespace {

// Overlays the Python dict `given` on the paper default `defaults` (one of limits, weights,
// margins). A key the default lacks is an error, so that a typo is not silently a default.
void Overlay(nlohmann::json& defaults, const py::handle given, const std::string& field) {
  if (given.is_none()) return;
  const nlohmann::json values = JsonFromPython(given, field);
  if (!values.is_object()) throw formulation::InstanceError(field + ": expected a dict, got " + values.dump());
  for (const auto& [key, value] : values.items()) {
    if (!defaults.contains(key)) {
      std::string known;
      for (const auto& [name, unused] : defaults.items()) known += (known.empty() ? "" : ", ") + name;
      throw formulation::InstanceError(field + "." + key + ": unknown field (known: " + known + ")");
    }
    defaults[key] = value;
  }
}

// Instance(ego, vehicles=(), *, horizon=20, dt=0.5, limits=None, weights=None, margins=None).
Instance FromArguments(const py::handle ego, const py::handle vehicles, const py::handle horizon, const py::handle dt,
                       const py::handle limits, const py::handle weights, const py::handle margins) {
  nlohmann::json json = formulation::InstanceToJson(Instance{});
  json["horizon"] = JsonFromPython(horizon, "horizon");
  json["dt"] = JsonFromPython(dt, "dt");
  Overlay(json["limits"], limits, "limits");
  Overlay(json["weights"], weights, "weights");
  Overlay(json["margins"], margins, "margins");
  json["ego"] = JsonFromPython(ego, "ego");
  json["vehicles"] = JsonFromPython(vehicles, "vehicles");
  return formulation::InstanceFromJson(json);
}

// Row p of the (n, H+1) matrix holds vehicle p's series (`s` or `v`).
py::array_t<double> SeriesMatrix(const Instance& in, std::vector<double> formulation::Vehicle::*series) {
  const auto rows = static_cast<py::ssize_t>(in.vehicles.size());
  const auto cols = static_cast<py::ssize_t>(in.horizon) + 1;
  py::array_t<double> out({rows, cols});
  auto view = out.mutable_unchecked<2>();
  for (py::ssize_t p = 0; p < rows; ++p)
    for (py::ssize_t j = 0; j < cols; ++j) view(p, j) = (in.vehicles[p].*series)[j];
  return out;
}

template <class T, class F>
py::array_t<T> PerVehicle(const Instance& in, F value) {
  py::array_t<T> out(static_cast<py::ssize_t>(in.vehicles.size()));
  auto view = out.template mutable_unchecked<1>();
  for (std::size_t p = 0; p < in.vehicles.size(); ++p) view(p) = value(in.vehicles[p]);
  return out;
}

py::object Section(const Instance& in, const char* name) { return PythonFromJson(formulation::InstanceToJson(in)[name]); }

}  // namespace

void BindInstance(py::module_& m) {
  py::class_<Instance>(m, "Instance", R"doc(
An overtake-miqp/1 instance (docs/formulation.md), immutable.

Instance(ego, vehicles=(), *, horizon=20, dt=0.5, limits=None, weights=None, margins=None)
  ego:      dict with s, v, lane, length
  vehicles: list of dicts with id (optional), lane, length, s and v (H+1 numbers each: lists or numpy arrays)
  limits, weights, margins: dicts overriding some of the paper's values (v_max, a_max, a_min;
            speed, lane, smooth; nominal, velocity, accel, lane)
Validated by the C++ reader: a bad field raises overtake.InstanceError naming it.
)doc")
      .def(py::init(&FromArguments), py::arg("ego"), py::arg("vehicles") = py::tuple(), py::kw_only(),
           py::arg("horizon") = 20, py::arg("dt") = 0.5, py::arg("limits") = py::none(), py::arg("weights") = py::none(),
           py::arg("margins") = py::none())
      .def_static("from_file", &formulation::ReadInstanceFile, py::arg("path"),
                  "Reads an overtake-miqp/1 file; errors name the file and the field.")
      .def_static("from_json", [](const std::string& text) { return formulation::ParseInstance(text); }, py::arg("text"),
                  "Reads overtake-miqp/1 JSON text.")
      .def_static("from_dict", [](const py::handle d) { return formulation::InstanceFromJson(JsonFromPython(d, "instance")); },
                  py::arg("d"), "Reads an overtake-miqp/1 object given as a dict (numpy arrays allowed).")
      .def("to_json", &formulation::SerializeInstance, "The overtake-miqp/1 text (pretty, lossless numbers).")
      .def("to_dict", [](const Instance& in) { return PythonFromJson(formulation::InstanceToJson(in)); },
           "The overtake-miqp/1 object as a dict; Instance.from_dict(i.to_dict()) == i.")
      .def("write", [](const Instance& in, const std::filesystem::path& path) {
             io::AtomicWriteFile(path, formulation::SerializeInstance(in) + "\n");
           }, py::arg("path"), "Writes the overtake-miqp/1 file (whole or not at all).")
      .def_readonly("horizon", &Instance::horizon, "H, steps")
      .def_readonly("dt", &Instance::dt, "Ts, s")
      .def_property_readonly("limits", [](const Instance& in) { return Section(in, "limits"); })
      .def_property_readonly("weights", [](const Instance& in) { return Section(in, "weights"); })
      .def_property_readonly("margins", [](const Instance& in) { return Section(in, "margins"); })
      .def_property_readonly("ego", [](const Instance& in) { return Section(in, "ego"); })
      .def_property_readonly("vehicles", [](const Instance& in) { return Section(in, "vehicles"); },
                             "The vehicles as a list of dicts (id, lane, length, s, v).")
      .def_property_readonly("vehicle_s", [](const Instance& in) { return SeriesMatrix(in, &formulation::Vehicle::s); },
                             "Predicted positions: an (n, H+1) float array, row p = vehicle p")
      .def_property_readonly("vehicle_v", [](const Instance& in) { return SeriesMatrix(in, &formulation::Vehicle::v); },
                             "Predicted speeds: an (n, H+1) float array")
      .def_property_readonly("vehicle_lanes",
                             [](const Instance& in) { return PerVehicle<int>(in, [](const auto& v) { return v.lane; }); },
                             "Lanes: n ints (0 own, 1 oncoming)")
      .def_property_readonly("vehicle_lengths",
                             [](const Instance& in) { return PerVehicle<double>(in, [](const auto& v) { return v.length; }); })
      .def_property_readonly("vehicle_ids", [](const Instance& in) {
        py::list ids;
        for (const auto& v : in.vehicles) ids.append(v.id);
        return ids;
      })
      .def("__eq__", [](const Instance& a, const Instance& b) {
        return formulation::SerializeInstance(a) == formulation::SerializeInstance(b);
      })
      .def("__repr__", [](const Instance& in) {
        return "Instance(horizon=" + std::to_string(in.horizon) + ", dt=" + py::repr(py::float_(in.dt)).cast<std::string>() +
               ", vehicles=" + std::to_string(in.vehicles.size()) + ")";
      })
      .def(py::pickle([](const Instance& in) { return formulation::SerializeInstance(in); },
                      [](const std::string& text) { return formulation::ParseInstance(text); }));
}

}  // namespace overtake::python
