// Parses speed lists given on the command line: "3000", "0,1000,2500" or "start:stop:count".
#pragma once

#include <string>
#include <vector>

namespace rubdyn::cli {

/// Values in the unit the option names; throws std::invalid_argument with a readable message.
std::vector<double> parse_speed_list(const std::string& text);
std::vector<double> parse_number_list(const std::string& text);

}  // namespace rubdyn::cli
