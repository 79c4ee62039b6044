#include "io/detail/beam_library.hpp"

#include <fmt/format.h>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rubdyn::bulk {
namespace {

BeamSection hollow_circle(double outer, double inner, double poisson) {
  if (!(inner < outer))
    throw std::invalid_argument(
        fmt::format("the inner radius {} must be less than the outer radius {}", inner, outer));
  const double r4 = std::pow(outer, 4) - std::pow(inner, 4);
  BeamSection s;
  s.area = std::numbers::pi * (outer * outer - inner * inner);
  s.i1 = s.i2 = std::numbers::pi * r4 / 4;
  s.torsion_constant = std::numbers::pi * r4 / 2;
  // Cowper's shear coefficient of a hollow circle (from 3-D elasticity, so it depends on ν).
  const double m2 = (inner / outer) * (inner / outer), p = (1 + m2) * (1 + m2);
  const double k = 6 * (1 + poisson) * p / ((7 + 6 * poisson) * p + (20 + 12 * poisson) * m2);
  s.shear_factor1 = s.shear_factor2 = k;
  return s;
}

BeamSection rectangle(double width_z, double height_y) {
  BeamSection s;
  s.area = width_z * height_y;
  s.i1 = width_z * std::pow(height_y, 3) / 12;
  s.i2 = height_y * std::pow(width_z, 3) / 12;
  const double b = std::max(width_z, height_y), h = std::min(width_z, height_y), r = h / b;
  s.torsion_constant = b * std::pow(h, 3) * (1.0 / 3 - 0.21 * r * (1 - std::pow(r, 4) / 12));
  s.shear_factor1 = s.shear_factor2 = 5.0 / 6;
  return s;
}

}  // namespace

std::string library_types() { return "ROD, TUBE, TUBE2 and BAR"; }

std::size_t library_dimension_count(const std::string& type) {
  if (type == "ROD") return 1;
  if (type == "TUBE" || type == "TUBE2" || type == "BAR") return 2;
  return 0;
}

BeamSection library_section(const std::string& type, std::span<const double> dims, double poisson) {
  if (dims.size() != library_dimension_count(type) || dims.empty())
    throw std::invalid_argument(fmt::format("{} takes {} dimensions, not {}", type,
                                            library_dimension_count(type), dims.size()));
  if (type == "ROD") {
    BeamSection s = hollow_circle(dims[0], 0.0, poisson);
    s.shear_factor1 = s.shear_factor2 = 0.9;  // NASTRAN's, not Cowper's 6(1+ν)/(7+6ν)
    return s;
  }
  if (type == "TUBE") return hollow_circle(dims[0], dims[1], poisson);
  if (type == "TUBE2") {
    if (!(dims[1] <= dims[0]))
      throw std::invalid_argument(
          fmt::format("the wall {} must not exceed the outer radius {}", dims[1], dims[0]));
    return hollow_circle(dims[0], dims[0] - dims[1], poisson);
  }
  return rectangle(dims[0], dims[1]);
}

}  // namespace rubdyn::bulk
