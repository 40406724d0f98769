// The parts of the `overtake._overtake` extension, one Bind function per file; module.cc calls
// them in order. The Python package (python/overtake/) re-exports what they define.
#pragma once

#include <pybind11/pybind11.h>

namespace overtake::python {

void BindExceptions(pybind11::module_& m);  // Error and its subclasses; C++ exceptions -> them
void BindInstance(pybind11::module_& m);    // Instance: overtake-miqp/1 from and to JSON, numpy views
void BindSolve(pybind11::module_& m);       // backends(), Solution, solve()
void BindCheck(pybind11::module_& m);       // check(), objective(), ego_positions()
void BindSweepTables(pybind11::module_& m); // the summary and seed-aggregate tables of a sweep folder

}  // namespace overtake::python
