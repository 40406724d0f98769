// Python values <-> nlohmann::json, so that an instance built in Python goes through the same
// reader (formulation::InstanceFromJson) and its validation as a file does.
#pragma once

#include <string>

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace overtake::python {

// dict (str keys) -> object, list/tuple/numpy array (via tolist()) -> array, bool, int, float
// (NaN and inf kept, for the reader to reject by field), str, None. Anything else throws
// formulation::InstanceError naming `field` ("vehicles[1].s[3]"; "instance" at the top).
nlohmann::json JsonFromPython(pybind11::handle value, const std::string& field);

// The inverse, for to_dict(): objects -> dict, arrays -> list, numbers -> int or float.
pybind11::object PythonFromJson(const nlohmann::json& json);

}  // namespace overtake::python
