// docs/log-format.md lists every log.csv column (LogColumnTable(), core/sim_log.cc) in backticks.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "rotorlab/core/sim_log.h"

namespace rotorlab {
namespace {

TEST(LogFormatDoc, MentionsEveryColumnWithItsUnit) {
  std::ifstream in("docs/log-format.md");  // tests run from the repository root
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  ASSERT_FALSE(doc.empty()) << "docs/log-format.md not found";
  for (const auto& column : LogColumnTable()) {
    // Table rows look like "| `name` | unit | ...".
    const std::string cell = fmt::format("| `{}` | {} |", column.name, column.unit);
    EXPECT_NE(doc.find(cell), std::string::npos) << "docs/log-format.md lacks the row for column `"
                                                 << column.name << "` (" << column.unit << ")";
  }
}

}  // namespace
}  // namespace rotorlab
