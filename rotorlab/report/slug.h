#pragma once
// Labels as parts of file names and HTML ids, one rule for every page, figure and table.

#include <string>
#include <string_view>

namespace rotorlab::report {

// Letters, digits, '-' and '_' kept, anything else '_'; with keep_dots '.' is kept too (grid keys
// in figure names such as sweep.<key>.<metric>, ids built from "scenario.controller").
inline std::string SlugOf(std::string_view text, bool keep_dots) {
  std::string out(text);
  for (char& c : out) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_' || (keep_dots && c == '.');
    if (!ok) c = '_';
  }
  return out;
}

}  // namespace rotorlab::report
