#pragma once
// The report's rendering of what the experiment shows (issue 16): under each study's title the
// Findings paragraphs, a factorial design's effects and attribution table, the tuning table, the
// comparability table and the switching-gain warnings; and the "Differences from the paper"
// section. Generated from summary.json by the same Markdown writer as summary.md
// (io/findings_writer.h), so the page and summary.md say the same thing; html.cc calls these where
// summary.md has the matching markers (io::kPreambleBegin, io::kDifferencesBegin).

#include <optional>
#include <string>
#include <string_view>

#include "rotorlab/report/results.h"

namespace rotorlab::report {

// <div class="findings">…</div> for the study `name`; empty when summary.json has no such study or
// nothing to say (a summary.json written before findings existed).
std::string StudyFindingsHtml(const Results& results, std::string_view name);

// The list of departures from the paper, as HTML; empty without differences_from_paper.
std::string DifferencesFromPaperHtml(const Results& results);

// The CSS of the blocks above (appended to the page's style sheet).
std::string_view FindingsCss();

// If `paragraph` is one of summary.md's opening markers: the study name of a preamble marker, or
// an empty string for the differences marker (no study has an empty name); nullopt otherwise.
// IsFindingsBlockEnd: the closing marker.
std::optional<std::string> FindingsMarker(std::string_view paragraph);
bool IsFindingsBlockEnd(std::string_view paragraph);

}  // namespace rotorlab::report
