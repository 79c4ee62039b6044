// The compiled part of the Python package `rubdyn` (python/rubdyn/ wraps it).
#include "bindings.hpp"
#include "rubdyn/version.hpp"

PYBIND11_MODULE(_rubdyn, m) {
  namespace rp = rubdyn::python;
  m.doc() = "rubdyn's C++ library (the study layer), bound for Python; use the package rubdyn.";
  m.attr("__version__") = std::string(rubdyn::version());
  rp::bind_errors(m);
  rp::bind_model(m);
  rp::bind_study(m);
  rp::bind_analyses(m);
  rp::bind_run(m);
  rp::bind_sweep(m);
}
