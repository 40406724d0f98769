// The package's exception types (overtake.Error and its subclasses), for the bindings that
// raise them directly rather than through a C++ exception.
#pragma once

#include <pybind11/pybind11.h>

namespace overtake::python {

// overtake.InstanceError(Error, ValueError): a rejected overtake-miqp/1 instance; the message
// is formulation::InstanceError's "<field>: expected <form>, got <found>".
PyObject* InstanceErrorType();

}  // namespace overtake::python
