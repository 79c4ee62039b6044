#include "node_arguments.hpp"

#include <fmt/format.h>
#include <charconv>
#include <stdexcept>

namespace rubdyn::cli {

std::vector<std::string> split_fields(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t p = text.find(',', start);
    parts.push_back(text.substr(start, p - start));
    if (p == std::string::npos) break;
    start = p + 1;
  }
  return parts;
}

int parse_node_id(const std::string& text, const std::string& what) {
  int id = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), id);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size())
    throw std::invalid_argument(fmt::format("{}: '{}' is not a node number", what, text));
  return id;
}

Dof model_dof(const RotorModel& model, const std::string& text, const std::string& what) {
  const RotorFrame& frame = model.rotor_frame();
  if (const auto d = frame.parse_dof(text)) return *d;
  throw std::invalid_argument(fmt::format(
      "{}: '{}' is not a DOF of this model ({})", what, text,
      frame.is_skew() ? "ux', uy', uz', rx', ry', rz': its rotor axis is skew, and its DOFs "
                        "are the rotor frame's"
                      : "ux, uy, uz, rx, ry, rz"));
}

Index node_position(const RotorModel& model, int id, const std::string& what) {
  for (std::size_t i = 0; i < model.nodes().size(); ++i)
    if (model.nodes()[i].id == id) return static_cast<Index>(i);
  throw std::invalid_argument(fmt::format("{}: the model has no node {}", what, id));
}

}  // namespace rubdyn::cli
