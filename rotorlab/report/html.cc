#include "rotorlab/report/html.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <set>

#include "rotorlab/control/controller_registry.h"
#include "rotorlab/report/findings_html.h"
#include "rotorlab/report/slug.h"

namespace rotorlab::report {
namespace {

using nlohmann::json;

// ------------------------------------------------------------------ Markdown

struct Block {
  enum class Kind { kH1, kH2, kH3, kParagraph, kList, kTable };
  Kind kind = Kind::kParagraph;
  std::string text;                            // a heading or a paragraph (raw Markdown)
  std::vector<std::string> items;              // list items (raw)
  std::vector<std::vector<std::string>> rows;  // table cells (raw); rows[0] is the header
};

std::vector<std::string> TableCells(std::string_view line) {
  // "| a | b \| c |": split on unescaped '|', drop the outer empty pieces, unescape.
  std::vector<std::string> cells;
  std::string cell;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
      cell += '|';
      ++i;
    } else if (line[i] == '|') {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  cells.push_back(cell);
  if (!cells.empty() && cells.front().find_first_not_of(' ') == std::string::npos) {
    cells.erase(cells.begin());
  }
  if (!cells.empty() && cells.back().find_first_not_of(' ') == std::string::npos) cells.pop_back();
  for (std::string& c : cells) {
    const std::size_t a = c.find_first_not_of(' ');
    const std::size_t b = c.find_last_not_of(' ');
    c = a == std::string::npos ? "" : c.substr(a, b - a + 1);
  }
  return cells;
}

bool IsSeparatorRow(const std::vector<std::string>& cells) {
  return !cells.empty() && std::all_of(cells.begin(), cells.end(), [](const std::string& c) {
    return !c.empty() && c.find_first_not_of("-: ") == std::string::npos;
  });
}

std::vector<Block> ParseMarkdown(std::string_view md) {
  std::vector<Block> blocks;
  Block* open = nullptr;  // the paragraph, list or table being filled
  std::size_t pos = 0;
  while (pos <= md.size()) {
    std::size_t end = md.find('\n', pos);
    if (end == std::string_view::npos) end = md.size();
    const std::string_view line = md.substr(pos, end - pos);
    pos = end + 1;
    if (line.find_first_not_of(' ') == std::string_view::npos) {
      open = nullptr;
      if (end == md.size()) break;
      continue;
    }
    const auto heading = [&](Block::Kind kind, std::size_t skip) {
      blocks.push_back(Block{kind, std::string(line.substr(skip)), {}, {}});
      open = nullptr;
    };
    if (line.starts_with("### ")) {
      heading(Block::Kind::kH3, 4);
    } else if (line.starts_with("## ")) {
      heading(Block::Kind::kH2, 3);
    } else if (line.starts_with("# ")) {
      heading(Block::Kind::kH1, 2);
    } else if (line.starts_with("|")) {
      if (open == nullptr || open->kind != Block::Kind::kTable) {
        blocks.push_back(Block{Block::Kind::kTable, "", {}, {}});
        open = &blocks.back();
      }
      std::vector<std::string> cells = TableCells(line);
      if (!IsSeparatorRow(cells)) open->rows.push_back(std::move(cells));
    } else if (line.starts_with("* ") || line.starts_with("- ")) {
      if (open == nullptr || open->kind != Block::Kind::kList) {
        blocks.push_back(Block{Block::Kind::kList, "", {}, {}});
        open = &blocks.back();
      }
      open->items.emplace_back(line.substr(2));
    } else if (open != nullptr && open->kind == Block::Kind::kList && line.starts_with("  ")) {
      open->items.back() += " " + std::string(line.substr(line.find_first_not_of(' ')));
    } else if (open != nullptr && open->kind == Block::Kind::kParagraph) {
      open->text += " " + std::string(line);
    } else {
      blocks.push_back(Block{Block::Kind::kParagraph, std::string(line), {}, {}});
      open = &blocks.back();
    }
    if (end == md.size()) break;
  }
  return blocks;
}

// `code` (any backtick run length, one space of padding trimmed) and **bold**; the rest escaped.
std::string Inline(std::string_view text) {
  std::string out;
  bool bold = false;
  for (std::size_t i = 0; i < text.size();) {
    if (text[i] == '`') {
      std::size_t n = 0;
      while (i + n < text.size() && text[i + n] == '`') ++n;
      const std::string fence(n, '`');
      std::size_t close = text.find(fence, i + n);
      while (close != std::string_view::npos && close + n < text.size() && text[close + n] == '`') {
        close = text.find(fence, close + n + 1);
      }
      if (close != std::string_view::npos) {
        std::string_view code = text.substr(i + n, close - i - n);
        if (code.size() >= 2 && code.front() == ' ' && code.back() == ' ') {
          code = code.substr(1, code.size() - 2);
        }
        out += "<code>" + EscapeHtml(code) + "</code>";
        i = close + n;
        continue;
      }
    }
    if (text.substr(i, 2) == "**") {
      out += bold ? "</strong>" : "<strong>";
      bold = !bold;
      i += 2;
      continue;
    }
    out += EscapeHtml(text.substr(i, 1));
    ++i;
  }
  if (bold) out += "</strong>";
  return out;
}

// The plain text of a heading or cell (code spans unwrapped), for ids and matching.
std::string PlainText(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c != '`' && c != '*') out += c;
  }
  return out;
}

std::vector<std::string> CodeSpans(std::string_view text) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while ((i = text.find('`', i)) != std::string_view::npos) {
    const std::size_t close = text.find('`', i + 1);
    if (close == std::string_view::npos) break;
    out.emplace_back(text.substr(i + 1, close - i - 1));
    i = close + 1;
  }
  return out;
}

std::string Slug(std::string_view text) {
  return SlugOf(text, /*keep_dots=*/true);
}

std::string CellClass(std::string_view text) {
  if (text == "PASS") return " class=\"pass\"";
  if (text == "FAIL") return " class=\"fail\"";
  if (text == "n/a" || text == "—") return " class=\"na\"";
  return "";
}

std::string RenderTable(const Block& b, std::string_view id, std::string_view css_class) {
  std::string out = fmt::format("<div class=\"table-wrap\"><table{}{}>\n",
                                id.empty() ? "" : fmt::format(" id=\"{}\"", id),
                                css_class.empty() ? "" : fmt::format(" class=\"{}\"", css_class));
  for (std::size_t r = 0; r < b.rows.size(); ++r) {
    out += r == 0 ? "<thead><tr>" : "<tr>";
    for (const std::string& cell : b.rows[r]) {
      const char* tag = r == 0 ? "th" : "td";
      out += fmt::format("<{0}{1}>{2}</{0}>", tag, r == 0 ? "" : CellClass(cell), Inline(cell));
    }
    out += r == 0 ? "</tr></thead>\n<tbody>\n" : "</tr>\n";
  }
  out += "</tbody></table></div>\n";
  return out;
}

std::string RenderBlock(const Block& b) {
  switch (b.kind) {
    case Block::Kind::kH1:
      return fmt::format("<h1>{}</h1>\n", Inline(b.text));
    case Block::Kind::kH2:
      return fmt::format("<h2>{}</h2>\n", Inline(b.text));
    case Block::Kind::kH3:
      return fmt::format("<h3>{}</h3>\n", Inline(b.text));
    case Block::Kind::kParagraph:
      return fmt::format("<p>{}</p>\n", Inline(b.text));
    case Block::Kind::kList: {
      std::string out = "<ul>\n";
      for (const std::string& item : b.items) out += fmt::format("<li>{}</li>\n", Inline(item));
      return out + "</ul>\n";
    }
    case Block::Kind::kTable:
      return RenderTable(b, "", "");
  }
  return "";
}

// ------------------------------------------------------------------ page parts

constexpr std::string_view kCss = R"css(
:root { --ink: #1d1d1f; --muted: #5b5b60; --rule: #d5d5da; --band: #f4f4f7; --accent: #1f5fa8; }
* { box-sizing: border-box; }
html { font-size: 15px; }
body { margin: 0 auto; max-width: 1240px; padding: 24px 28px 64px; color: var(--ink);
  font-family: "DejaVu Sans", "Segoe UI", Helvetica, Arial, sans-serif; line-height: 1.45;
  background: #fff; }
h1 { font-size: 1.9rem; margin: 0.2em 0 0.3em; }
h2 { font-size: 1.45rem; margin: 2.2em 0 0.5em; padding-bottom: 0.2em;
  border-bottom: 2px solid var(--rule); }
h3 { font-size: 1.15rem; margin: 1.8em 0 0.4em; }
p, li { max-width: 92ch; }
code { font-family: "DejaVu Sans Mono", Menlo, Consolas, monospace; font-size: 0.92em;
  background: var(--band); padding: 0 0.25em; border-radius: 3px; }
a { color: var(--accent); }
.lead { font-size: 1.1rem; color: var(--muted); }
dl.facts { display: grid; grid-template-columns: max-content 1fr; gap: 2px 18px; margin: 1em 0;
  font-size: 0.95rem; }
dl.facts dt { color: var(--muted); }
dl.facts dd { margin: 0; }
nav#contents { background: var(--band); padding: 10px 18px; border-radius: 6px; margin: 1.5em 0; }
nav#contents h2 { border: 0; margin: 0.3em 0; font-size: 1.1rem; }
nav#contents ol { margin: 0.3em 0 0.5em; padding-left: 1.4em; columns: 2; column-gap: 2.5em; }
.table-wrap { overflow-x: auto; margin: 0.6em 0 1em; }
table { border-collapse: collapse; font-size: 0.9rem; }
th, td { border: 1px solid var(--rule); padding: 3px 8px; text-align: left; vertical-align: top; }
thead th { background: #e9e9ee; }
tbody tr:nth-child(even) td { background: #fafafc; }
td.pass { color: #176a2c; font-weight: 600; }
td.fail { color: #a8231f; font-weight: 600; }
td.na { color: var(--muted); }
figure.fig { margin: 1.2em 0 1.8em; padding: 0; content-visibility: auto;
  contain-intrinsic-size: auto 1000px; }
figure.fig svg { display: block; width: 100%; height: auto; border: 1px solid #ececf0; }
figcaption { font-size: 0.88rem; color: var(--muted); margin-top: 0.4em; max-width: 110ch; }
figcaption b { color: var(--ink); }
.grid2 { display: grid; grid-template-columns: 1fr 1fr; gap: 0 22px; }
details { margin: 0.4em 0; border: 1px solid var(--rule); border-radius: 5px; padding: 2px 10px; }
details > summary { cursor: pointer; padding: 4px 0; }
details[open] > summary { border-bottom: 1px solid var(--rule); margin-bottom: 6px; }
pre { font-family: "DejaVu Sans Mono", Menlo, Consolas, monospace; font-size: 0.82rem;
  background: var(--band); padding: 8px 12px; overflow-x: auto; border-radius: 4px; }
.swatch { display: inline-block; width: 0.9em; height: 0.9em; border-radius: 2px;
  vertical-align: -0.1em; margin-right: 0.35em; border: 1px solid #0003; }
.legend { display: flex; flex-wrap: wrap; gap: 4px 18px; font-size: 0.9rem; margin: 0.5em 0; }
p.back { margin: 0.8em 0 0; font-size: 0.85rem; }
p.back a, p.up a { text-decoration: none; }
p.figlinks { font-size: 0.9rem; line-height: 1.7; }
p.viewer { font-size: 0.95rem; }
table.figure-map td:last-child { font-size: 0.85rem; line-height: 1.6; }
@media print {
  @page { size: A4; margin: 12mm; }
  html { font-size: 10.5pt; }
  body { max-width: none; padding: 0; }
  nav#contents { break-after: page; }
  h2, h3 { break-after: avoid; }
  figure.fig, table, details { break-inside: avoid; }
  figure.fig { content-visibility: visible; }
  figure.fig svg { border: 0; }
  a { color: inherit; text-decoration: none; }
}
)css";

std::string JsonText(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_null()) return "—";
  return v.dump();
}

// 1, 2, 3, 7 -> "1–3, 7".
std::string SeedRanges(const std::vector<std::uint64_t>& seeds) {
  std::string out;
  for (std::size_t i = 0; i < seeds.size();) {
    std::size_t j = i;
    while (j + 1 < seeds.size() && seeds[j + 1] == seeds[j] + 1) ++j;
    out += (out.empty() ? "" : ", ") +
           (j > i ? fmt::format("{}–{}", seeds[i], seeds[j]) : fmt::format("{}", seeds[i]));
    i = j + 1;
  }
  return out;
}

std::string Header(const Results& r) {
  const json& m = r.manifest;
  std::string out = fmt::format("<header id=\"top\">\n<h1>Experiment <code>{}</code></h1>\n",
                                EscapeHtml(m.value("experiment", r.summary.value("name", "?"))));
  const std::string description = r.summary.value("description", "");
  if (!description.empty())
    out += fmt::format("<p class=\"lead\">{}</p>\n", EscapeHtml(description));
  out += "<dl class=\"facts\">\n";
  const auto fact = [&](std::string_view name, const std::string& value) {
    out += fmt::format("<dt>{}</dt><dd>{}</dd>\n", name, value);
  };
  fact("status", EscapeHtml(JsonText(m.value("status", json()))));
  fact("runs",
       fmt::format("{} of {} ({} groups × {} seeds)", JsonText(m.value("runs_done", json())),
                   JsonText(m.value("runs", json())), JsonText(m.value("groups", json())),
                   r.seeds.size()));
  fact("seeds", EscapeHtml(SeedRanges(r.seeds)));
  fact("code", fmt::format("rotorlab {} (<code>{}</code>), {} {}, <code>{}</code>",
                           EscapeHtml(JsonText(m.value("rotorlab_version", json()))),
                           EscapeHtml(JsonText(m.value("git", json()))),
                           EscapeHtml(JsonText(m.value("compiler", json()))),
                           EscapeHtml(JsonText(m.value("build_type", json()))),
                           EscapeHtml(JsonText(m.value("cxx_flags", json())))));
  fact("config hash",
       fmt::format("<code>{}</code>", EscapeHtml(JsonText(m.value("config_hash", json())))));
  fact("source", EscapeHtml(JsonText(m.value("source", json()))));
  fact("ran",
       fmt::format("{} to {} on {} ({} jobs)", EscapeHtml(JsonText(m.value("started_utc", json()))),
                   EscapeHtml(JsonText(m.value("ended_utc", json()))),
                   EscapeHtml(m.contains("machine") && m["machine"].is_object()
                                  ? fmt::format("{}, {} cores, {}",
                                                JsonText(m["machine"].value("hostname", json())),
                                                JsonText(m["machine"].value("cores", json())),
                                                JsonText(m["machine"].value("os", json())))
                                  : std::string("?")),
                   EscapeHtml(JsonText(m.value("jobs", json())))));
  out += "</dl>\n</header>\n";
  return out;
}

// The controllers' swatches in the order the groups list them; `only` (when not empty) keeps the
// legend to those labels, as a study's page shows just its own controllers.
std::string ControllerLegend(const Results& r, const std::vector<std::string>& only = {}) {
  std::vector<std::string> seen;
  std::string out = "<div class=\"legend\" id=\"controller-colours\">";
  for (const GroupRun& g : r.groups) {
    if (std::find(seen.begin(), seen.end(), g.controller) != seen.end()) continue;
    if (!only.empty() && std::find(only.begin(), only.end(), g.controller) == only.end()) continue;
    seen.push_back(g.controller);
    out += fmt::format(
        "<span><span class=\"swatch\" style=\"background:{}\"></span><code>{}</code></span>",
        ControllerColour(r, g.controller), EscapeHtml(g.controller));
  }
  return out + "</div>\n";
}

std::string FigureHtml(const Figure& f, const std::string& svg, int number) {
  return fmt::format(
      "<figure class=\"fig\" id=\"fig-{0}\">\n{1}\n<figcaption><b>Figure {2}. {3}</b> {4} "
      "Data: <code>figures/{0}.dat</code> from <code>{5}</code>; <a "
      "href=\"figures/{0}.png\">PNG</a>, "
      "<a href=\"figures/{0}.svg\">SVG</a>, <a href=\"figures/{0}.pdf\">PDF</a>, <a "
      "href=\"figures/{0}.gp\">gnuplot script</a>.</figcaption>\n</figure>\n",
      EscapeHtml(f.id), svg, number, EscapeHtml(f.title), EscapeHtml(f.caption),
      EscapeHtml(f.sources));
}

std::string BackLinks(bool study_page) {
  return study_page ? "<p class=\"back\"><a href=\"#contents\">↑ contents</a> · <a "
                      "href=\"report.html#contents\">all studies (report.html)</a></p>\n"
                    : "<p class=\"back\"><a href=\"#contents\">↑ contents</a></p>\n";
}

std::string Parameters(const Results& r) {
  std::string out =
      "<section id=\"parameters\">\n<h2>Scenario and controller parameters</h2>\n"
      "<p>Every group's resolved scenario as its first seed ran it (<code>scenario.yaml</code> in "
      "the run folder: every key with the value used, so <code>rotorlab simulate</code> repeats "
      "the run exactly). The other seeds differ only in <code>seed</code>.</p>\n";
  for (const GroupRun& g : r.groups) {
    std::string what;
    if (g.params) {
      const ResolvedEstimation e = ResolveEstimation(*g.params);
      what = fmt::format(
          " — controller <code>{}</code>, observer {}, state from the {}, motor lag {}{}",
          EscapeHtml(ControllerName(g.params->controller)), ObserverKindName(e.observer.kind),
          StateSourceName(e.state_source), e.plant_motor_lag ? "on" : "off",
          e.paper_mode_applied ? ", paper mode" : "");
    }
    out += fmt::format(
        "<details id=\"params-{}\"><summary><code>{}</code> × <code>{}</code>{}</summary>\n",
        Slug(g.scenario + "." + g.controller), EscapeHtml(g.scenario), EscapeHtml(g.controller),
        what);
    if (g.scenario_yaml.empty()) {
      out += "<p>No scenario.yaml for this group.</p>\n";
    } else {
      out +=
          fmt::format("<p><code>{}</code></p>\n<pre>{}</pre>\n",
                      EscapeHtml((g.dir / "scenario.yaml").string()), EscapeHtml(g.scenario_yaml));
    }
    out += "</details>\n";
  }
  return out + BackLinks(false) + "</section>\n";
}

std::string Manifest(const Results& r) {
  std::string out =
      "<section id=\"manifest\">\n<h2>Manifest</h2>\n<p>How the results were produced "
      "(<code>manifest.json</code>; docs/experiment-output.md).</p>\n"
      "<div class=\"table-wrap\"><table id=\"manifest-table\"><thead><tr><th>key</th><th>value</th>"
      "</tr></thead><tbody>\n";
  for (const auto& [key, value] : r.manifest.items()) {
    std::string text;
    if (key == "seeds" && value.is_array()) {
      text = SeedRanges(r.seeds);
    } else if (value.is_object() || value.is_array()) {
      text = value.dump();
    } else {
      text = JsonText(value);
    }
    out += fmt::format("<tr><td><code>{}</code></td><td>{}</td></tr>\n", EscapeHtml(key),
                       EscapeHtml(text));
  }
  return out + "</tbody></table></div>\n" + BackLinks(false) + "</section>\n";
}

// The page of a study's figures, beside report.html.
std::string StudyPageFile(std::string_view study) {
  return fmt::format("report-{}.html", Slug(study));
}

std::string StudyOfSection(std::string_view section) {
  return std::string(section.substr(0, section.find('/')));
}

// A figure's short name in link lists: its kind, with the controller for a per-run figure.
std::string ShortName(const Figure& f) {
  std::string id = f.id;
  if (id.starts_with("sweep.")) return id.substr(6);
  const std::size_t last = id.rfind('.');
  const std::size_t first = id.find('.');
  if (last == std::string::npos || first == last) return id;
  const std::string kind = id.substr(last + 1);
  const std::string who = id.substr(first + 1, last - first - 1);
  const std::string section_study = StudyOfSection(f.section);
  return who == Slug(section_study) ? kind : fmt::format("{} {}", who, kind);
}

std::string FigureLinks(const FigurePlan& plan, const std::vector<std::size_t>& figures,
                        bool study_page) {
  std::string out;
  for (const std::size_t i : figures) {
    const Figure& f = plan.figures[i];
    const std::string page = study_page ? "" : StudyPageFile(StudyOfSection(f.section));
    out += fmt::format("{}<a href=\"{}#fig-{}\">{}</a>", out.empty() ? "" : " · ", page,
                       EscapeHtml(f.id), EscapeHtml(ShortName(f)));
  }
  return out;
}

std::string FigureIndex(const FigurePlan& plan) {
  std::string out =
      "<section id=\"figures\">\n<h2>Figures and what is left out</h2>\n"
      "<p>Every figure is drawn from the files in this folder (the traces of each group's first "
      "seed, <code>metrics.csv</code>, <code>summary.json</code>) by gnuplot, as PNG, SVG and PDF "
      "(vector, for LaTeX) in <code>figures/</code>, with its data file and script beside it; "
      "each study's figures are on its own page.</p>\n<ol>\n";
  for (const Figure& f : plan.figures) {
    out += fmt::format(
        "<li><a href=\"{1}#fig-{0}\">{2}</a> — <a href=\"figures/{0}.png\">PNG</a>, <a "
        "href=\"figures/{0}.svg\">SVG</a>, <a href=\"figures/{0}.pdf\">PDF</a></li>\n",
        EscapeHtml(f.id), StudyPageFile(StudyOfSection(f.section)), EscapeHtml(f.title));
  }
  out += "</ol>\n";
  if (!plan.notes.empty()) {
    out += "<h3 id=\"left-out\">Left out</h3>\n<ul id=\"figure-notes\">\n";
    for (const std::string& n : plan.notes) out += fmt::format("<li>{}</li>\n", EscapeHtml(n));
    out += "</ul>\n";
  }
  return out + BackLinks(false) + "</section>\n";
}

}  // namespace

std::string EscapeHtml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string MarkdownToHtml(std::string_view markdown) {
  std::string out;
  for (const Block& b : ParseMarkdown(markdown)) out += RenderBlock(b);
  return out;
}

std::string UniqueSvgIds(std::string_view svg) {
  std::map<std::string, int> seen;
  std::string out;
  out.reserve(svg.size() + 64);
  for (std::size_t i = 0; i < svg.size();) {
    bool done = false;
    for (const std::string_view lead : {std::string_view(" id='"), std::string_view(" id=\"")}) {
      if (svg.compare(i, lead.size(), lead) != 0) continue;
      const std::size_t a = i + lead.size();
      const std::size_t b = svg.find(lead.back(), a);
      if (b == std::string_view::npos) break;
      const std::string id(svg.substr(a, b - a));
      const int n = ++seen[id];
      out += lead;
      out += n == 1 ? id : fmt::format("{}-{}", id, n);
      i = b;
      done = true;
      break;
    }
    if (!done) out += svg[i++];
  }
  return out;
}

std::string InlineSvg(std::string_view svg_in, std::string_view prefix, std::string_view title) {
  const std::string unique = UniqueSvgIds(svg_in);
  const std::string_view svg = unique;
  const std::size_t start = svg.find("<svg");
  std::string text(start == std::string_view::npos ? svg : svg.substr(start));
  // Collect the ids, then rewrite each definition and each reference (#id in href and url()).
  std::set<std::string> ids;
  for (const char quote : {'\'', '"'}) {
    const std::string key = std::string(" id=") + quote;
    for (std::size_t i = text.find(key); i != std::string::npos; i = text.find(key, i + 1)) {
      const std::size_t a = i + key.size();
      const std::size_t b = text.find(quote, a);
      if (b != std::string::npos) ids.insert(text.substr(a, b - a));
    }
  }
  std::string out;
  out.reserve(text.size() + ids.size() * 16);
  for (std::size_t i = 0; i < text.size();) {
    bool replaced = false;
    for (const char* lead : {" id='", " id=\"", "#"}) {
      const std::string_view l(lead);
      if (text.compare(i, l.size(), l) != 0) continue;
      // The id ends at a quote or a closing parenthesis.
      const std::size_t a = i + l.size();
      const std::size_t b = text.find_first_of("'\")", a);
      if (b == std::string::npos || !ids.contains(text.substr(a, b - a))) continue;
      out += l;
      out += prefix;
      i = a;
      replaced = true;
      break;
    }
    if (!replaced) out += text[i++];
  }
  // The title gnuplot writes is "Gnuplot".
  const std::size_t t0 = out.find("<title>");
  const std::size_t t1 = out.find("</title>");
  if (t0 != std::string::npos && t1 != std::string::npos && t1 > t0) {
    out.replace(t0 + 7, t1 - t0 - 7, EscapeHtml(title));
  }
  // role="img" for screen readers; the first "<svg" is the root element.
  const std::size_t root = out.find("<svg");
  if (root != std::string::npos) out.insert(root + 4, " role=\"img\"");
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

std::vector<ReportPage> FormatReportPages(const Results& results, const FigurePlan& plan,
                                          const std::vector<std::string>& svgs,
                                          const PageOptions& options) {
  const Results& r = results;
  std::map<std::string, std::vector<std::size_t>> by_section;
  for (std::size_t i = 0; i < plan.figures.size(); ++i)
    by_section[plan.figures[i].section].push_back(i);
  std::set<std::size_t> placed;

  std::vector<std::string> study_names, study_titles;
  std::vector<std::vector<std::string>> study_controllers;
  for (const json& s : r.summary["studies"]) {
    study_names.push_back(s.value("name", ""));
    study_titles.push_back(s.value("title", ""));
    study_controllers.push_back(s.value("controllers", std::vector<std::string>{}));
  }
  // Each study's page: its part of summary.md, with its figures inline.
  std::vector<std::string> study_body(study_names.size());
  std::vector<std::vector<std::pair<std::string, std::string>>> study_contents(
      study_names.size());  // id, title
  std::vector<int> study_number(study_names.size(), 0);
  const auto viewer_link = [&](const std::string& scenario) {
    if (options.viewer.empty()) return std::string();
    return fmt::format(
        "<p class=\"viewer\"><a href=\"{}#scenario={}\">Play the flights of <code>{}</code> back "
        "in 3-D</a> (every controller's first-seed run overlaid).</p>\n",
        EscapeHtml(options.viewer), EscapeHtml(scenario), EscapeHtml(scenario));
  };
  const auto inline_figures = [&](std::size_t study, const std::string& section) {
    std::string out;
    const auto it = by_section.find(section);
    if (it == by_section.end()) return out;
    for (const std::size_t i : it->second) {
      out += FigureHtml(plan.figures[i], svgs[i], ++study_number[study]);
      study_contents[study].emplace_back("fig-" + plan.figures[i].id, plan.figures[i].title);
      placed.insert(i);
    }
    return out;
  };
  const auto linked_figures = [&](const std::string& section) {
    const auto it = by_section.find(section);
    if (it == by_section.end()) return std::string();
    return fmt::format(
        "<p class=\"figlinks\">Figures (on <a href=\"{}\">the study's page</a>): {}</p>\n",
        StudyPageFile(StudyOfSection(section)), FigureLinks(plan, it->second, false));
  };

  enum class Mode { kPreamble, kStudy, kAppendix, kOther };
  Mode mode = Mode::kPreamble;
  std::size_t study = 0;
  bool study_open = false;
  std::string scenario;
  bool scenario_open = false;
  bool intro_open = false;
  bool details_open = false;
  std::string body;
  std::vector<std::pair<std::string, std::string>> contents;  // id, title
  std::string stats_id;
  const auto emit = [&](const std::string& html) {
    body += html;
    if (mode == Mode::kStudy && study_open) study_body[study] += html;
  };
  const auto close_intro = [&] {
    if (intro_open) emit("</div>\n");
    intro_open = false;
  };
  const auto close_scenario = [&] {
    if (!scenario_open) return;
    const std::string section = study_names[study] + "/" + scenario;
    body += linked_figures(section) + BackLinks(false) + "</section>\n";
    study_body[study] += inline_figures(study, section) + BackLinks(true) + "</section>\n";
    scenario_open = false;
  };
  const auto close_details = [&] {
    if (details_open) body += "</details>\n";
    details_open = false;
  };
  const auto close_section = [&] {
    close_intro();
    close_scenario();
    close_details();
    if (study_open || mode == Mode::kAppendix || mode == Mode::kOther) {
      body += BackLinks(false) + "</section>\n";
    }
    study_open = false;
  };

  std::size_t studies_seen = 0;
  bool findings_block = false;  // inside one of summary.md's findings blocks (findings_html.h)
  for (const Block& b : ParseMarkdown(r.summary_md)) {
    // What the experiment shows, rendered from summary.json in place of its Markdown.
    if (findings_block) {
      findings_block = !(b.kind == Block::Kind::kParagraph && IsFindingsBlockEnd(b.text));
      continue;
    }
    if (b.kind == Block::Kind::kParagraph) {
      if (const std::optional<std::string> marker = FindingsMarker(b.text)) {
        // A study's block follows its heading: emit() puts it into the study-intro hook of
        // report.html and of the study's page alike.
        emit(marker->empty() ? DifferencesFromPaperHtml(r) : StudyFindingsHtml(r, *marker));
        findings_block = true;
        continue;
      }
    }
    if (b.kind == Block::Kind::kH1) continue;  // the page header says it
    if (b.kind == Block::Kind::kH2) {
      close_section();
      const std::string plain = PlainText(b.text);
      if (plain.starts_with("Appendix")) {
        mode = Mode::kAppendix;
        body += "<section id=\"appendix\">\n" + RenderBlock(b);
        contents.emplace_back("appendix", plain);
      } else if (studies_seen < study_names.size()) {
        mode = Mode::kStudy;
        study = studies_seen++;
        const std::string id = "study-" + Slug(study_names[study]);
        body += fmt::format("<section class=\"study\" id=\"{}\">\n", id) + RenderBlock(b) +
                fmt::format("<p class=\"figlinks\">Its figures: <a href=\"{}\">{}</a></p>\n",
                            StudyPageFile(study_names[study]), StudyPageFile(study_names[study]));
        contents.emplace_back(id, plain);
        study_open = true;
        // The study's introduction: summary.md's text between the study heading and its first
        // scenario (where findings about the study belong), on both pages.
        emit(
            fmt::format("<div class=\"study-intro\" id=\"intro-{}\">\n", Slug(study_names[study])));
        intro_open = true;
      } else {
        mode = Mode::kOther;
        std::string id = Slug(plain);
        for (char& c : id) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        body += fmt::format("<section id=\"{}\">\n", id) + RenderBlock(b);
        contents.emplace_back(id, plain);
      }
      continue;
    }
    if (b.kind == Block::Kind::kH3 && mode == Mode::kStudy) {
      close_intro();
      close_scenario();
      const std::vector<std::string> codes = CodeSpans(b.text);
      scenario = codes.empty() ? PlainText(b.text) : codes.front();
      const std::string id = fmt::format("study-{}-{}", Slug(study_names[study]), Slug(scenario));
      emit(fmt::format("<section class=\"scenario\" id=\"{}\">\n", id) + RenderBlock(b) +
           viewer_link(scenario));
      study_contents[study].emplace_back(id, PlainText(b.text));
      scenario_open = true;
      continue;
    }
    if (b.kind == Block::Kind::kH3 && mode == Mode::kAppendix) {
      close_details();
      const std::vector<std::string> codes = CodeSpans(b.text);
      stats_id = "stats-" + Slug(codes.size() >= 2 ? codes[0] + "." + codes[1] : PlainText(b.text));
      body +=
          fmt::format("<details id=\"{}-group\"><summary>{}</summary>\n", stats_id, Inline(b.text));
      details_open = true;
      continue;
    }
    if (b.kind == Block::Kind::kTable) {
      std::string id;
      const std::string first = b.rows.empty() || b.rows[0].empty() ? "" : b.rows[0][0];
      if (mode == Mode::kStudy && scenario_open) {
        const std::string where = Slug(study_names[study]) + "-" + Slug(scenario);
        if (first == "controller") id = "table6-" + where;
        if (first == "requirement") id = "table2-" + where;
      } else if (mode == Mode::kAppendix && details_open) {
        id = stats_id;
      }
      emit(RenderTable(b, id, id.starts_with("table2") ? "requirements" : ""));
      continue;
    }
    if (mode == Mode::kPreamble) {
      // The page header already shows the description.
      if (b.kind == Block::Kind::kParagraph && b.text == r.summary.value("description", ""))
        continue;
      if (b.kind != Block::Kind::kParagraph && b.kind != Block::Kind::kList) continue;
    }
    emit(RenderBlock(b));
  }
  close_section();

  // Figures whose section summary.md did not have (a sweep's, say) go on their study's page.
  std::vector<std::string> extra(study_names.size());
  std::string rest_links;
  for (std::size_t i = 0; i < plan.figures.size(); ++i) {
    if (placed.contains(i)) continue;
    const std::string name = StudyOfSection(plan.figures[i].section);
    const auto it = std::find(study_names.begin(), study_names.end(), name);
    const std::size_t k =
        it == study_names.end() ? 0 : static_cast<std::size_t>(it - study_names.begin());
    if (study_names.empty()) break;
    extra[k] += FigureHtml(plan.figures[i], svgs[i], ++study_number[k]);
    study_contents[k].emplace_back("fig-" + plan.figures[i].id, plan.figures[i].title);
    rest_links += fmt::format("{}<a href=\"{}#fig-{}\">{}</a>", rest_links.empty() ? "" : " · ",
                              StudyPageFile(study_names[k]), EscapeHtml(plan.figures[i].id),
                              EscapeHtml(ShortName(plan.figures[i])));
  }
  if (!rest_links.empty()) {
    body += "<section id=\"more-figures\">\n<h2>More figures</h2>\n<p class=\"figlinks\">" +
            rest_links + "</p>\n" + BackLinks(false) + "</section>\n";
    contents.emplace_back("more-figures", "More figures");
  }
  contents.emplace_back("parameters", "Scenario and controller parameters");
  contents.emplace_back("manifest", "Manifest");
  contents.emplace_back("figures", "Figures and what is left out");

  const auto head = [&](const std::string& title) {
    return fmt::format(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
        "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
        "<title>{}</title>\n<style>{}</style>\n</head>\n<body>\n",
        EscapeHtml(title), std::string(kCss) + std::string(FindingsCss()));
  };

  // report.html: the tables of every study, links to every figure, the appendix.
  std::string page =
      head(fmt::format("rotorlab report: {}", r.summary.value("name", "experiment")));
  page += Header(r);
  page += "<nav id=\"contents\">\n<h2>Contents</h2>\n<ol>\n";
  for (const auto& [id, title] : contents) {
    page += fmt::format("<li><a href=\"#{}\">{}</a></li>\n", id, EscapeHtml(title));
  }
  page += "</ol>\n";
  if (!study_names.empty()) {
    page +=
        "<table class=\"figure-map\" id=\"figure-map\"><thead><tr><th>study</th><th>page</th>"
        "<th>figures</th></tr></thead><tbody>\n";
    for (std::size_t k = 0; k < study_names.size(); ++k) {
      // The study's figures, scenario by scenario (sections in plan order).
      std::vector<std::pair<std::string, std::vector<std::size_t>>> mine;
      for (std::size_t i = 0; i < plan.figures.size(); ++i) {
        const std::string& section = plan.figures[i].section;
        if (StudyOfSection(section) != study_names[k]) continue;
        if (mine.empty() || mine.back().first != section)
          mine.emplace_back(section, std::vector<std::size_t>{});
        mine.back().second.push_back(i);
      }
      std::string links;
      for (const auto& [section, figures] : mine) {
        const std::string where = section.substr(section.find('/') + 1);
        links += fmt::format("{}{}{}", links.empty() ? "" : "<br>",
                             mine.size() > 1 ? fmt::format("<b>{}</b>: ", EscapeHtml(where)) : "",
                             FigureLinks(plan, figures, false));
      }
      page += fmt::format(
          "<tr><td><a href=\"#study-{0}\">{1}</a></td><td><a href=\"{2}\">{2}</a></td><td>{3}</td>"
          "</tr>\n",
          Slug(study_names[k]), EscapeHtml(study_names[k]), StudyPageFile(study_names[k]),
          links.empty() ? std::string("—") : links);
    }
    page += "</tbody></table>\n";
  }
  if (!options.viewer.empty()) {
    page += fmt::format(
        "<p class=\"viewer\">Play the flights back in 3-D: <a href=\"{0}\">{0}</a>.</p>\n",
        EscapeHtml(options.viewer));
  }
  page += "<p>Controller colours, the same in every figure:</p>\n" + ControllerLegend(r) +
          "</nav>\n<main>\n";
  page += body;
  page += Parameters(r) + Manifest(r) + FigureIndex(plan);
  page += "</main>\n</body>\n</html>\n";

  std::vector<ReportPage> pages;
  pages.push_back({"report.html", std::move(page)});
  for (std::size_t k = 0; k < study_names.size(); ++k) {
    std::string p = head(fmt::format("rotorlab report: {} — {}",
                                     r.summary.value("name", "experiment"), study_names[k]));
    p += fmt::format(
        "<header id=\"top\">\n<p class=\"up\"><a href=\"report.html\">← report.html</a> "
        "(experiment <code>{}</code>: every study, the statistics, the "
        "parameters)</p>\n<h1>{}</h1>\n</header>\n",
        EscapeHtml(r.summary.value("name", "experiment")), EscapeHtml(study_titles[k]));
    p += "<nav id=\"contents\">\n<h2>Contents</h2>\n<ol>\n";
    for (const auto& [id, title] : study_contents[k]) {
      p += fmt::format("<li><a href=\"#{}\">{}</a></li>\n", id, EscapeHtml(title));
    }
    p += "</ol>\n<p>Controller colours, the same in every figure:</p>\n" +
         ControllerLegend(r, study_controllers[k]) + "</nav>\n<main>\n";
    p += fmt::format("<section class=\"study\" id=\"study-{}\">\n", Slug(study_names[k]));
    if (study_body[k].empty()) {
      p += fmt::format("<div class=\"study-intro\" id=\"intro-{}\"></div>\n", Slug(study_names[k]));
    }
    p += study_body[k];
    if (!extra[k].empty()) {
      p += "<section id=\"more-figures\">\n<h2>Metrics against the grid</h2>\n" + extra[k] +
           BackLinks(true) + "</section>\n";
    }
    p += "</section>\n</main>\n</body>\n</html>\n";
    pages.push_back({StudyPageFile(study_names[k]), std::move(p)});
  }
  return pages;
}

}  // namespace rotorlab::report
