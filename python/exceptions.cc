// Exception types of the package and the translation of the C++ errors into them. Each C++
// error keeps its message, which names the field, key or file at fault:
//   formulation::InstanceError  -> overtake.InstanceError(Error, ValueError)
//   solvers::SettingsError      -> overtake.SettingsError(Error, ValueError)  (unknown backend too)
//   config::ConfigError         -> overtake.SettingsError                      (a choice's options)
//   experiments::SweepError     -> overtake.SweepError(Error, ValueError)
#include "python/exceptions.h"

#include <exception>

#include "config/config.h"
#include "experiments/sweep/sweep_spec.h"
#include "formulation/instance_io.h"
#include "python/bindings.h"
#include "solvers/settings.h"

namespace py = pybind11;

namespace overtake::python {
namespace {

PyObject* instance_error = nullptr;
PyObject* settings_error = nullptr;
PyObject* sweep_error = nullptr;

// A new exception type overtake.<name> deriving from `bases` (a class or a tuple), added to `m`.
PyObject* AddType(py::module_& m, const char* name, const char* doc, PyObject* bases) {
  const std::string qualified = std::string("overtake.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases, nullptr);
  if (type == nullptr) throw py::error_already_set();
  m.attr(name) = py::handle(type);  // the module holds a reference; the type lives as long as it
  return type;
}

}  // namespace

PyObject* InstanceErrorType() { return instance_error; }

void BindExceptions(py::module_& m) {
  PyObject* error = AddType(m, "Error", "Base of every error the overtake package raises.", PyExc_Exception);
  const py::tuple value_bases = py::make_tuple(py::handle(error), py::handle(PyExc_ValueError));
  instance_error = AddType(m, "InstanceError",
                           "A rejected overtake-miqp/1 instance; the message names the field and the expected form.",
                           value_bases.ptr());
  settings_error = AddType(m, "SettingsError",
                           "An unknown backend, an unknown setting or a bad value; the message names solver.<backend>.<key>.",
                           value_bases.ptr());
  sweep_error = AddType(m, "SweepError", "A sweep folder or file that cannot be read; the message names the file and field.",
                        value_bases.ptr());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const formulation::InstanceError& e) {
      PyErr_SetString(instance_error, e.what());
    } catch (const solvers::SettingsError& e) {
      PyErr_SetString(settings_error, e.what());
    } catch (const config::ConfigError& e) {
      PyErr_SetString(settings_error, e.what());
    } catch (const experiments::SweepError& e) {
      PyErr_SetString(sweep_error, e.what());
    }
  });
}

}  // namespace overtake::python
