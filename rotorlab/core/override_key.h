#pragma once
// The one spelling of an override key ("dotted.key=value" in --set, --grid and experiment files):
// list indices may be written "a.0.b" or "a[0].b"; the canonical form is "a[0].b", the form the
// scenario reader names keys in. Sweeps compare keys in it, the experiment reader reports them in
// it.

#include <algorithm>
#include <string>
#include <string_view>

namespace rotorlab {

inline std::string CanonicalOverrideKey(std::string_view key) {
  std::string out;
  std::size_t start = 0;
  while (start <= key.size()) {
    std::size_t end = key.find_first_of(".[", start);
    if (end == std::string_view::npos) end = key.size();
    std::string_view part = key.substr(start, end - start);
    if (!part.empty() && part.back() == ']') part.remove_suffix(1);
    const bool index = !part.empty() && std::all_of(part.begin(), part.end(),
                                                    [](char c) { return c >= '0' && c <= '9'; });
    if (index) {
      out += '[';
      out += part;
      out += ']';
    } else {
      if (!out.empty()) out += '.';
      out += part;
    }
    start = end + 1;
  }
  return out;
}

}  // namespace rotorlab
