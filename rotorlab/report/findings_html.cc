#include "rotorlab/report/findings_html.h"

#include <fmt/format.h>

#include "rotorlab/io/findings_writer.h"
#include "rotorlab/report/html.h"

namespace rotorlab::report {

std::string StudyFindingsHtml(const Results& results, std::string_view name) {
  const std::string md = io::FormatStudyPreambleMarkdown(results.summary, name);
  if (md.empty()) return "";
  return fmt::format("<div class=\"findings\" id=\"findings-{}\">\n{}</div>\n", EscapeHtml(name),
                     MarkdownToHtml(md));
}

std::string DifferencesFromPaperHtml(const Results& results) {
  const std::string md = io::FormatDifferencesMarkdown(results.summary);
  if (md.empty()) return "";
  return fmt::format("<div class=\"differences\" id=\"differences-from-the-paper\">\n{}</div>\n",
                     MarkdownToHtml(md));
}

std::string_view FindingsCss() {
  return R"css(
.findings { border-left: 4px solid var(--accent); padding: 2px 0 2px 14px; margin: 0.8em 0 1.4em; }
.findings > p:first-child { margin-top: 0.3em; }
.findings p { max-width: 110ch; }
.differences li { margin: 0.35em 0; max-width: 110ch; }
)css";
}

std::optional<std::string> FindingsMarker(std::string_view paragraph) {
  if (paragraph.starts_with(io::kPreambleBegin)) {
    std::string_view rest = paragraph.substr(io::kPreambleBegin.size());
    const std::size_t end = rest.find(" -->");
    return std::string(rest.substr(0, end));
  }
  if (paragraph.starts_with(io::kDifferencesBegin)) return std::string();
  return std::nullopt;
}

bool IsFindingsBlockEnd(std::string_view paragraph) {
  return paragraph.starts_with(io::kBlockEnd);
}

}  // namespace rotorlab::report
