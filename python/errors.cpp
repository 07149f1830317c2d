// hydrobem's typed errors (core/error.hpp) as Python exceptions:
//   hydrobem.Error           (RuntimeError)            every hydrobem error
//   hydrobem.InputError      (Error, ValueError)       with .file, .line (0: not line-based), .field
//                                                      and .message, as the command line names them
//   hydrobem.NumericalError  (Error, ArithmeticError)  a computation that cannot go on
//   hydrobem::Cancelled      -> KeyboardInterrupt      Ctrl-C stopped a solve between frequencies
#include <Python.h>

#include "core/cancellation.hpp"
#include "core/error.hpp"
#include "python/bindings.hpp"

namespace py = pybind11;

namespace hydrobem::python {
namespace {

// New exception class hydrobem.NAME with the given bases; the module keeps the reference.
PyObject* exception_class(py::module_& module, const char* name, py::tuple bases,
                          const char* doc) {
  const std::string qualified = std::string("hydrobem.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
  if (!type) throw py::error_already_set();
  module.add_object(name, py::handle(type));
  return type;
}

// The classes made by bind_errors (a translator is a plain function: it cannot capture them).
PyObject* error_class = nullptr;
PyObject* input_error_class = nullptr;
PyObject* numerical_error_class = nullptr;

// Raises `type(what)` with the given attributes set on the instance.
void raise(PyObject* type, const char* what, const py::dict& attributes) {
  py::object instance = py::reinterpret_steal<py::object>(PyObject_CallFunction(type, "s", what));
  if (!instance) return;  // the call itself raised: that error stands
  for (const auto& [key, value] : attributes) py::setattr(instance, key, value);
  PyErr_SetObject(type, instance.ptr());
}

}  // namespace

void bind_errors(py::module_& module) {
  error_class = exception_class(module, "Error", py::make_tuple(py::handle(PyExc_RuntimeError)),
                                "Every hydrobem error.");
  input_error_class = exception_class(
      module, "InputError", py::make_tuple(py::handle(error_class), py::handle(PyExc_ValueError)),
      "Bad input: .file, .line (0 when not line-based), .field and .message say what and where.");
  numerical_error_class = exception_class(
      module, "NumericalError",
      py::make_tuple(py::handle(error_class), py::handle(PyExc_ArithmeticError)),
      "A computation that cannot go on, or a result that cannot be right, with its numbers.");
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const InputError& e) {
      py::dict attributes;
      attributes["file"] = e.file();
      attributes["line"] = e.line();
      attributes["field"] = e.field();
      attributes["message"] = e.message();
      raise(input_error_class, e.what(), attributes);
    } catch (const NumericalError& e) {
      raise(numerical_error_class, e.what(), py::dict());
    } catch (const Cancelled& e) {
      py::dict attributes;
      attributes["done"] = e.done();
      attributes["total"] = e.total();
      raise(PyExc_KeyboardInterrupt, e.what(), attributes);
    } catch (const Error& e) {
      raise(error_class, e.what(), py::dict());
    }
  });
}

}  // namespace hydrobem::python
