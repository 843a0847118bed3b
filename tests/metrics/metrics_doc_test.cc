// docs/metrics.md lists every metric of MetricTable() (rotorlab/metrics/run_metrics.cc) in its
// table with the same unit, so summary.json readers can rely on the document.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "rotorlab/metrics/run_metrics.h"

namespace rotorlab {
namespace {

TEST(MetricsDoc, ListsEveryMetricWithItsUnit) {
  std::ifstream in("docs/metrics.md");  // tests run from the repository root
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  ASSERT_FALSE(doc.empty()) << "docs/metrics.md not found";
  for (const MetricInfo& m : MetricTable()) {
    // Table rows look like "| `name` | unit |".
    const std::string cell = fmt::format("| `{}` | {} |", m.name, m.unit);
    EXPECT_NE(doc.find(cell), std::string::npos)
        << "docs/metrics.md lacks the row for `" << m.name << "` (" << m.unit << ")";
  }
}

}  // namespace
}  // namespace rotorlab
