// NASTRAN's large-field format, as rubdyn's deck writers use it: 16-column fields, four a line,
// '*' continuations. Private to the io library.
#pragma once

#include <string>
#include <vector>

namespace rubdyn::bulk {

/// A real in 16 columns, with as many digits as fit once the exponent is written as NASTRAN
/// allows, without its letter ("1.23456789012+5": 12 or 13 significant digits). ModelError for
/// a value that is not finite.
std::string large_real(double v);
/// An integer in 16 columns, left-justified.
std::string large_integer(long long v);
/// Text in 16 columns, left-justified.
std::string large_text(const std::string& s);
/// A card: its name and fields 1 … n (each 16 columns; empty: blank), four a line.
std::string large_card(const std::string& name, const std::vector<std::string>& fields);

}  // namespace rubdyn::bulk
