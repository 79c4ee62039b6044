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

Dof parse_dof(const std::string& text, const std::string& what) {
  for (int d = 0; d < kDofsPerNode; ++d)
    if (dof_name(static_cast<Dof>(d)) == text) return static_cast<Dof>(d);
  throw std::invalid_argument(
      fmt::format("{}: '{}' is not a DOF (ux, uy, uz, rx, ry, rz)", what, text));
}

Index node_position(const RotorModel& model, int id, const std::string& what) {
  for (std::size_t i = 0; i < model.nodes().size(); ++i)
    if (model.nodes()[i].id == id) return static_cast<Index>(i);
  throw std::invalid_argument(fmt::format("{}: the model has no node {}", what, id));
}

}  // namespace rubdyn::cli
