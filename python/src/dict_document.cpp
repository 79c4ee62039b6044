#include "dict_document.hpp"

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <toml++/toml.h>

namespace rubdyn::python {
namespace py = pybind11;
namespace {

toml::table table_of(const py::dict& dict, const std::string& path);

[[noreturn]] void type_error(const std::string& path, const py::handle& value) {
  throw py::type_error(
      fmt::format("'{}': a {} cannot be given (expected a number, a boolean, a "
                  "string, a list or a dict)",
                  path, py::str(py::type::of(value).attr("__name__")).cast<std::string>()));
}

// numpy arrays and scalars become Python lists and numbers (tolist() / item()).
py::object plain(const py::handle& value) {
  if (py::isinstance<py::array>(value)) return value.attr("tolist")();
  if (!py::isinstance<py::bool_>(value) && !py::isinstance<py::int_>(value) &&
      !py::isinstance<py::float_>(value) && !py::isinstance<py::str>(value) &&
      py::hasattr(value, "item") && py::hasattr(value, "dtype"))
    return value.attr("item")();
  return py::reinterpret_borrow<py::object>(value);
}

// Where a converted value goes: the end of an array, or a key of a table (one function, not a
// template on the destination, so that nested lists do not instantiate without end).
struct Sink {
  toml::array* array = nullptr;
  toml::table* table = nullptr;
  std::string key;

  template <class V>
  void put(V&& value) const {
    if (array != nullptr)
      array->push_back(std::forward<V>(value));
    else
      table->insert_or_assign(key, std::forward<V>(value));
  }
};

void convert(const py::handle& raw, const std::string& path, const Sink& sink) {
  const py::object value = plain(raw);
  if (py::isinstance<py::bool_>(value)) {
    sink.put(value.cast<bool>());
  } else if (py::isinstance<py::int_>(value)) {
    try {
      sink.put(value.cast<std::int64_t>());
    } catch (const py::cast_error&) {
      throw py::value_error(fmt::format("'{}': the integer does not fit in 64 bits", path));
    }
  } else if (py::isinstance<py::float_>(value)) {
    sink.put(value.cast<double>());
  } else if (py::isinstance<py::str>(value)) {
    sink.put(value.cast<std::string>());
  } else if (py::isinstance<py::dict>(value)) {
    sink.put(table_of(value.cast<py::dict>(), path));
  } else if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    toml::array array;
    std::size_t i = 0;
    for (const py::handle item : value) {
      ++i;
      if (item.is_none()) throw py::type_error(fmt::format("'{}[{}]': None in a list", path, i));
      convert(item, fmt::format("{}[{}]", path, i), Sink{&array, nullptr, {}});
    }
    sink.put(std::move(array));
  } else {
    type_error(path, value);
  }
}

toml::table table_of(const py::dict& dict, const std::string& path) {
  toml::table table;
  for (const auto& [key, value] : dict) {
    if (!py::isinstance<py::str>(key))
      throw py::type_error(fmt::format("'{}': keys must be strings", path));
    const std::string name = key.cast<std::string>();
    if (value.is_none()) continue;
    const std::string here = path.empty() ? name : fmt::format("{}.{}", path, name);
    convert(value, here, Sink{nullptr, &table, name});
  }
  return table;
}

}  // namespace

TomlDocument document_from_dict(const py::dict& dict, std::string source) {
  return TomlDocument::from_table(table_of(dict, ""), std::move(source));
}

}  // namespace rubdyn::python
