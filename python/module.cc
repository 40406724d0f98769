// PYBIND11_MODULE of overtake._overtake (python/CMakeLists.txt names the target).
#include "python/bindings.h"

PYBIND11_MODULE(_overtake, m) {
  m.doc() = "The C++ core of the overtake package: instances, backends, the (C1)-(C4) checker, sweep tables";
  overtake::python::BindExceptions(m);  // first: the other parts' docstrings and translators use them
  overtake::python::BindInstance(m);
  overtake::python::BindSolve(m);
  overtake::python::BindCheck(m);
  overtake::python::BindSweepTables(m);
}
