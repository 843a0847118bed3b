// docs/log-format.md lists every log.csv column (LogColumnTable(), core/sim_log.cc) in backticks.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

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

// Issue 16: users do not have the specification the project was built from, so no user-facing
// text may cite it; every "model §N" a text cites must be a section of docs/model.md.
namespace rotorlab {
namespace {

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(ModelDoc, NoSpecReferenceLeftAndEveryModelSectionExists) {
  namespace fs = std::filesystem;
  const std::string model = ReadText("docs/model.md");
  ASSERT_FALSE(model.empty()) << "docs/model.md not found";
  std::set<std::string> sections;
  const std::regex heading(R"(^#{2,3} (\d+(?:\.\d+)?)\.? )");
  std::istringstream lines(model);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_search(line, m, heading)) sections.insert(m[1]);
  }
  EXPECT_GE(sections.size(), 40u);
  std::vector<fs::path> files = {"README.md"};
  for (const char* dir : {"docs", "experiments", "scenarios"}) {
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string ext = e.path().extension().string();
      if ((ext == ".md" || ext == ".yaml") && e.path().filename() != "model.md") {
        files.push_back(e.path());
      }
    }
  }
  files.push_back("DEVELOPERS.md");
  for (const auto& e : fs::recursive_directory_iterator("rotorlab")) {
    if (e.path().filename() == "README.md") files.push_back(e.path());
  }
  for (const auto& e : fs::directory_iterator("apps/rotorlab")) {
    if (e.path().filename() == "README.md") files.push_back(e.path());
  }
  const std::regex spec(R"(\b[Ss]pec\b)");
  const std::regex cite(R"(model(?:\.md)?\]?(?:\([^)]*\))? §(\d+(?:\.\d+)?))");
  std::size_t cites = 0;
  for (const fs::path& f : files) {
    const std::string text = ReadText(f);
    std::smatch m;
    EXPECT_FALSE(std::regex_search(text, m, spec))
        << f << " still cites the spec: ..."
        << m.prefix().str().substr(m.prefix().length() > 60 ? m.prefix().length() - 60 : 0)
        << m.str();
    for (auto it = std::sregex_iterator(text.begin(), text.end(), cite);
         it != std::sregex_iterator(); ++it) {
      ++cites;
      EXPECT_TRUE(sections.contains((*it)[1].str()))
          << f << " cites model §" << (*it)[1] << ", which docs/model.md does not have";
    }
  }
  EXPECT_GE(cites, 50u);
}

}  // namespace
}  // namespace rotorlab
