#pragma once
// report.html (issue 6, docs/report.md): one self-contained page, inline CSS and inline SVG, no
// script and no external URL, readable at 1280 px and printable. Its tables are summary.md's
// (Table 6-style, Table 2-style, the paired differences and the per-group statistics), rendered
// from the same Markdown so that the page and summary.md can never disagree on a number or a
// PASS; the figures go under the scenario of the study they belong to; then the parameters of
// every group (its resolved scenario.yaml), the manifest, and a list of the figures with what was
// left out.

#include <string>
#include <string_view>
#include <vector>

#include "rotorlab/report/figures.h"
#include "rotorlab/report/results.h"

namespace rotorlab::report {

std::string EscapeHtml(std::string_view text);

// The Markdown that summary.md uses, as HTML: headings (#, ##, ###), paragraphs, "* " lists with
// indented continuation lines, pipe tables (with \| inside cells), `code` and **bold**.
std::string MarkdownToHtml(std::string_view markdown);

// A gnuplot SVG made fit to sit inside HTML: the XML prologue dropped, every id (and every
// reference to it) prefixed with `prefix` so that many figures share a page, and the title set.
std::string InlineSvg(std::string_view svg, std::string_view prefix, std::string_view title);

// The page. `svgs[i]` is the SVG text of plan.figures[i].
std::string FormatReportHtml(const Results& results, const FigurePlan& plan,
                             const std::vector<std::string>& svgs);

}  // namespace rotorlab::report
