// The pieces of the compiled module _rubdyn, one function per part of the API, and the few
// conversions they share. Units are the model's consistent units throughout (as in C++); the
// Python layer (python/rubdyn/) names them in its docstrings.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

#include "rubdyn/core/types.hpp"
#include "rubdyn/model/rotor_model.hpp"

namespace rubdyn::python {

namespace py = pybind11;

void bind_errors(py::module_& m);
void bind_model(py::module_& m);
void bind_study(py::module_& m);
void bind_analyses(py::module_& m);
void bind_run(py::module_& m);
void bind_sweep(py::module_& m);

/// Python holds models as shared_ptr<RotorModel> (pybind11's holders are not const); every
/// method bound on it is const, so handing out the library's shared_ptr<const …> this way never
/// lets Python change a model.
inline std::shared_ptr<RotorModel> mutable_handle(std::shared_ptr<const RotorModel> model) {
  return std::const_pointer_cast<RotorModel>(std::move(model));
}

/// A copy as a one-dimensional numpy array.
py::array_t<double> to_numpy(const std::vector<double>& values);

/// The position of node `id` in the model; ModelError naming `what` if there is none.
Index node_position(const RotorModel& model, int id, const std::string& what);
/// The user's id of the node at `position`.
int node_id(const RotorModel& model, Index position);

}  // namespace rubdyn::python
