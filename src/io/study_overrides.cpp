#include "io/detail/study_overrides.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>
#include <cmath>

#include "rubdyn/core/error.hpp"

namespace rubdyn {
namespace {

std::string type_of(const toml::node& n) {
  if (n.is_table()) return "a table";
  if (n.is_array()) return "an array";
  if (n.is_string()) return "a string";
  if (n.is_boolean()) return "a boolean";
  if (n.is_number()) return "a number";
  return "a date or time";
}

// Integral values that a double holds exactly become TOML integers.
bool integral(double v) { return v == std::trunc(v) && std::abs(v) <= 9007199254740992.0; }

// Assigns the number to an existing value node in place (keeping its source position) when the
// kinds allow; returns false if the node must be replaced (an integer given a fraction).
bool assign_in_place(toml::node& n, double value) {
  if (auto* i = n.as_integer(); i != nullptr && integral(value)) {
    *i = static_cast<std::int64_t>(value);
    return true;
  }
  if (auto* f = n.as_floating_point()) {
    *f = value;
    return true;
  }
  return false;
}

[[noreturn]] void throw_path_error(std::string_view path, std::string message) {
  throw InputError({}, std::string(path), std::move(message));
}

}  // namespace

std::string set_number_at_path(toml::table& root, std::string_view path, double value) {
  if (!std::isfinite(value))
    throw_path_error(path, fmt::format("\"{}\": the value {} is not finite", path, value));
  const std::vector<KeyPathStep> steps = parse_key_path(path);
  toml::table* table = &root;
  std::string done;  // the canonical path so far
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const KeyPathStep& step = steps[s];
    const bool last = s + 1 == steps.size();
    const std::string here = done.empty() ? step.key : done + "." + step.key;
    toml::node* node = table->get(step.key);
    if (node == nullptr) {
      if (!last || step.index)
        throw_path_error(
            path,
            fmt::format(
                "\"{}\": the study has no '{}' (the tables on the way must exist in the study)",
                path, here));
      if (integral(value))
        table->insert_or_assign(step.key, static_cast<std::int64_t>(value));
      else
        table->insert_or_assign(step.key, value);
      return here;
    }
    if (toml::array* array = node->as_array()) {
      int index = 0;
      if (step.index) {
        index = *step.index;
        if (static_cast<std::size_t>(index) > array->size())
          throw_path_error(path, fmt::format("\"{}\": '{}' has {} entries, not {}", path, here,
                                             array->size(), index));
      } else if (array->size() == 1 && !last) {
        index = 1;
      } else {
        throw_path_error(
            path,
            fmt::format("\"{}\": '{}' is an array of {} entries: give the entry's index, e.g. "
                        "'{}[1]'",
                        path, here, array->size(), here));
      }
      const std::string entry = fmt::format("{}[{}]", here, index);
      toml::node& item = *array->get(static_cast<std::size_t>(index - 1));
      if (last) {
        if (!item.is_number())
          throw_path_error(
              path, fmt::format("\"{}\": '{}' is {}, not a number", path, entry, type_of(item)));
        if (!assign_in_place(item, value)) array->replace(array->cbegin() + (index - 1), value);
        return entry;
      }
      if (!item.is_table())
        throw_path_error(
            path, fmt::format("\"{}\": '{}' is {}, not a table", path, entry, type_of(item)));
      table = item.as_table();
      done = entry;
      continue;
    }
    if (step.index)
      throw_path_error(path,
                       fmt::format("\"{}\": '{}' is {}, not an array", path, here, type_of(*node)));
    if (last) {
      if (!node->is_number())
        throw_path_error(path, fmt::format("\"{}\": '{}' is {} in the study, not a number", path,
                                           here, type_of(*node)));
      if (!assign_in_place(*node, value)) table->insert_or_assign(step.key, value);
      return here;
    }
    if (!node->is_table())
      throw_path_error(path,
                       fmt::format("\"{}\": '{}' is {}, not a table", path, here, type_of(*node)));
    table = node->as_table();
    done = here;
  }
  return done;  // not reached: the last step returns
}

}  // namespace rubdyn
