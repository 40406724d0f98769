#include "python/python_json.h"

#include <cstdint>

#include "formulation/instance_io.h"

namespace py = pybind11;

namespace overtake::python {
namespace {

std::string Child(const std::string& field, const std::string& key) {
  return field == "instance" ? key : field + "." + key;
}

}  // namespace

nlohmann::json JsonFromPython(py::handle value, const std::string& field) {
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) {
    try {
      return value.cast<std::int64_t>();
    } catch (const py::cast_error&) {
      throw formulation::InstanceError(field + ": expected an integer of moderate size, got " + py::str(value).cast<std::string>());
    }
  }
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    nlohmann::json object = nlohmann::json::object();
    for (const auto& [key, item] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(key))
        throw formulation::InstanceError(field + ": expected string keys, got " + py::repr(key).cast<std::string>());
      const std::string name = key.cast<std::string>();
      object[name] = JsonFromPython(item, Child(field, name));
    }
    return object;
  }
  // numpy arrays and numpy scalars: their Python equivalents (nested lists, int, float, bool).
  if (py::hasattr(value, "tolist") && !py::isinstance<py::list>(value)) return JsonFromPython(value.attr("tolist")(), field);
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    nlohmann::json array = nlohmann::json::array();
    std::size_t i = 0;
    for (py::handle item : value) array.push_back(JsonFromPython(item, field + "[" + std::to_string(i++) + "]"));
    return array;
  }
  throw formulation::InstanceError(field + ": expected a number, string, list, array or dict, got a " +
                                   py::type::handle_of(value).attr("__name__").cast<std::string>());
}

py::object PythonFromJson(const nlohmann::json& json) {
  switch (json.type()) {
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (const auto& [key, item] : json.items()) d[py::str(key)] = PythonFromJson(item);
      return d;
    }
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& item : json) l.append(PythonFromJson(item));
      return l;
    }
    case nlohmann::json::value_t::string: return py::str(json.get<std::string>());
    case nlohmann::json::value_t::boolean: return py::bool_(json.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(json.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(json.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: return py::float_(json.get<double>());
    default: return py::none();
  }
}

}  // namespace overtake::python
