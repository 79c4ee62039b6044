#include "io/detail/large_field.hpp"

#include <fmt/format.h>
#include <cmath>
#include <cstdlib>

#include "rubdyn/core/error.hpp"

namespace rubdyn::bulk {

std::string large_real(double v) {
  if (!std::isfinite(v))
    throw ModelError(fmt::format("a value {} has no NASTRAN form (it is not finite)", v));
  if (v == 0) return fmt::format("{:<16}", "0.");
  for (int digits = 15;; --digits) {
    std::string s = fmt::format("{:.{}E}", v, digits);
    const auto e = s.find('E');
    const int exponent = std::stoi(s.substr(e + 1));
    s = s.substr(0, e) + (exponent < 0 ? "-" : "+") + std::to_string(std::abs(exponent));
    if (s.size() <= 16) return fmt::format("{:<16}", s);
  }
}

std::string large_integer(long long v) { return fmt::format("{:<16d}", v); }

std::string large_text(const std::string& s) { return fmt::format("{:<16}", s); }

std::string large_card(const std::string& name, const std::vector<std::string>& fields) {
  std::string out = fmt::format("{:<8}", name + "*");
  for (std::size_t k = 0; k < fields.size(); ++k) {
    if (k > 0 && k % 4 == 0) out += "\n*       ";
    out += fields[k].empty() ? std::string(16, ' ') : fields[k];
  }
  return out + "\n";
}

}  // namespace rubdyn::bulk
