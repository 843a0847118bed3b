#pragma once
// Reading the report's figure data files (`figures/<id>.dat`, Figure::data) in tests, independently
// of rotorlab/report: blocks separated by two blank lines, each opened by a "# source" comment and
// a "# column,names" comment, then comma-separated rows (no quoting: the report writes none).

#include <sstream>
#include <string>
#include <vector>

namespace rotorlab::test_support {

// "a,b,,c" -> {"a", "b", "", "c"}.
inline std::vector<std::string> CommaFields(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

struct DataBlock {
  std::string source;                // first comment
  std::vector<std::string> columns;  // second comment
  std::vector<std::vector<std::string>> rows;
};

inline std::vector<DataBlock> ParseDataBlocks(const std::string& data) {
  std::vector<DataBlock> blocks;
  std::stringstream ss(data);
  std::string line;
  int blank = 2;
  while (std::getline(ss, line)) {
    if (line.empty()) {
      ++blank;
      continue;
    }
    if (blank >= 2 && line.starts_with("# ")) {
      blocks.push_back({line.substr(2), {}, {}});
      if (std::getline(ss, line) && line.starts_with("# ")) {
        blocks.back().columns = CommaFields(line.substr(2));
      }
    } else if (!blocks.empty()) {
      blocks.back().rows.push_back(CommaFields(line));
    }
    blank = 0;
  }
  return blocks;
}

}  // namespace rotorlab::test_support
