#pragma once
// report.html and the study pages (issues 6 and 17, docs/report.md): self-contained pages, inline
// CSS and inline SVG, no script and no external URL, readable at 1280 px and printable. Its tables
// are summary.md's (Table 6-style, Table 2-style, the paired differences and the per-group
// statistics), rendered from the same Markdown so that the page and summary.md can never disagree
// on a number or a PASS; the figures go under the scenario of the study they belong to; then the
// parameters of every group (its resolved scenario.yaml), the manifest, and a list of the figures
// with what was left out.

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

// gnuplot's SVG repeats element ids (every panel of a multiplot has its "gnuplot_plot_1a"): the
// second and later definitions of an id get "-2", "-3", ... so that the file is valid XML and can
// be inlined. References (#id) keep pointing at the first.
std::string UniqueSvgIds(std::string_view svg);

struct PageOptions {
  std::string viewer;  // the 3-D viewer page beside report.html ("view.html"); empty: none
};

struct ReportPage {
  std::string file;  // "report.html", "report-<study>.html"
  std::string html;
};

// The pages (issue 17, docs/report.md#the-pages): report.html — the header, contents with a link
// to every figure, summary.md's tables per study and scenario, the appendix, parameters, manifest
// and the figure list with what was left out — and one page per study beside it with that study's
// tables and its figures as inline SVG. `svgs[i]` is the SVG text of plan.figures[i] (InlineSvg).
// Every page is self-contained (inline CSS and SVG, no script, no external URL), every element id
// on a page unique, and every section ends with a link back to the contents.
std::vector<ReportPage> FormatReportPages(const Results& results, const FigurePlan& plan,
                                          const std::vector<std::string>& svgs,
                                          const PageOptions& options = {});

}  // namespace rotorlab::report
