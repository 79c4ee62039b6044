// rubdyn's errors as Python exceptions with the same messages as the command line:
// InputError (a ValueError, with file, line, column, key and detail attributes), ModelError
// (a ValueError) and SolverError (a RuntimeError).
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "rubdyn/core/error.hpp"

namespace rubdyn::python {

void bind_errors(py::module_& m) {
  // The exception objects live as long as the module (pybind11's own pattern for them).
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<ModelError> model_error(m, "ModelError", PyExc_ValueError);
  static py::exception<SolverError> solver_error(m, "SolverError", PyExc_RuntimeError);
  input_error.doc() = "Bad input: the message names file (or source), line, column and key.";
  model_error.doc() = "A model or study that cannot be built or used.";
  solver_error.doc() = "A numerical procedure that failed (singular matrix, no convergence).";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object error = py::handle(input_error.ptr())(e.what());  // an instance, to carry
                                                                   // the location
      error.attr("file") = e.where().file;
      error.attr("line") = e.where().line;
      error.attr("column") = e.where().column;
      error.attr("key") = e.key();
      error.attr("detail") = e.detail();
      PyErr_SetObject(input_error.ptr(), error.ptr());
    } catch (const ModelError& e) {
      model_error(e.what());
    } catch (const SolverError& e) {
      solver_error(e.what());
    }
  });
}

}  // namespace rubdyn::python
