#include "rotorlab/report/figures.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <string_view>
#include <utility>
#include <variant>

#include "rotorlab/experiment/run_scoring.h"
#include "rotorlab/metrics/metric_options.h"
#include "rotorlab/report/figure_rules.h"
#include "rotorlab/report/slug.h"

namespace rotorlab::report {
namespace {

using nlohmann::json;

constexpr std::string_view kReference = kInk;
// The error and input axes of a tracking run fit the run after this: the take-off from the origin,
// metres off the path, would otherwise set the scale.
constexpr double kFitAfterTakeOffS = 3.0;

// ------------------------------------------------------------------ text helpers

// A label as a file name and HTML id part.
std::string Slug(std::string_view label) {
  return SlugOf(label, /*keep_dots=*/false);
}

// A gnuplot double-quoted string (noenhanced text, so only the quote and the backslash need care;
// a newline becomes gnuplot's \n, a line break in a title).
std::string Q(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  out += '"';
  return out;
}

std::string Num(double x) {
  return fmt::format("{}", x);
}

// The caption's sentence for a tracking run's fitted axis (none for a step scenario, whose axes
// show the whole run).
std::string TakeOffNote(bool step, std::string_view axis) {
  if (step) return "";
  return fmt::format(" {} fits t ≥ {} s: the take-off from the origin leaves the frame.", axis,
                     Num(kFitAfterTakeOffS));
}

std::string SeedText(std::uint64_t seed) {
  return fmt::format("seed {}", seed);
}

std::string Joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// ------------------------------------------------------------------ data files

// Builds a data file: '#' comments, one header comment per block, blocks split by two blank lines
// (gnuplot's `index`).
class DataFile {
 public:
  // Starts a block; returns its index.
  int Block(std::string_view comment, const std::vector<std::string>& columns) {
    if (blocks_ > 0) text_ += "\n\n";
    std::string header;
    for (const std::string& c : columns) header += (header.empty() ? "" : ",") + c;
    text_ += fmt::format("# {}\n# {}\n", comment, header);
    return blocks_++;
  }
  void Row(const std::vector<std::string>& fields) {
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (i > 0) text_ += ',';
      text_ += fields[i];
    }
    text_ += '\n';
  }
  std::string Take() { return std::move(text_); }

 private:
  std::string text_;
  int blocks_ = 0;
};

// The rows of a trace with t in [t0, t1].
std::vector<std::size_t> RowsBetween(const CsvTable& table, double t0, double t1) {
  std::vector<std::size_t> out;
  const std::size_t t = table.Require("t");
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const std::optional<double> v = ParseNumber(table.rows[r][t]);
    if (v && *v >= t0 - kTimeTolerance && *v <= t1 + kTimeTolerance) out.push_back(r);
  }
  return out;
}

// Copies `columns` of `table` for `rows` as one block, the text as it is in the file.
void CopyBlock(DataFile& data, std::string_view comment, const CsvTable& table,
               const std::vector<std::string>& columns, const std::vector<std::size_t>& rows) {
  std::vector<std::size_t> idx;
  for (const std::string& c : columns) idx.push_back(table.Require(c));
  data.Block(comment, columns);
  std::vector<std::string> fields(columns.size());
  for (const std::size_t r : rows) {
    for (std::size_t i = 0; i < idx.size(); ++i) fields[i] = table.rows[r][idx[i]];
    data.Row(fields);
  }
}

double Value(const CsvTable& table, std::size_t row, std::string_view column) {
  return ParseNumber(table.rows[row][table.Require(column)]).value_or(std::nan(""));
}

double LastTime(const CsvTable& table) {
  return table.rows.empty() ? 0.0 : Value(table, table.rows.size() - 1, "t");
}

// The trace's sample interval, from its own t column (io/trace_writer.h picks it from the log).
double TraceStep(const CsvTable& trace) {
  if (trace.rows.size() < 2) return 0.0;
  return (LastTime(trace) - Value(trace, 0, "t")) / static_cast<double>(trace.rows.size() - 1);
}

// "trace.csv, 10 Hz" and "100-ms" for the captions.
std::string TraceRate(const CsvTable& trace) {
  const double dt = TraceStep(trace);
  return dt > 0.0 ? fmt::format("trace.csv, {:.3g} Hz", 1.0 / dt) : std::string("trace.csv");
}
std::string BinText(const CsvTable& trace) {
  return fmt::format("{:.3g}-ms", 1000.0 * TraceStep(trace));
}

// The smallest and largest finite value of `columns` over `rows`.
std::optional<std::pair<double, double>> Extent(const CsvTable& table,
                                                const std::vector<std::size_t>& rows,
                                                const std::vector<std::string>& columns) {
  std::optional<std::pair<double, double>> e;
  for (const std::string& c : columns) {
    const std::size_t col = table.Require(c);
    for (const std::size_t r : rows) {
      const std::optional<double> v = ParseNumber(table.rows[r][col]);
      if (!v || !std::isfinite(*v)) continue;
      e = e ? std::pair{std::min(e->first, *v), std::max(e->second, *v)} : std::pair{*v, *v};
    }
  }
  return e;
}

// ------------------------------------------------------------------ gnuplot helpers

std::string Preamble() {
  return "reset\n"
         "set termoption noenhanced\n"
         "set encoding utf8\n"
         "set datafile separator \",\"\n"
         "set grid lc rgb \"#dddddd\" lw 1 dt 1\n"
         "set border lc rgb \"#333333\"\n"
         "set tics textcolor rgb \"#222222\"\n"
         "set style fill transparent solid 0.3 noborder\n";
}

std::string LineStyle(std::string_view colour, double width = 1.6) {
  return fmt::format("lc rgb {} lw {}", Q(colour), width);
}

// A dotted vertical line at the disturbance onset in every following panel, and with `label` its
// label (above the panel, or inside its top when the panel has a title; the caller unsets label 1
// after the first panel).
std::string OnsetMarks(std::optional<double> onset, bool label, bool inside = false) {
  if (!onset) return "";
  std::string s = fmt::format(
      "set arrow 1 from {0}, graph 0 to {0}, graph 1 nohead lc rgb {1} dt 3 lw 1.5 front\n",
      Num(*onset), Q(kMuted));
  if (label) {
    s += fmt::format("set label 1 {} at {}, graph {} offset 0.4,{} left front textcolor rgb {}\n",
                     Q(fmt::format("disturbance onset, t = {} s", Num(*onset))), Num(*onset),
                     inside ? "0.96" : "1", inside ? "-0.3" : "0.55", Q(kMuted));
  }
  return s;
}

// ------------------------------------------------------------------ layout in pixels

// The em of the figures' text in canvas pixels (pngcairo's 11 pt; the SVG's 14 user units and the
// PDF's 10 pt on a canvas of the same size are within a few per cent of it), for TextWidthPx.
constexpr double kFontPx = 13.5;

// A panel's box, in screen fractions.
struct Box {
  double l = 0.0, r = 1.0, b = 0.0, t = 1.0;
};

std::string At(const Box& box) {
  return fmt::format(
      "set lmargin at screen {}\nset rmargin at screen {}\nset bmargin at screen {}\nset tmargin "
      "at screen {}\n",
      Num(box.l), Num(box.r), Num(box.b), Num(box.t));
}

// Panels in rows and columns (row by row, from the top) inside the canvas less the margins, all
// in pixels: the room for tick labels, axis labels, the title and a legend is set by what they
// hold, not by the figure's size.
struct Grid {
  int rows = 1, cols = 1;
  double left_px = 100.0, right_px = 30.0, top_px = 78.0, bottom_px = 66.0;
  double hgap_px = 70.0, vgap_px = 44.0;
};

std::vector<Box> Boxes(const Figure& f, const Grid& g) {
  const double w = f.width_px, h = f.height_px;
  const double pw = (w - g.left_px - g.right_px - (g.cols - 1) * g.hgap_px) / g.cols;
  const double ph = (h - g.top_px - g.bottom_px - (g.rows - 1) * g.vgap_px) / g.rows;
  std::vector<Box> out;
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const double x0 = g.left_px + c * (pw + g.hgap_px);
      const double y0 = g.top_px + r * (ph + g.vgap_px);  // from the top
      out.push_back({x0 / w, (x0 + pw) / w, 1.0 - (y0 + ph) / h, 1.0 - y0 / h});
    }
  }
  return out;
}

// Explicit ticks on an explicit range: the labels are known, so the margin that holds them is.
struct Ticks {
  double lo = 0.0, hi = 1.0, step = 1.0;
  double label_px = 0.0;  // the widest tick label
};

Ticks MakeTicks(std::pair<double, double> range, int target = 5) {
  Ticks t{range.first, range.second, NiceStep((range.second - range.first) / target), 0.0};
  const double k0 = std::ceil(t.lo / t.step - 1e-9), k1 = std::floor(t.hi / t.step + 1e-9);
  for (double k = k0; k <= k1; k += 1.0) {
    double v = k * t.step;
    if (std::abs(v) < 1e-12 * t.step) v = 0.0;
    t.label_px = std::max(t.label_px, TextWidthPx(fmt::format("{:g}", v), kFontPx));
  }
  return t;
}

std::string YTicks(const Ticks& t) {
  return fmt::format("set yrange [{}:{}]\nset ytics {}\nset format y \"%g\"\n", Num(t.lo),
                     Num(t.hi), Num(t.step));
}

// The left margin for a column of panels whose widest tick label is `label_px`: the labels, the
// gap to the axis and a rotated y label.
double LeftMarginPx(double label_px) {
  return std::max(70.0, 1.15 * label_px + 52.0);
}

// The legend in the right margin of a figure whose panels end `right_px` from the right edge,
// its top at `top_px` from the top.
std::string KeyAt(const Figure& f, double right_px, double top_px = 78.0) {
  return fmt::format(
      "set key at screen {}, screen {} left top Left reverse samplen 2.5 spacing 1.2 width 1 "
      "box lc rgb \"#bbbbbb\" opaque\n",
      Num(1.0 - (right_px - 14.0) / f.width_px), Num(1.0 - top_px / f.height_px));
}

// The room a legend of `labels` needs right of the panels.
double LegendPx(const std::vector<std::string>& labels) {
  double widest = 0.0;
  for (const std::string& l : labels) widest = std::max(widest, TextWidthPx(l, kFontPx));
  return widest + 120.0;  // the sample, the gaps, the box and a margin to the canvas edge
}

// ------------------------------------------------------------------ the results, for the figures

struct Study {
  std::string name;
  std::string title;
  std::vector<std::string> scenarios;
  std::vector<std::string> controllers;
};

std::vector<Study> Studies(const Results& r) {
  std::vector<Study> out;
  for (const json& s : r.summary["studies"]) {
    Study st;
    st.name = s.value("name", "");
    st.title = s.value("title", "");
    for (const json& v : s.value("scenarios", json::array()))
      st.scenarios.push_back(v.get<std::string>());
    for (const json& v : s.value("controllers", json::array())) {
      st.controllers.push_back(v.get<std::string>());
    }
    out.push_back(std::move(st));
  }
  return out;
}

// A group's first-seed run with its trace (nullptr when it has none).
const GroupRun* Traced(const Results& r, const std::string& scenario,
                       const std::string& controller) {
  const GroupRun* g = r.FindGroup(scenario, controller);
  return g != nullptr && g->trace && !g->trace->rows.empty() ? g : nullptr;
}

// The scenario as its runs saw it (any group's resolved scenario; they differ only in the
// controller and its estimation).
const ScenarioParams* ScenarioOf(const Results& r, const std::string& scenario) {
  for (const GroupRun& g : r.groups) {
    if (g.scenario == scenario && g.params) return &*g.params;
  }
  return nullptr;
}

std::optional<double> MetricOfRun(const Results& r, const GroupRun& g, std::string_view metric,
                                  std::string* text = nullptr) {
  const std::vector<std::string>* row = r.MetricsRow(g.scenario, g.controller, g.seed);
  const std::optional<std::size_t> col = r.metrics.Find(metric);
  if (row == nullptr || !col) return std::nullopt;
  if (text != nullptr) *text = (*row)[*col];
  return ParseNumber((*row)[*col]);
}

// "smc" or "smc (diverged at 12.3 s)": a truncated line must not pass for a complete one.
std::string LegendLabel(const Results& r, const GroupRun& g) {
  const std::vector<std::string>* row = r.MetricsRow(g.scenario, g.controller, g.seed);
  const std::optional<std::size_t> exit = r.metrics.Find("exit_status");
  if (row != nullptr && exit && (*row)[*exit] == "diverged") {
    const std::optional<double> end = MetricOfRun(r, g, "end_time_s");
    return fmt::format("{} (diverged at {} s)", g.controller,
                       end ? fmt::format("{:.3g}", *end) : "?");
  }
  return g.controller;
}

std::string TraceSource(const GroupRun& g, std::string_view file = "trace.csv") {
  return (g.dir / std::string(file)).string();
}

std::string Sources(const std::vector<const GroupRun*>& groups,
                    std::string_view file = "trace.csv") {
  std::vector<std::string> s;
  for (const GroupRun* g : groups) s.push_back(TraceSource(*g, file));
  return Joined(s);
}

// The group among `controllers` whose run the single-run figures of a scenario show: the proposed
// controller (dlsdf, spec §15.2) when it ran, else the first; `need` filters (an observer).
template <typename Need>
const GroupRun* PickGroup(const Results& r, const std::string& scenario,
                          const std::vector<std::string>& controllers, Need need) {
  const GroupRun* first = nullptr;
  for (const std::string& c : controllers) {
    const GroupRun* g = Traced(r, scenario, c);
    if (g == nullptr || !g->params || !need(*g)) continue;
    if (IsProposedController(g->params->controller)) return g;
    if (first == nullptr) first = g;
  }
  return first;
}

// ------------------------------------------------------------------ the planner

// How a set of overlaid runs is drawn so that every one stays visible: a run whose curves another
// one lies on (Coincide, every panel) is drawn wide beneath it, and both legends say so.
struct Overlay {
  std::vector<double> width;
  std::vector<std::string> legend;
  std::string note;  // a caption sentence, empty when nothing coincides
};

class Planner {
 public:
  explicit Planner(const Results& r) : r_(r) { AssignColours(); }

  std::string Colour(const std::string& controller) const {
    const auto it = colour_.find(controller);
    return std::string(kControllerPalette[it == colour_.end() ? 0 : it->second]);
  }

  FigurePlan Plan() {
    for (const GroupRun& g : r_.groups) {
      for (const std::string& p : g.problems) {
        Note(fmt::format("{} × {}, {}: {}; its figures leave it out.", g.scenario, g.controller,
                         SeedText(g.seed), p));
      }
    }
    const bool sweep = IsSweep();
    std::set<std::string> scenario_done;
    std::set<std::pair<std::string, std::string>> group_done;
    for (const Study& st : Studies(r_)) {
      for (const std::string& scenario : st.scenarios) {
        const std::string section = st.name + "/" + scenario;
        std::vector<const GroupRun*> traced;
        for (const std::string& c : st.controllers) {
          if (const GroupRun* g = Traced(r_, scenario, c)) traced.push_back(g);
        }
        const ScenarioParams* params = ScenarioOf(r_, scenario);
        const std::optional<double> onset =
            params != nullptr ? DisturbanceOnset(*params) : std::nullopt;
        const bool step = params != nullptr &&
                          MakeRunMetricContext(*params).reference_kind == ReferenceKind::kStep;
        if (!traced.empty()) {
          if (traced.size() <= kMaxOverlaid) {
            Position(st, scenario, section, traced, onset, step);
          } else {
            ErrorNorm(st, scenario, section, traced, onset, step);
          }
          const bool velocity_plot =
              params != nullptr && (params->trajectory.Holds<CircleParams>() ||
                                    params->trajectory.Holds<DiamondParams>());
          if (velocity_plot && traced.size() <= kMaxOverlaid) {
            Velocity(st, scenario, section, traced, onset);
          }
          if (step) Step(st, scenario, section, traced);
        }
        if (sweep) {
          Note(fmt::format(
              "{} × {}: no metric bars pooled over the {} grid points (they would mix the "
              "points); the sweep figures show each metric against each grid axis.",
              st.name, scenario, SweepPoints()));
        } else {
          Bars(st, scenario, section, step, onset.has_value());
        }
        if (scenario_done.insert(scenario).second) {
          Estimator(scenario, section, onset);
          Observer(scenario, section, onset, params);
        }
        if (st.controllers.size() > kMaxOverlaid) {
          Note(fmt::format(
              "Study {} compares {} controllers on {}: its time plot shows the position error norm "
              "in one panel per controller, and it has no per-controller 3-D or input figures "
              "(the studies with at most {} controllers have them).",
              st.name, st.controllers.size(), scenario, kMaxOverlaid));
          continue;
        }
        for (const GroupRun* g : traced) {
          if (!group_done.insert({g->scenario, g->controller}).second) continue;
          if (!step) Trajectory3d(*g, section);
          Inputs(*g, section, onset, step);
        }
      }
    }
    if (sweep) SweepFigures();
    return std::move(plan_);
  }

 private:
  // One colour per controller label for the whole report, chosen so that the controllers of one
  // study differ: study by study, a controller not yet coloured takes the first palette colour
  // that no controller of that study has, preferring colours no one has yet. Labels outside every
  // study follow in group order. (20 colours; a study of more repeats them.)
  void AssignColours() {
    std::vector<std::vector<std::string>> sets;
    for (const Study& st : Studies(r_)) sets.push_back(st.controllers);
    std::vector<std::string> rest;
    for (const GroupRun& g : r_.groups) rest.push_back(g.controller);
    sets.push_back(rest);
    std::vector<int> uses(kControllerPalette.size(), 0);
    for (const std::vector<std::string>& set : sets) {
      std::set<std::size_t> taken;
      for (const std::string& c : set) {
        if (const auto it = colour_.find(c); it != colour_.end()) taken.insert(it->second);
      }
      for (const std::string& c : set) {
        if (colour_.contains(c)) continue;
        std::size_t best = 0;
        bool found = false;
        for (std::size_t i = 0; i < kControllerPalette.size(); ++i) {
          if (taken.contains(i)) continue;
          if (!found || uses[i] < uses[best]) best = i;
          found = true;
          if (uses[i] == 0) break;
        }
        if (!found) best = colour_.size() % kControllerPalette.size();
        colour_[c] = best;
        taken.insert(best);
        ++uses[best];
      }
    }
  }

  void Note(std::string text) { plan_.notes.push_back(std::move(text)); }

  Figure& Add(std::string id, std::string section) {
    // Slugs of distinct labels can coincide ("a b" and "a_b"); a number keeps the files apart.
    std::string unique = id;
    for (int k = 2; !ids_.insert(unique).second; ++k) unique = fmt::format("{}-{}", id, k);
    Figure& f = plan_.figures.emplace_back();
    f.id = std::move(unique);
    f.section = std::move(section);
    return f;
  }

  std::string ControllersTitle(const std::vector<const GroupRun*>& groups) const {
    if (groups.size() > kMaxOverlaid) return fmt::format("{} controllers", groups.size());
    std::vector<std::string> names;
    for (const GroupRun* g : groups) names.push_back(g->controller);
    return Joined(names);
  }

  // The overlay of `groups` on panels showing `columns` (spans: each panel's y span), over the
  // rows with t <= t1.
  Overlay OverlayOf(const std::vector<const GroupRun*>& groups,
                    const std::vector<std::string>& columns, const std::vector<double>& spans,
                    double t1 = 1e300) const {
    Overlay o;
    const std::size_t n = groups.size();
    o.width.assign(n, 1.6);
    std::vector<std::vector<std::vector<double>>> values(n);  // group, column, row
    for (std::size_t i = 0; i < n; ++i) {
      const CsvTable& t = *groups[i]->trace;
      const std::vector<std::size_t> rows = RowsBetween(t, -1e300, t1);
      for (const std::string& c : columns) {
        std::vector<double>& v = values[i].emplace_back();
        for (const std::size_t row : rows) v.push_back(Value(t, row, c));
      }
    }
    std::vector<int> on(n, -1);
    for (std::size_t i = 1; i < n; ++i) {
      for (std::size_t j = 0; j < i && on[i] < 0; ++j) {
        bool all = true;
        for (std::size_t c = 0; c < columns.size() && all; ++c) {
          all = Coincide(values[i][c], values[j][c], spans[c]);
        }
        if (all) on[i] = static_cast<int>(j);
      }
    }
    std::vector<std::string> pairs;
    for (std::size_t i = 0; i < n; ++i) {
      o.legend.push_back(LegendLabel(r_, *groups[i]));
      if (on[i] < 0) continue;
      const GroupRun& under = *groups[static_cast<std::size_t>(on[i])];
      o.width[static_cast<std::size_t>(on[i])] = 5.0;
      o.legend.back() += fmt::format(" (on {})", under.controller);
      pairs.push_back(fmt::format("{} and {}", under.controller, groups[i]->controller));
    }
    if (!pairs.empty()) {
      o.note = fmt::format(
          " {} coincide (within {} % of each panel's span): the first is drawn wide beneath the "
          "second, so both show.",
          Joined(pairs), Num(0.4));
    }
    return o;
  }

  // Three stacked panels, one per axis: the reference (data block `ref`, its column = the
  // group's + 3) dashed under each group's trace (block i, column `axes[a].second`). The key sits
  // on the first panel only; `xlabel_last` puts "t [s]" under the last.
  std::string OverlaidAxes(const Figure& f, int ref, const std::vector<const GroupRun*>& groups,
                           const std::array<std::pair<const char*, int>, 3>& axes,
                           const std::vector<Box>& boxes, const std::vector<Ticks>& ticks,
                           const Overlay& overlay, bool xlabel_last) const {
    std::string b;
    for (std::size_t a = 0; a < axes.size(); ++a) {
      b += At(boxes[a]) + YTicks(ticks[a]);
      if (xlabel_last && a + 1 == axes.size()) b += "set xlabel \"t [s]\"\n";
      b += fmt::format("set ylabel {}\n", Q(axes[a].first));
      b += fmt::format("plot \"{}.dat\" index {} using 1:{} with lines {} dt 2 title \"reference\"",
                       f.id, ref, axes[a].second + 3, LineStyle(kReference, 1.4));
      for (std::size_t i = 0; i < groups.size(); ++i) {
        b += fmt::format(", \\\n  \"\" index {} using 1:{} with lines {} title {}", i,
                         axes[a].second, LineStyle(Colour(groups[i]->controller), overlay.width[i]),
                         Q(overlay.legend[i]));
      }
      b += "\n";
      if (a == 0) b += "unset key\nunset label 1\n";
    }
    return b;
  }

  // The range of `columns` over every group's trace rows with t >= t0.
  static std::pair<double, double> GroupsExtent(const std::vector<const GroupRun*>& groups,
                                                const std::vector<std::string>& columns,
                                                double t0 = -1e300) {
    std::optional<std::pair<double, double>> e;
    for (const GroupRun* g : groups) {
      if (const auto x = Extent(*g->trace, RowsBetween(*g->trace, t0, 1e300), columns)) {
        e = e ? std::pair{std::min(e->first, x->first), std::max(e->second, x->second)} : *x;
      }
    }
    return e.value_or(std::pair{0.0, 1.0});
  }

  static std::vector<std::string> WithReference(std::vector<std::string> legend) {
    legend.insert(legend.begin(), "reference");
    return legend;
  }

  void Position(const Study& st, const std::string& scenario, const std::string& section,
                const std::vector<const GroupRun*>& groups, std::optional<double> onset,
                bool step) {
    Figure& f = Add(fmt::format("{}.{}.position", Slug(scenario), Slug(st.name)), section);
    f.title = fmt::format("{} — {} — {}: position against the reference", scenario,
                          ControllersTitle(groups), SeedText(groups.front()->seed));
    f.sources = Sources(groups);
    f.height_px = 1000;
    DataFile data;
    const int ref = ReferenceBlock(groups);
    for (const GroupRun* g : groups) {
      const CsvTable& t = *g->trace;
      const std::vector<std::size_t> rows = RowsBetween(t, -1e300, 1e300);
      data.Block(fmt::format("{}: {}", g->controller, TraceSource(*g)),
                 {"t", "x", "y", "z", "x_ref", "y_ref", "z_ref", "error_norm"});
      for (const std::size_t row : rows) {
        std::vector<std::string> fields;
        for (const char* c : {"t", "x", "y", "z", "x_ref", "y_ref", "z_ref"}) {
          fields.push_back(t.rows[row][t.Require(c)]);
        }
        fields.push_back(fmt::format("{:.6g}", ErrorNormAt(t, row)));
        data.Row(fields);
      }
    }
    f.data = data.Take();
    std::vector<Ticks> ticks;
    std::vector<double> spans;
    for (const char* c : {"x", "y", "z"}) {
      const auto range =
          PaddedRange(GroupsExtent(groups, {c, std::string(c) + "_ref"}), kMinPositionSpanM);
      ticks.push_back(MakeTicks(range));
      spans.push_back(range.second - range.first);
    }
    ticks.push_back(MakeTicks({0.0, ErrorTop(groups, step)}));
    const Overlay overlay = OverlayOf(groups, {"x", "y", "z"}, spans);
    f.caption = fmt::format(
        "Position x, y, z of each controller (colours) against the reference (black, dashed) and "
        "the error norm ‖p_ref − p‖, on the first seed's run; the dotted line marks the "
        "disturbance onset, the grey dashed one the deviation threshold of {} m (docs/metrics.md "
        "M8). Each position panel spans at least {} m, so that a small ripple is drawn small. The "
        "curves are samples of the run's trace ({}).{}{}",
        Num(MetricOptions{}.deviation_threshold_m), Num(kMinPositionSpanM),
        TraceRate(*groups.front()->trace), TakeOffNote(step, "The error axis"), overlay.note);
    Grid grid{4, 1};
    double widest = 0.0;
    for (const Ticks& t : ticks) widest = std::max(widest, t.label_px);
    grid.left_px = LeftMarginPx(widest);
    grid.right_px = std::max(170.0, LegendPx(WithReference(overlay.legend)));
    const std::vector<Box> boxes = Boxes(f, grid);
    std::string& b = f.body;
    b = Preamble() + fmt::format("set multiplot title {} font title_font\n", Q(f.title)) +
        KeyAt(f, grid.right_px) + OnsetMarks(onset, true);
    b += OverlaidAxes(f, ref, groups, {{{"x [m]", 2}, {"y [m]", 3}, {"z [m]", 4}}}, boxes, ticks,
                      overlay, false);
    b += At(boxes[3]) + YTicks(ticks[3]);
    b += "set xlabel \"t [s]\"\nset ylabel \"‖p_ref − p‖ [m]\"\n";
    b += ThresholdLabel();
    b += fmt::format("plot {} with lines lc rgb \"#888888\" dt 2 lw 1.2 notitle",
                     Num(MetricOptions{}.deviation_threshold_m));
    for (std::size_t i = 0; i < groups.size(); ++i) {
      b += fmt::format(", \\\n  \"{}.dat\" index {} using 1:8 with lines {} notitle", f.id, i,
                       LineStyle(Colour(groups[i]->controller), overlay.width[i]));
    }
    b += "\nunset multiplot\n";
  }

  static double ErrorNormAt(const CsvTable& t, std::size_t row) {
    const double ex = Value(t, row, "x_ref") - Value(t, row, "x");
    const double ey = Value(t, row, "y_ref") - Value(t, row, "y");
    const double ez = Value(t, row, "z_ref") - Value(t, row, "z");
    return std::sqrt(ex * ex + ey * ey + ez * ez);
  }

  std::string ThresholdLabel() const {
    return fmt::format(
        "set label 2 {} at graph 1, first {} offset 0.8,0 left front textcolor rgb "
        "\"#666666\"\n",
        Q(fmt::format("threshold {} m", Num(MetricOptions{}.deviation_threshold_m))),
        Num(MetricOptions{}.deviation_threshold_m));
  }

  // The error norm's top: its largest value after the take-off transient of a tracking run
  // (which starts metres off the path and would squash the rest), and at least past the
  // deviation threshold; a step run is shown whole.
  static double ErrorTop(const std::vector<const GroupRun*>& groups, bool step) {
    double top = 1.4 * MetricOptions{}.deviation_threshold_m;
    for (const GroupRun* g : groups) {
      const CsvTable& t = *g->trace;
      for (const std::size_t row : RowsBetween(t, step ? -1e300 : kFitAfterTakeOffS, 1e300)) {
        const double e = ErrorNormAt(t, row);
        if (std::isfinite(e)) top = std::max(top, 1.1 * e);
      }
    }
    return top;
  }

  // The block whose run is longest carries the reference (a diverged run's trace stops early).
  static int ReferenceBlock(const std::vector<const GroupRun*>& groups) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < groups.size(); ++i) {
      if (groups[i]->trace->rows.size() > groups[best]->trace->rows.size()) best = i;
    }
    return static_cast<int>(best);
  }

  // Many controllers: the error norm as small multiples, one panel per controller in its colour
  // over the others in light grey, on one shared scale.
  void ErrorNorm(const Study& st, const std::string& scenario, const std::string& section,
                 const std::vector<const GroupRun*>& groups, std::optional<double> onset,
                 bool step) {
    Figure& f = Add(fmt::format("{}.{}.error", Slug(scenario), Slug(st.name)), section);
    f.title = fmt::format("{} — {} controllers — {}: position error norm, one panel each", scenario,
                          groups.size(), SeedText(groups.front()->seed));
    f.caption = fmt::format(
        "The position error norm ‖p_ref − p‖ of each controller of study {} on the first seed's "
        "run ({}), one panel per controller (its colour) over the other controllers (light grey), "
        "all on one scale; the dotted line marks the disturbance onset, the grey dashed one the "
        "deviation threshold of {} m.{}",
        st.name, TraceRate(*groups.front()->trace), Num(MetricOptions{}.deviation_threshold_m),
        TakeOffNote(step, "The axis"));
    f.sources = Sources(groups);
    const std::size_t n = groups.size();
    const int cols = n <= 6 ? 3 : n <= 8 ? 4 : 5;
    const int rows =
        static_cast<int>((n + static_cast<std::size_t>(cols) - 1) / static_cast<std::size_t>(cols));
    f.height_px = 150 + rows * 250;
    DataFile data;
    for (const GroupRun* g : groups) {
      const CsvTable& t = *g->trace;
      data.Block(fmt::format("{}: {}", g->controller, TraceSource(*g)), {"t", "error_norm"});
      for (std::size_t row = 0; row < t.rows.size(); ++row) {
        data.Row({t.rows[row][t.Require("t")], fmt::format("{:.6g}", ErrorNormAt(t, row))});
      }
    }
    f.data = data.Take();
    const Ticks ticks = MakeTicks({0.0, ErrorTop(groups, step)});
    Grid grid{rows, cols};
    grid.left_px = LeftMarginPx(ticks.label_px);
    grid.right_px = 30.0;
    grid.top_px = 92.0;
    grid.vgap_px = 62.0;
    grid.hgap_px = 34.0;
    const std::vector<Box> boxes = Boxes(f, grid);
    std::string& b = f.body;
    b = Preamble() + fmt::format("set multiplot title {} font title_font\n", Q(f.title)) +
        "unset key\n" + OnsetMarks(onset, false) + YTicks(ticks);
    for (std::size_t i = 0; i < n; ++i) {
      const int row = static_cast<int>(i) / cols, col = static_cast<int>(i) % cols;
      b += At(boxes[i]);
      b += fmt::format("set title {} textcolor rgb {}\n", Q(LegendLabel(r_, *groups[i])),
                       Q(Colour(groups[i]->controller)));
      b += col == 0 ? "set ylabel \"‖p_ref − p‖ [m]\"\nset format y \"%g\"\n"
                    : "unset ylabel\nset format y \"\"\n";
      const bool bottom = row == rows - 1 || i + static_cast<std::size_t>(cols) >= n;
      b += bottom ? "set xlabel \"t [s]\"\nset format x \"%g\"\n"
                  : "unset xlabel\nset format x \"\"\n";
      b += fmt::format("plot {} with lines lc rgb \"#888888\" dt 2 lw 1.2",
                       Num(MetricOptions{}.deviation_threshold_m));
      for (std::size_t k = 0; k < n; ++k) {
        if (k == i) continue;
        b += fmt::format(", \\\n  \"{}.dat\" index {} using 1:2 with lines {}", f.id, k,
                         LineStyle(kContext, 1.0));
      }
      b += fmt::format(", \\\n  \"{}.dat\" index {} using 1:2 with lines {}\n", f.id, i,
                       LineStyle(Colour(groups[i]->controller), 1.8));
    }
    b += "unset multiplot\n";
  }

  void Velocity(const Study& st, const std::string& scenario, const std::string& section,
                const std::vector<const GroupRun*>& groups, std::optional<double> onset) {
    Figure& f = Add(fmt::format("{}.{}.velocity", Slug(scenario), Slug(st.name)), section);
    f.title = fmt::format("{} — {} — {}: linear velocity against the reference", scenario,
                          ControllersTitle(groups), SeedText(groups.front()->seed));
    f.sources = Sources(groups);
    f.height_px = 850;
    DataFile data;
    const std::vector<std::string> cols = {"t", "vx", "vy", "vz", "vx_ref", "vy_ref", "vz_ref"};
    for (const GroupRun* g : groups) {
      CopyBlock(data, fmt::format("{}: {}", g->controller, TraceSource(*g)), *g->trace, cols,
                RowsBetween(*g->trace, -1e300, 1e300));
    }
    f.data = data.Take();
    std::vector<Ticks> ticks;
    std::vector<double> spans;
    double widest = 0.0;
    for (const char* c : {"vx", "vy", "vz"}) {
      const auto range = PaddedRange(GroupsExtent(groups, {c, std::string(c) + "_ref"}), 0.2);
      ticks.push_back(MakeTicks(range));
      spans.push_back(range.second - range.first);
      widest = std::max(widest, ticks.back().label_px);
    }
    const Overlay overlay = OverlayOf(groups, {"vx", "vy", "vz"}, spans);
    f.caption = fmt::format(
        "Velocity v_x, v_y, v_z of each controller against the reference velocity (black, "
        "dashed), first seed ({}); the dotted line marks the disturbance onset.{}",
        TraceRate(*groups.front()->trace), overlay.note);
    const int ref = ReferenceBlock(groups);
    Grid grid{3, 1};
    grid.left_px = LeftMarginPx(widest);
    grid.right_px = std::max(170.0, LegendPx(WithReference(overlay.legend)));
    const std::vector<Box> boxes = Boxes(f, grid);
    std::string& b = f.body;
    b = Preamble() + fmt::format("set multiplot title {} font title_font\n", Q(f.title)) +
        KeyAt(f, grid.right_px) + OnsetMarks(onset, true);
    b += OverlaidAxes(f, ref, groups, {{{"v_x [m/s]", 2}, {"v_y [m/s]", 3}, {"v_z [m/s]", 4}}},
                      boxes, ticks, overlay, true);
    b += "unset multiplot\n";
  }

  // The step response per stepped axis: final value, settling band, overshoot and settling time
  // (the metrics of the same run, metrics.csv).
  void Step(const Study& st, const std::string& scenario, const std::string& section,
            const std::vector<const GroupRun*>& groups) {
    const MetricOptions options;
    const CsvTable& t0 = *groups.front()->trace;
    struct AxisStep {
      const char* axis;
      const char* ref;
      const char* overshoot;
      double start, final, delta, band;
    };
    std::vector<AxisStep> axes;
    for (const auto& [axis, ref, os] :
         std::array<std::array<const char*, 3>, 3>{{{"x", "x_ref", "overshoot_x_pct"},
                                                    {"y", "y_ref", "overshoot_y_pct"},
                                                    {"z", "z_ref", "overshoot_z_pct"}}}) {
      const double start = Value(t0, 0, axis);
      const double final = Value(t0, t0.rows.size() - 1, ref);
      const double delta = final - start;
      if (!(std::abs(delta) >= options.overshoot_min_initial_error_m)) continue;
      axes.push_back(
          {axis, ref, os, start, final, delta,
           std::max(options.settle_band_fraction * std::abs(delta), options.settle_floor_m)});
    }
    if (axes.empty()) {
      Note(fmt::format("{}: the step is below {} m on every axis; no step-response figure.",
                       scenario, Num(options.overshoot_min_initial_error_m)));
      return;
    }
    double t_end = 0.0, t_settle = 0.0;
    for (const GroupRun* g : groups) {
      t_end = std::max(t_end, LastTime(*g->trace));
      if (const std::optional<double> ts = MetricOfRun(r_, *g, "settling_time_s")) {
        t_settle = std::max(t_settle, *ts);
      }
    }
    const double t_max = std::min(t_end, std::max(10.0, std::ceil(1.5 * t_settle)));

    Figure& f = Add(fmt::format("{}.{}.step", Slug(scenario), Slug(st.name)), section);
    f.title = fmt::format("{} — {} — {}: step response", scenario, ControllersTitle(groups),
                          SeedText(groups.front()->seed));
    std::vector<std::string> stepped;
    std::vector<double> spans;
    for (const AxisStep& s : axes) {
      stepped.push_back(s.axis);
      spans.push_back(std::abs(s.delta));
    }
    const Overlay overlay = OverlayOf(groups, stepped, spans, t_max);
    f.caption = fmt::format(
        "The step response of each stepped axis for each controller, first seed ({}). Grey band: "
        "the settling band around the final value, max({} × |step|, {} m) "
        "(docs/metrics.md M5); dashed coloured line: the peak the overshoot metric "
        "overshoot_<axis>_pct of the run implies; dotted vertical line: the settling time "
        "settling_time_s (the slowest axis, so the same in every panel); the values are printed "
        "in each panel. The metrics come from the 1-kHz log (metrics.csv), the curves from the "
        "trace, so a peak can differ from its line by up to a sample.{}",
        TraceRate(t0), Num(options.settle_band_fraction), Num(options.settle_floor_m),
        overlay.note);
    f.sources = Sources(groups) + ", metrics.csv";
    f.height_px = 380 * static_cast<int>(axes.size()) + 120;
    DataFile data;
    for (const GroupRun* g : groups) {
      CopyBlock(data, fmt::format("{}: {}", g->controller, TraceSource(*g)), *g->trace,
                {"t", "x", "y", "z", "x_ref", "y_ref", "z_ref"},
                RowsBetween(*g->trace, 0.0, t_max));
    }
    // The marked metrics, as metrics.csv has them (empty: undefined).
    data.Block("metrics.csv, the same runs", {"controller", "overshoot_x_pct", "overshoot_y_pct",
                                              "overshoot_z_pct", "settling_time_s"});
    for (const GroupRun* g : groups) {
      std::vector<std::string> fields = {g->controller};
      for (const char* m :
           {"overshoot_x_pct", "overshoot_y_pct", "overshoot_z_pct", "settling_time_s"}) {
        std::string text;
        MetricOfRun(r_, *g, m, &text);
        fields.push_back(text);
      }
      data.Row(fields);
    }
    f.data = data.Take();

    std::string& b = f.body;
    Grid grid{static_cast<int>(axes.size()), 1};
    grid.right_px = std::max(170.0, LegendPx(WithReference(overlay.legend)));
    grid.vgap_px = 50.0;
    b = Preamble() + fmt::format("set multiplot title {} font title_font\n", Q(f.title)) +
        KeyAt(f, grid.right_px) + fmt::format("set xrange [0:{}]\n", Num(t_max));
    double widest = 0.0;
    std::string panels;
    int object = 10;
    for (std::size_t a = 0; a < axes.size(); ++a) {
      const AxisStep& s = axes[a];
      panels += "unset object\nunset arrow\nunset label\n";
      panels += fmt::format(
          "set object 1 rect from graph 0, first {} to graph 1, first {} fc rgb \"#d0d0d0\" "
          "fillstyle solid 0.6 noborder behind\n",
          Num(s.final - s.band), Num(s.final + s.band));
      // The y range holds the responses, the band and every overshoot level.
      std::pair<double, double> range{s.final - s.band, s.final + s.band};
      for (const GroupRun* g : groups) {
        if (const auto e = Extent(*g->trace, RowsBetween(*g->trace, 0.0, t_max), {s.axis})) {
          range = {std::min(range.first, e->first), std::max(range.second, e->second)};
        }
      }
      // The values, one line per controller in its colour, where the settled response leaves
      // room: below it for an upward step, above it for a downward one.
      const bool up = s.delta > 0;
      std::string legend;
      for (std::size_t i = 0; i < groups.size(); ++i) {
        const std::string colour = Colour(groups[i]->controller);
        const std::optional<double> os = MetricOfRun(r_, *groups[i], s.overshoot);
        const std::optional<double> ts = MetricOfRun(r_, *groups[i], "settling_time_s");
        if (os) {
          const double level = s.final + (up ? 1.0 : -1.0) * *os / 100.0 * std::abs(s.delta);
          range = {std::min(range.first, level), std::max(range.second, level)};
          panels += fmt::format(
              "set arrow {} from graph 0, first {} to graph 1, first {} nohead lc rgb {} dt 2 lw "
              "1.2 front\n",
              ++object, Num(level), Num(level), Q(colour));
        }
        if (ts) {
          panels += fmt::format(
              "set arrow {} from {}, graph 0 to {}, graph 1 nohead lc rgb {} dt 3 lw 1.5 front\n",
              ++object, Num(*ts), Num(*ts), Q(colour));
        }
        const double y = up ? 0.06 + 0.075 * static_cast<double>(groups.size() - 1 - i)
                            : 0.72 - 0.075 * static_cast<double>(i);
        panels += fmt::format(
            "set label {} {} at graph 0.985, graph {} right front textcolor rgb {}\n", ++object,
            Q(fmt::format("{}: overshoot {}, settling time {}", groups[i]->controller,
                          os ? fmt::format("{:.3g} %", *os) : std::string("n/a"),
                          ts ? fmt::format("{:.3g} s", *ts) : std::string("never"))),
            Num(y), Q(colour));
      }
      panels += fmt::format(
          "set label 2 {} at graph 0.015, first {} offset 0,{} left front textcolor rgb "
          "\"#555555\"\n",
          Q(fmt::format("settling band ±{} m", Num(s.band))),
          Num(up ? s.final - s.band : s.final + s.band), up ? "-0.8" : "0.8");
      const Ticks ticks = MakeTicks(PaddedRange(range));
      widest = std::max(widest, ticks.label_px);
      panels += fmt::format("@BOX{}@", a) + YTicks(ticks);
      if (a + 1 == axes.size()) panels += "set xlabel \"t [s]\"\n";
      panels += fmt::format("set ylabel {}\n", Q(fmt::format("{} [m]", s.axis)));
      const int col = 2 + static_cast<int>(s.axis[0] - 'x');
      panels +=
          fmt::format("plot \"{}.dat\" index 0 using 1:{} with lines {} dt 2 title \"reference\"",
                      f.id, col + 3, LineStyle(kReference, 1.4));
      for (std::size_t i = 0; i < groups.size(); ++i) {
        panels += fmt::format(", \\\n  \"\" index {} using 1:{} with lines {} title {}", i, col,
                              LineStyle(Colour(groups[i]->controller), overlay.width[i]),
                              Q(overlay.legend[i]));
      }
      panels += "\n";
      if (a == 0) panels += "unset key\n";
    }
    grid.left_px = LeftMarginPx(widest);
    const std::vector<Box> boxes = Boxes(f, grid);
    for (std::size_t a = 0; a < axes.size(); ++a) {
      const std::string mark = fmt::format("@BOX{}@", a);
      panels.replace(panels.find(mark), mark.size(), At(boxes[a]));
    }
    b += panels;
    b += "unset multiplot\n";
  }

  // Mean and 95 % interval over the seeds (summary.json) of a few metrics, one panel each. The
  // interval is drawn only where the runs differ; the title says which.
  void Bars(const Study& st, const std::string& scenario, const std::string& section, bool step,
            bool disturbed) {
    std::vector<const char*> metrics;
    if (step) {
      metrics = {"settling_time_s",           "overshoot_pct",
                 "steady_state_error_m",      "chattering_pct",
                 "control_energy_excess_pct", "rmse_pos_m"};
    } else {
      // Not max_error_m: in a run that takes off from the origin it is the initial offset, the same
      // for every controller.
      metrics = {"rmse_pos_m",
                 "steady_state_error_m",
                 "chattering_pct",
                 "control_energy_excess_pct",
                 disturbed ? "ise_pos_after_disturbance" : "ise_pos",
                 disturbed ? "deviated_time_s" : "max_tilt_rad"};
    }
    std::vector<std::string> controllers;
    for (const std::string& c : st.controllers) {
      if (r_.GroupSummary(scenario, c) != nullptr) controllers.push_back(c);
    }
    if (controllers.empty()) return;
    Figure& f = Add(fmt::format("{}.{}.metrics", Slug(scenario), Slug(st.name)), section);
    const std::size_t seeds = r_.seeds.size();
    const std::string who = controllers.size() <= kMaxOverlaid
                                ? Joined(controllers)
                                : fmt::format("{} controllers", controllers.size());
    f.sources = "summary.json";
    const bool rotate = controllers.size() > 3;
    double longest = 0.0;
    for (const std::string& c : controllers) longest = std::max(longest, TextWidthPx(c, kFontPx));
    // Rotated by 35°, a label ends at its bar and runs down to the left: its height sets the room
    // under each row of panels.
    const double label_px = rotate ? longest * 0.574 + kFontPx : kFontPx * 1.4;
    f.height_px = static_cast<int>(std::lround(2 * (250.0 + label_px) + 150.0));
    DataFile data;
    std::string panels;
    int with_spread = 0, defined = 0;
    std::vector<double> tick_px;
    for (std::size_t m = 0; m < metrics.size(); ++m) {
      const int block =
          data.Block(fmt::format("{}: mean and ci95 from summary.json", metrics[m]),
                     {"i", "controller", "mean", "ci95_low", "ci95_high", "n", "colour"});
      std::string unit, better;
      bool negative = false;
      double largest = 0.0, lowest = 0.0;
      std::vector<std::size_t> missing;
      bool spread = false;
      for (std::size_t i = 0; i < controllers.size(); ++i) {
        const json* g = r_.GroupSummary(scenario, controllers[i]);
        const json ms = g != nullptr && g->contains("metrics")
                            ? (*g)["metrics"].value(metrics[m], json())
                            : json();
        std::string mean, low, high, n = "0";
        if (ms.is_object()) {
          if (ms.contains("unit") && ms["unit"].is_string()) unit = ms["unit"].get<std::string>();
          if (ms.contains("better") && ms["better"].is_string())
            better = ms["better"].get<std::string>();
          if (ms["mean"].is_number()) {
            const double v = ms["mean"].get<double>();
            mean = Num(v);
            negative = negative || v < 0.0;
            largest = std::max(largest, v);
            lowest = std::min(lowest, v);
          }
          const auto num = [](const json& v) -> std::optional<double> {
            return v.is_number() ? std::optional<double>(v.get<double>()) : std::nullopt;
          };
          const json ci = ms.value("ci95", json());
          const bool pair = ci.is_array() && ci.size() == 2;
          const Spread sp =
              IntervalIfRunsDiffer(num(ms.value("sd", json())), pair ? num(ci[0]) : std::nullopt,
                                   pair ? num(ci[1]) : std::nullopt);
          if (sp.any()) {
            low = Num(*sp.low);
            high = Num(*sp.high);
            negative = negative || *sp.low < 0.0;
            largest = std::max(largest, *sp.high);
            lowest = std::min(lowest, *sp.low);
            spread = true;
          }
          if (ms["n"].is_number()) n = fmt::format("{}", ms["n"].get<std::size_t>());
        }
        if (mean.empty()) missing.push_back(i);
        const std::string colour = Colour(controllers[i]);
        data.Row({fmt::format("{}", i), controllers[i], mean, low, high, n,
                  fmt::format("{}", std::stoi(colour.substr(1), nullptr, 16))});
      }
      if (missing.size() < controllers.size()) ++defined;
      if (spread) ++with_spread;
      const MetricText words = DescribeMetric(metrics[m]);
      panels += fmt::format("@BOX{}@", m) + "unset label\n";
      for (const std::size_t i : missing) {
        panels += fmt::format("set label {} \"n/a\" at {}, graph 0.06 center front\n", 10 + i, i);
      }
      panels +=
          fmt::format("set title {}\nset ylabel {}\n",
                      Q(fmt::format("{}{}", words.title,
                                    better.empty() ? "" : fmt::format("\n({} is better)", better))),
                      Q(AxisLabel(words.axis, unit)));
      if (missing.size() == controllers.size()) {
        // Undefined in every run of every controller (a 10-s run has no deviation metric, say):
        // an empty panel that says so, not a plot of nothing.
        panels += "set yrange [0:1]\nset ytics 0.2\nunset xzeroaxis\nplot 1/0 notitle\n";
        tick_px.push_back(TextWidthPx("0.8", kFontPx));
        continue;
      }
      Ticks ticks;
      if (largest == 0.0 && lowest == 0.0) {
        // Zero in every run (no deviation on S2, say): bars of height 0 are invisible, so each
        // controller's panel slot says "0" (and gnuplot gets a range instead of an empty one).
        for (std::size_t i = 0; i < controllers.size(); ++i) {
          if (std::find(missing.begin(), missing.end(), i) != missing.end()) continue;
          panels += fmt::format("set label {} \"0\" at {}, graph 0.06 center front\n", 10 + i, i);
        }
        ticks = MakeTicks({0.0, 1.0});
        panels += YTicks(ticks) + "unset xzeroaxis\n";
      } else {
        const double top = BarTop(largest);
        const double bottom = negative ? -BarTop(-lowest) : 0.0;
        ticks = MakeTicks({bottom, top});
        panels += YTicks(ticks) + (negative ? "set xzeroaxis lt -1\n" : "unset xzeroaxis\n");
      }
      tick_px.push_back(ticks.label_px);
      panels += fmt::format(
          "plot \"{0}.dat\" index {1} using 1:3:7 with boxes fillstyle solid 0.85 border lc rgb "
          "\"#333333\" lc rgb variable",
          f.id, block);
      if (spread) {
        panels += fmt::format(
            ", \\\n  \"\" index {} using 1:4:(0):($5-$4) with vectors heads size screen 0.008,90 "
            "lc rgb \"#000000\" lw 1.4",
            block);
      }
      panels += "\n";
    }
    f.title = fmt::format(
        "{} — {}: metrics over {} seed{}{}", scenario, who, seeds, seeds == 1 ? "" : "s",
        with_spread == 0 ? (seeds > 1 ? " (identical runs: one value each, no interval)" : "")
        : with_spread == defined ? " (mean and 95 % CI)"
                                 : " (mean; 95 % CI where the runs differ)");
    f.caption = fmt::format(
        "Bars: the mean over the seeds of each metric (summary.json); whiskers: its 95 % "
        "confidence interval (Student t), drawn only where the runs differ — {}; \"n/a\": "
        "undefined in every run. Diverged runs are left out of the statistics (see the failure "
        "rate in the table).",
        with_spread == 0         ? "here no metric differs between the seeds, so there is none"
        : with_spread == defined ? "here every metric has one"
                                 : "a panel without whiskers has identical runs");
    Grid grid{2, 3};
    double widest = 0.0;
    for (const double w : tick_px) widest = std::max(widest, w);
    grid.left_px = LeftMarginPx(widest);
    grid.hgap_px = LeftMarginPx(widest) + 10.0;
    grid.right_px = rotate ? 20.0 : 20.0;
    grid.top_px = 118.0;
    grid.vgap_px = label_px + 88.0;
    grid.bottom_px = label_px + 16.0;
    const std::vector<Box> boxes = Boxes(f, grid);
    for (std::size_t m = 0; m < metrics.size(); ++m) {
      const std::string mark = fmt::format("@BOX{}@", m);
      panels.replace(panels.find(mark), mark.size(), At(boxes[m]));
    }
    std::string xtics;
    for (std::size_t i = 0; i < controllers.size(); ++i) {
      xtics += fmt::format("{}{} {}", i == 0 ? "" : ", ", Q(controllers[i]), i);
    }
    std::string& b = f.body;
    b = Preamble() + fmt::format("set multiplot title {} font title_font\n", Q(f.title)) +
        "unset key\nset boxwidth 0.65\nset grid noxtics ytics\n" +
        fmt::format("set xrange [-0.6:{}]\n", Num(static_cast<double>(controllers.size()) - 0.4)) +
        fmt::format("set xtics ({}) {}\n", xtics,
                    rotate ? "rotate by 35 right offset 0.6,-0.3" : "") +
        panels + "unset multiplot\n";
    f.data = data.Take();
  }

  // Fig. 22: true, GPS and estimated z and v_z, the whole run and a 5-s zoom.
  void Estimator(const std::string& scenario, const std::string& section,
                 std::optional<double> onset) {
    std::vector<std::string> controllers;
    for (const GroupRun& g : r_.groups) {
      if (g.scenario == scenario) controllers.push_back(g.controller);
    }
    const GroupRun* g = PickGroup(r_, scenario, controllers, [](const GroupRun& run) {
      return ResolveEstimation(*run.params).state_source == StateSource::kEstimator;
    });
    if (g == nullptr)
      g = PickGroup(r_, scenario, controllers, [](const GroupRun&) { return true; });
    if (g == nullptr) return;
    const CsvTable& t = *g->trace;
    // Noise-free sensors give an estimate that the figure cannot tell from the truth: it would
    // show one line. Drawn only when the estimate or the fixes leave the true line by more than
    // half a per cent of the panel's span somewhere.
    const std::vector<std::size_t> all = RowsBetween(t, -1e300, 1e300);
    const auto span_of = [&](std::vector<std::string> cols) {
      const auto e = Extent(t, all, cols);
      return e ? e->second - e->first : 0.0;
    };
    const double span_z = span_of({"z", "gps_z", "z_hat"}), span_v = span_of({"vz", "vz_hat"});
    double dz = 0.0, dv = 0.0;
    for (const std::size_t row : all) {
      const double z = Value(t, row, "z"), vz = Value(t, row, "vz");
      for (const char* c : {"z_hat", "gps_z"}) {
        const double d = std::abs(Value(t, row, c) - z);
        if (std::isfinite(d)) dz = std::max(dz, d);
      }
      const double d = std::abs(Value(t, row, "vz_hat") - vz);
      if (std::isfinite(d)) dv = std::max(dv, d);
    }
    if (!(dz > 0.005 * span_z) && !(dv > 0.005 * span_v)) {
      Note(fmt::format(
          "{} × {}, {}: no position-estimator figure: the estimate and the GPS fixes stay within "
          "{:.2g} m and {:.2g} m/s of the true z and v_z (under 0.5 % of the axes; noise-free "
          "sensors), so it would show one line.",
          scenario, g->controller, SeedText(g->seed), dz, dv));
      return;
    }
    const double end = LastTime(t);
    double zoom0 = onset ? *onset : 0.5 * end;
    if (g->window && !g->window->rows.empty()) zoom0 = Value(*g->window, 0, "t");
    zoom0 = std::max(0.0, std::min(zoom0, end - 5.0));
    const double zoom1 = std::min(end, zoom0 + 5.0);

    Figure& f = Add(fmt::format("{}.{}.estimator", Slug(scenario), Slug(g->controller)), section);
    f.title = fmt::format("{} × {}, {}: position estimator, z axis", scenario, g->controller,
                          SeedText(g->seed));
    f.caption = fmt::format(
        "The position estimator (docs/model.md §9) on the z axis: the true z and v_z (black), the "
        "last GPS "
        "fix (grey steps, held between the 10-Hz fixes) and the estimate (colour of {}), the whole "
        "run on the left and {}–{} s on the right ({}).",
        g->controller, Num(zoom0), Num(zoom1), TraceRate(t));
    f.sources = TraceSource(*g);
    f.height_px = 760;
    DataFile data;
    const std::vector<std::string> cols = {"t", "z", "gps_z", "z_hat", "vz", "vz_hat"};
    CopyBlock(data, fmt::format("{}: {}", g->controller, TraceSource(*g)), t, cols,
              RowsBetween(t, -1e300, 1e300));
    f.data = data.Take();
    const std::string colour = Colour(g->controller);
    std::string& b = f.body;
    const std::vector<std::string> legend = {"GPS fix (held)", "true", "estimate"};
    Grid grid{2, 2};
    std::array<Ticks, 4> ticks;
    double widest = 0.0;
    for (int panel = 0; panel < 4; ++panel) {
      const bool zoom = panel % 2 == 1;
      const bool velocity = panel >= 2;
      const std::vector<std::size_t> rows = zoom ? RowsBetween(t, zoom0, zoom1) : all;
      const auto e = Extent(t, rows,
                            velocity ? std::vector<std::string>{"vz", "vz_hat"}
                                     : std::vector<std::string>{"z", "gps_z", "z_hat"});
      ticks[panel] = MakeTicks(PaddedRange(e.value_or(std::pair{0.0, 1.0}), 0.1));
      widest = std::max(widest, ticks[panel].label_px);
    }
    grid.left_px = LeftMarginPx(widest);
    grid.hgap_px = LeftMarginPx(widest) + 10.0;
    grid.right_px = std::max(170.0, LegendPx(legend));
    const std::vector<Box> boxes = Boxes(f, grid);
    b = Preamble() + fmt::format("set multiplot title {} font title_font\n", Q(f.title)) +
        KeyAt(f, grid.right_px);
    for (int panel = 0; panel < 4; ++panel) {
      const bool zoom = panel % 2 == 1;
      const bool velocity = panel >= 2;
      b += At(boxes[panel]) + YTicks(ticks[panel]);
      b +=
          zoom ? fmt::format("set xrange [{}:{}]\n", Num(zoom0), Num(zoom1)) : "set xrange [*:*]\n";
      b += zoom ? "unset arrow 1\nunset label 1\n" : OnsetMarks(onset, panel == 0, true);
      if (!zoom) {
        b += fmt::format(
            "set object 5 rect from {}, graph 0 to {}, graph 1 fc rgb \"#fff1c1\" fillstyle solid "
            "1.0 noborder behind\n",
            Num(zoom0), Num(zoom1));
      } else {
        b += "unset object 5\n";
      }
      b += velocity ? "set xlabel \"t [s]\"\n" : "unset xlabel\n";
      b += velocity ? "set ylabel \"v_z [m/s]\"\n" : "set ylabel \"z [m]\"\n";
      b += velocity ? std::string("unset title\n")
                    : fmt::format("set title {}\n",
                                  Q(zoom ? fmt::format("zoom {}–{} s", Num(zoom0), Num(zoom1))
                                         : std::string("whole run")));
      if (velocity) {
        b += fmt::format(
            "plot \"{0}.dat\" using 1:5 with lines {1} notitle, \"\" using 1:6 with lines {2} "
            "notitle\n",
            f.id, LineStyle(kReference, 1.2), LineStyle(colour, 1.4));
      } else {
        b += fmt::format(
            "plot \"{0}.dat\" using 1:3 with steps lc rgb \"#9a9a9a\" lw 1.2 title \"GPS fix "
            "(held)\", \"\" using 1:2 with lines {1} title \"true\", \"\" using 1:4 with lines {2} "
            "title \"estimate\"\n",
            f.id, LineStyle(kReference, 1.2), LineStyle(colour, 1.4));
      }
      if (panel == 0) b += "unset key\n";
    }
    b += "unset multiplot\n";
  }

  // Fig. 23: true and estimated lumped disturbance per channel (bin means). A channel whose true
  // d is zero throughout (a scenario with translational disturbances only, say) would show only
  // the estimator's noise over a flat line: its panel is left out and the caption says so.
  void Observer(const std::string& scenario, const std::string& section,
                std::optional<double> onset, const ScenarioParams* params) {
    if (params == nullptr) return;
    if (params->disturbances.empty()) {
      Note(fmt::format("{} has no disturbance: no disturbance-observer figure.", scenario));
      return;
    }
    std::vector<std::string> controllers;
    for (const GroupRun& g : r_.groups) {
      if (g.scenario == scenario) controllers.push_back(g.controller);
    }
    const GroupRun* g = PickGroup(r_, scenario, controllers, [](const GroupRun& run) {
      return ResolveEstimation(*run.params).observer.kind != ObserverKind::kNone;
    });
    if (g == nullptr) {
      Note(fmt::format("No controller with a disturbance observer ran on {}: no observer figure.",
                       scenario));
      return;
    }
    struct Channel {
      const char* name;
      const char* label;
      const char* symbol;
    };
    const std::array<Channel, 6> all = {{{"x", "d_x [m/s²]", "x"},
                                         {"y", "d_y [m/s²]", "y"},
                                         {"z", "d_z [m/s²]", "z"},
                                         {"phi", "d_φ [rad/s²]", "φ"},
                                         {"theta", "d_θ [rad/s²]", "θ"},
                                         {"psi", "d_ψ [rad/s²]", "ψ"}}};
    const std::vector<std::size_t> rows = RowsBetween(*g->trace, -1e300, 1e300);
    std::vector<Channel> shown;
    std::vector<std::string> zero;
    for (const Channel& c : all) {
      const auto e = Extent(*g->trace, rows, {fmt::format("d_{}_mean", c.name)});
      const bool flat = !e || (e->first == 0.0 && e->second == 0.0);
      if (flat) {
        zero.push_back(c.symbol);
      } else {
        shown.push_back(c);
      }
    }
    if (shown.empty()) {
      Note(fmt::format(
          "{} × {}, {}: no observer figure: the true lumped disturbance is zero in every channel.",
          scenario, g->controller, SeedText(g->seed)));
      return;
    }
    Figure& f = Add(fmt::format("{}.{}.observer", Slug(scenario), Slug(g->controller)), section);
    f.title = fmt::format("{} × {}, {}: disturbance observer", scenario, g->controller,
                          SeedText(g->seed));
    f.caption = fmt::format(
        "The true lumped disturbance d per control channel (black; docs/log-format.md, d_*) and "
        "the observer's estimate d̂ ({} observer, colour of {}); both are means over the {} "
        "bins of trace.csv, so ripple faster than the bins is averaged out. Translational "
        "channels in m/s², rotational ones in rad/s².{}",
        ObserverKindName(ResolveEstimation(*g->params).observer.kind), g->controller,
        BinText(*g->trace),
        zero.empty() ? std::string()
                     : fmt::format(" {} {} left out: {} true d is zero throughout, so {} "
                                   "would show only the estimate's noise.",
                                   zero.size() == 1 ? "Channel" : "Channels", Joined(zero),
                                   zero.size() == 1 ? "is" : "are",
                                   zero.size() == 1 ? "its panel" : "their panels"));
    f.sources = TraceSource(*g);
    std::vector<std::string> cols = {"t"};
    for (const Channel& c : shown) {
      cols.push_back(fmt::format("d_{}_mean", c.name));
      cols.push_back(fmt::format("dhat_{}_mean", c.name));
    }
    DataFile data;
    CopyBlock(data, fmt::format("{}: {}", g->controller, TraceSource(*g)), *g->trace, cols, rows);
    f.data = data.Take();
    const int n = static_cast<int>(shown.size());
    Grid grid{n <= 3 ? n : 3, n <= 3 ? 1 : 2};
    f.height_px = 150 + grid.rows * 230;
    std::vector<Ticks> ticks;
    double widest = 0.0;
    for (const Channel& c : shown) {
      const auto e = Extent(
          *g->trace, rows, {fmt::format("d_{}_mean", c.name), fmt::format("dhat_{}_mean", c.name)});
      ticks.push_back(MakeTicks(PaddedRange(e.value_or(std::pair{0.0, 1.0}))));
      widest = std::max(widest, ticks.back().label_px);
    }
    grid.left_px = LeftMarginPx(widest);
    grid.hgap_px = LeftMarginPx(widest) + 10.0;
    grid.right_px = std::max(170.0, LegendPx({"true d", "estimated d"}));
    grid.vgap_px = 50.0;
    // Column-major, so translational channels stay in the left column and rotational ones in the
    // right one.
    const std::vector<Box> boxes = Boxes(f, grid);
    std::string& b = f.body;
    b = Preamble() + fmt::format("set multiplot title {} font title_font\n", Q(f.title)) +
        KeyAt(f, grid.right_px) + OnsetMarks(onset, true);
    for (int i = 0; i < n; ++i) {
      const int row = grid.cols == 1 ? i : i % 3, col = grid.cols == 1 ? 0 : i / 3;
      b += At(boxes[static_cast<std::size_t>(row * grid.cols + col)]) +
           YTicks(ticks[static_cast<std::size_t>(i)]);
      b += row == grid.rows - 1 ? "set xlabel \"t [s]\"\n" : "unset xlabel\n";
      b += fmt::format("set ylabel {}\n", Q(shown[static_cast<std::size_t>(i)].label));
      b += fmt::format(
          "plot \"{0}.dat\" using 1:{1} with lines {2} title \"true d\", \"\" using 1:{3} with "
          "lines {4} title \"estimated d\"\n",
          f.id, 2 + 2 * i, LineStyle(kReference, 1.2), 3 + 2 * i,
          LineStyle(Colour(g->controller), 1.3));
      if (i == 0) b += "unset key\nunset label 1\n";
    }
    b += "unset multiplot\n";
  }

  // The flown path against the reference: a 3-D view (equal x and y scales, and a z axis at least
  // half the horizontal extent, so a flat path looks flat) and the top view at equal aspect.
  void Trajectory3d(const GroupRun& g, const std::string& section) {
    Figure& f = Add(fmt::format("{}.{}.trajectory", Slug(g.scenario), Slug(g.controller)), section);
    f.title =
        fmt::format("{} × {}, {}: 3-D trajectory", g.scenario, g.controller, SeedText(g.seed));
    f.sources = TraceSource(g);
    f.width_px = 1200;
    f.height_px = 640;
    DataFile data;
    const std::vector<std::size_t> all = RowsBetween(*g.trace, -1e300, 1e300);
    CopyBlock(data, fmt::format("{}: {}", g.controller, TraceSource(g)), *g.trace,
              {"t", "x", "y", "z", "x_ref", "y_ref", "z_ref"}, all);
    f.data = data.Take();
    const auto ex = Extent(*g.trace, all, {"x", "x_ref"}).value_or(std::pair{-1.0, 1.0});
    const auto ey = Extent(*g.trace, all, {"y", "y_ref"}).value_or(std::pair{-1.0, 1.0});
    const auto ez = Extent(*g.trace, all, {"z", "z_ref"}).value_or(std::pair{0.0, 1.0});
    const double horizontal = std::max({ex.second - ex.first, ey.second - ey.first, 0.5});
    auto rz = PaddedRange(ez, 0.5 * horizontal, 0.04);
    if (ez.first >= 0.0 && rz.first < 0.0) rz = {0.0, rz.second - rz.first};  // not below ground
    f.caption = fmt::format(
        "The flown path of {} (colour) against the reference (grey, wide), first seed ({}); the "
        "dot marks the start. Left: 3-D view with equal x and y scales and a z axis at least half "
        "the horizontal extent, so a flat path is drawn flat; right: the top view at equal "
        "aspect.",
        g.controller, TraceRate(*g.trace));
    const std::string colour = Colour(g.controller);
    const std::string legend = LegendLabel(r_, g);
    std::string& b = f.body;
    b = Preamble() + fmt::format("set multiplot title {} font title_font\n", Q(f.title));
    // The 3-D view: whole ticks of one step on x and y.
    const double step = NiceStep(horizontal / 5.0);
    const double x0 = std::floor(ex.first / step) * step, x1 = std::ceil(ex.second / step) * step;
    const double y0 = std::floor(ey.first / step) * step, y1 = std::ceil(ey.second / step) * step;
    b += "set origin 0, 0.02\nset size 0.56, 0.9\n"
         "set xlabel \"x [m]\" offset 0,-0.5\nset ylabel \"y [m]\" offset 0,-0.5\n"
         "set zlabel \"z [m]\" rotate parallel offset 1,0\n"
         "set view 62, 35\nset view equal xy\nset xyplane relative 0\nset grid x y z\n";
    b += fmt::format("set xrange [{0}:{1}]\nset xtics {2}\nset yrange [{3}:{4}]\nset ytics {2}\n",
                     Num(x0), Num(x1), Num(step), Num(y0), Num(y1));
    b += fmt::format("set zrange [{}:{}]\nset ztics {}\n", Num(rz.first), Num(rz.second),
                     Num(NiceStep((rz.second - rz.first) / 5.0)));
    b += "set key at screen 0.02, screen 0.9 left top Left reverse box lc rgb \"#bbbbbb\" opaque\n";
    b += fmt::format(
        "splot \"{0}.dat\" using 5:6:7 with lines lc rgb \"#9a9a9a\" lw 3.5 title \"reference\", "
        "\"\" using 2:3:4 with lines {1} title {2}, \"\" every ::0::0 using 2:3:4 with points pt 7 "
        "ps 1.2 lc rgb {3} title \"start\"\n",
        f.id, LineStyle(colour, 1.6), Q(legend), Q(colour));
    // The top view: the ranges widened so that a metre is as long on both axes.
    const double left = 0.62, right = 0.975, top = 1.0 - 90.0 / f.height_px,
                 bottom = 70.0 / f.height_px;
    const double box_w = (right - left) * f.width_px, box_h = (top - bottom) * f.height_px;
    const auto px = PaddedRange(ex, 0.5, 0.05), py = PaddedRange(ey, 0.5, 0.05);
    const double scale = std::max((px.second - px.first) / box_w, (py.second - py.first) / box_h);
    const double cx = 0.5 * (px.first + px.second), cy = 0.5 * (py.first + py.second);
    b += "unset key\nset origin 0, 0\nset size 1, 1\nunset zlabel\nunset ztics\n";
    b += At({left, right, bottom, top});
    b += fmt::format("set xrange [{}:{}]\nset yrange [{}:{}]\n", Num(cx - 0.5 * scale * box_w),
                     Num(cx + 0.5 * scale * box_w), Num(cy - 0.5 * scale * box_h),
                     Num(cy + 0.5 * scale * box_h));
    b += "set xtics autofreq\nset ytics autofreq\nset xlabel \"x [m]\" offset 0,0\n"
         "set ylabel \"y [m]\" offset 0,0\nset title \"top view (equal aspect)\"\n";
    b += fmt::format(
        "plot \"{0}.dat\" using 5:6 with lines lc rgb \"#9a9a9a\" lw 3.5 notitle, \"\" using 2:3 "
        "with lines {1} notitle, \"\" every ::0::0 using 2:3 with points pt 7 ps 1.2 lc rgb {2} "
        "notitle\n",
        f.id, LineStyle(colour, 1.4), Q(colour));
    b += "unset multiplot\n";
  }

  // Rotor speeds and U1..U4 as small multiples, one strip per signal in neutral tones (the
  // controller colours name controllers only): the whole run as per-bin envelopes (min-max band,
  // mean line) and the full-rate window beside it, so a sign-switching input shows as what it is.
  void Inputs(const GroupRun& g, const std::string& section, std::optional<double> onset,
              bool step) {
    const bool zoom = g.window && g.window->rows.size() >= 2;
    Figure& f = Add(fmt::format("{}.{}.inputs", Slug(g.scenario), Slug(g.controller)), section);
    f.title = fmt::format("{} × {}, {}: rotor speeds and inputs", g.scenario, g.controller,
                          SeedText(g.seed));
    double w0 = 0.0, w1 = 0.0;
    if (zoom) {
      w0 = Value(*g.window, 0, "t");
      w1 = Value(*g.window, g.window->rows.size() - 1, "t");
    }
    const double arm = g.params ? g.params->airframe.arm_length_m : 0.0;
    // The take-off transient of a tracking run spans several times the range of the rest; the
    // whole-run strips fit the rest and let the first seconds leave the frame (the caption says
    // so). A step run is its transient, so it is shown whole.
    const double fit_from = step ? 0.0 : kFitAfterTakeOffS;
    f.caption = fmt::format(
        "One strip per signal. Left: the whole run as {} envelopes (trace.csv: the grey band "
        "spans each bin's minimum to maximum, the line is its mean), so fast switching shows as a "
        "wide band instead of aliasing into noise{}. Right: {}. The four rotor strips share one "
        "scale. U2 = F4 − F2 and U3 = F3 − F1 are force differences in N (docs/log-format.md); the "
        "right-hand axis of their full-rate strips gives the torque l·U{}.",
        BinText(*g.trace),
        step ? ""
             : fmt::format("; the strips fit t ≥ {} s, so the take-off transient may leave "
                           "the frame",
                           Num(kFitAfterTakeOffS)),
        zoom ? fmt::format("every sample of the 1-kHz log from {} to {} s (trace_window.csv; the "
                           "yellow strip on the left)",
                           Num(w0), Num(w1))
             : "no full-rate window (trace_window.csv missing)",
        arm > 0.0 ? fmt::format(" (l = {} m)", Num(arm)) : std::string());
    f.sources = TraceSource(g) + (zoom ? ", " + TraceSource(g, "trace_window.csv") : "");
    f.height_px = 1240;
    DataFile data;
    // Signal s in the order Omega1..Omega4, U1..U4.
    const std::array<const char*, 8> signals = {"Omega1", "Omega2", "Omega3", "Omega4",
                                                "U1",     "U2",     "U3",     "U4"};
    const std::array<const char*, 8> labels = {"Ω1 [rad/s]", "Ω2 [rad/s]", "Ω3 [rad/s]",
                                               "Ω4 [rad/s]", "U1 [N]",     "U2 [N]",
                                               "U3 [N]",     "U4 [N·m]"};
    std::vector<std::string> cols = {"t"};
    for (const char* s : signals) {
      for (const char* stat : {"min", "mean", "max"}) cols.push_back(fmt::format("{}_{}", s, stat));
    }
    CopyBlock(data, fmt::format("envelopes: {}", TraceSource(g)), *g.trace, cols,
              RowsBetween(*g.trace, -1e300, 1e300));
    if (zoom) {
      std::vector<std::string> window_cols = {"t"};
      for (const char* s : signals) window_cols.emplace_back(s);
      CopyBlock(data, fmt::format("full rate: {}", TraceSource(g, "trace_window.csv")), *g.window,
                window_cols, RowsBetween(*g.window, -1e300, 1e300));
    }
    f.data = data.Take();
    // Block 0: signal s has min, mean, max at columns 2 + 3s, 3 + 3s, 4 + 3s; block 1: 2 + s.
    const std::vector<std::size_t> fit_rows = RowsBetween(*g.trace, fit_from, 1e300);
    const std::vector<std::size_t> window_rows =
        zoom ? RowsBetween(*g.window, -1e300, 1e300) : std::vector<std::size_t>{};
    std::array<std::array<Ticks, 8>, 2> ticks;
    double widest = 0.0;
    for (int column = 0; column < (zoom ? 2 : 1); ++column) {
      const bool window = column == 1;
      // The rotor strips share one range; each input strip has its own.
      std::vector<std::string> rotor_cols;
      for (int s = 0; s < 4; ++s) {
        if (window) {
          rotor_cols.emplace_back(signals[s]);
        } else {
          rotor_cols.push_back(fmt::format("{}_min", signals[s]));
          rotor_cols.push_back(fmt::format("{}_max", signals[s]));
        }
      }
      for (int s = 0; s < 8; ++s) {
        const std::vector<std::string> ext =
            s < 4    ? rotor_cols
            : window ? std::vector<std::string>{signals[s]}
                     : std::vector<std::string>{fmt::format("{}_min", signals[s]),
                                                fmt::format("{}_max", signals[s])};
        const auto e =
            window ? Extent(*g.window, window_rows, ext) : Extent(*g.trace, fit_rows, ext);
        ticks[column][s] = MakeTicks(PaddedRange(e.value_or(std::pair{0.0, 1.0})), 4);
        widest = std::max(widest, ticks[column][s].label_px);
      }
    }
    Grid grid{8, 2};
    grid.left_px = LeftMarginPx(widest);
    grid.hgap_px = LeftMarginPx(widest) + 10.0;
    grid.right_px = 90.0;  // room for the torque axis of the full-rate U2, U3 strips
    grid.top_px = 96.0;
    grid.vgap_px = 16.0;
    grid.bottom_px = 62.0;
    const std::vector<Box> boxes = Boxes(f, grid);
    std::string& b = f.body;
    b = Preamble() + fmt::format("set multiplot title {} font title_font\n", Q(f.title)) +
        "unset key\n";
    for (int column = 0; column < 2; ++column) {
      const bool window = column == 1;
      if (window && !zoom) break;
      b += window ? "unset arrow 1\nunset object 5\n" : OnsetMarks(onset, false);
      if (!window && zoom) {
        b += fmt::format(
            "set object 5 rect from {}, graph 0 to {}, graph 1 fc rgb \"#fff1c1\" fillstyle solid "
            "1.0 noborder behind\n",
            Num(w0), Num(w1));
      }
      if (window && onset && *onset >= w0 && *onset <= w1) b += OnsetMarks(onset, false);
      for (int s = 0; s < 8; ++s) {
        b += At(boxes[static_cast<std::size_t>(s * 2 + column)]) + YTicks(ticks[column][s]);
        b += s == 7 ? "set xlabel \"t [s]\"\nset format x \"%g\"\n"
                    : "unset xlabel\nset format x \"\"\n";
        b += fmt::format("set ylabel {} offset 0.5,0\n", Q(labels[s]));
        b += s == 0 ? fmt::format("set title {}\n",
                                  Q(window ? fmt::format("full rate, {}–{} s", Num(w0), Num(w1))
                                           : fmt::format("whole run: {} min–max bands and means",
                                                         BinText(*g.trace))))
                    : "unset title\n";
        const bool torque = window && arm > 0.0 && (s == 5 || s == 6);
        if (torque) {
          b += fmt::format(
              "set y2range [{}:{}]\nset y2tics {} nomirror\nset ytics nomirror\nset y2label {}\n",
              Num(ticks[column][s].lo * arm), Num(ticks[column][s].hi * arm),
              Num(NiceStep((ticks[column][s].hi - ticks[column][s].lo) * arm / 3.0)),
              Q(s == 5 ? "l·U2 [N·m]" : "l·U3 [N·m]"));
        }
        if (window) {
          b += fmt::format("plot \"{}.dat\" index 1 using 1:{} with lines {} notitle\n", f.id,
                           2 + s, LineStyle(kNeutral, 1.0));
        } else {
          b += fmt::format(
              "plot \"{0}.dat\" index 0 using 1:{1}:{2} with filledcurves fc rgb {3} fillstyle "
              "solid 1.0 noborder notitle, \\\n  \"\" index 0 using 1:{4} with lines {5} "
              "notitle\n",
              f.id, 2 + 3 * s, 4 + 3 * s, Q(kNeutralBand), 3 + 3 * s, LineStyle(kNeutral, 0.9));
        }
        if (torque) b += "unset y2tics\nunset y2label\nset ytics mirror\n";
      }
    }
    b += "unset multiplot\n";
  }

  // ---------------------------------------------------------------- sweeps (docs/sweeps.md)

  struct SweepAxis {
    std::string key;
    std::vector<std::string> values;
  };

  std::vector<SweepAxis> SweepAxes() const {
    std::vector<SweepAxis> out;
    if (!r_.summary.contains("grid") || !r_.summary["grid"].is_object()) return out;
    for (const json& a : r_.summary["grid"].value("axes", json::array())) {
      SweepAxis axis;
      axis.key = a.value("key", "");
      for (const json& v : a.value("values", json::array())) {
        axis.values.push_back(v.is_string() ? v.get<std::string>() : v.dump());
      }
      out.push_back(std::move(axis));
    }
    return out;
  }

  std::size_t SweepPoints() const {
    if (!r_.summary.contains("grid") || !r_.summary["grid"].is_object()) return 0;
    return r_.summary["grid"].value("points", json::array()).size();
  }

  // A sweep with a grid: its figures are the metrics against the grid values, not pooled bars.
  bool IsSweep() const { return !SweepAxes().empty() && SweepPoints() >= 2; }

  // A grid key as part of a file name: dots kept (figures/sweep.<grid key>.<metric>.png).
  static std::string KeySlug(std::string_view key) { return SlugOf(key, /*keep_dots=*/true); }

  // The statistics of `metric` for a grid point's group (nullopt mean: undefined or absent).
  struct PointStat {
    std::optional<double> mean;
    Spread spread;
    std::size_t n = 0;
  };
  static PointStat StatOf(const json& point, const std::string& scenario,
                          const std::string& controller, const std::string& metric) {
    PointStat s;
    for (const json& g : point.value("groups", json::array())) {
      if (g.value("scenario", "") != scenario || g.value("controller", "") != controller) continue;
      const json ms = g.contains("metrics") ? g["metrics"].value(metric, json()) : json();
      if (!ms.is_object()) return s;
      const auto num = [](const json& v) -> std::optional<double> {
        return v.is_number() ? std::optional<double>(v.get<double>()) : std::nullopt;
      };
      s.mean = num(ms.value("mean", json()));
      const json ci = ms.value("ci95", json());
      const bool pair = ci.is_array() && ci.size() == 2;
      s.spread = IntervalIfRunsDiffer(num(ms.value("sd", json())), pair ? num(ci[0]) : std::nullopt,
                                      pair ? num(ci[1]) : std::nullopt);
      if (ms["n"].is_number()) s.n = ms["n"].get<std::size_t>();
      return s;
    }
    return s;
  }

  void SweepFigures() {
    const std::vector<SweepAxis> axes = SweepAxes();
    const json& points = r_.summary["grid"]["points"];
    const std::vector<Study> studies = Studies(r_);
    if (studies.empty()) return;
    std::vector<std::string> scenarios, controllers;
    for (const Study& st : studies) {
      for (const std::string& s : st.scenarios) {
        if (std::find(scenarios.begin(), scenarios.end(), s) == scenarios.end())
          scenarios.push_back(s);
      }
      for (const std::string& c : st.controllers) {
        if (std::find(controllers.begin(), controllers.end(), c) == controllers.end())
          controllers.push_back(c);
      }
    }
    const std::string section = studies.front().name + "/sweep";
    const std::size_t seeds = r_.seeds.size();
    const std::size_t runs = points.size() * scenarios.size() * controllers.size() * seeds;
    const std::string counts = fmt::format(
        "{} grid point{} × {} controller{}{} × {} seed{} = {} runs", points.size(),
        points.size() == 1 ? "" : "s", controllers.size(), controllers.size() == 1 ? "" : "s",
        scenarios.size() > 1 ? fmt::format(" × {} scenarios", scenarios.size()) : std::string(),
        seeds, seeds == 1 ? "" : "s", runs);
    const std::array<const char*, 4> metrics = {"rmse_pos_m", "steady_state_error_m",
                                                "chattering_pct", "control_energy_excess_pct"};
    const auto point_values = [&](std::size_t p) {
      std::vector<std::string> v;
      for (const json& x : points[p].value("values", json::array())) {
        v.push_back(x.is_string() ? x.get<std::string>() : x.dump());
      }
      return v;
    };
    const auto unit_of = [&](const std::string& metric) {
      for (const json& p : points) {
        for (const json& g : p.value("groups", json::array())) {
          const json ms = g.contains("metrics") ? g["metrics"].value(metric, json()) : json();
          if (ms.is_object() && ms.contains("unit") && ms["unit"].is_string())
            return ms["unit"].get<std::string>();
        }
      }
      return std::string();
    };
    constexpr std::size_t kMaxPanels = 12;
    for (std::size_t a = 0; a < axes.size(); ++a) {
      const SweepAxis& axis = axes[a];
      if (axis.values.size() < 2) continue;
      // The points along this axis, grouped by the values of the other axes (a slice each).
      std::map<std::vector<std::string>, std::vector<std::size_t>> slices;
      for (std::size_t p = 0; p < points.size(); ++p) {
        std::vector<std::string> v = point_values(p);
        if (v.size() != axes.size()) continue;
        v.erase(v.begin() + static_cast<std::ptrdiff_t>(a));
        slices[v].push_back(p);
      }
      bool numeric = true;
      std::vector<double> xs;
      for (const std::string& v : axis.values) {
        const std::optional<double> x = ParseNumber(v);
        numeric = numeric && x.has_value();
        xs.push_back(x.value_or(0.0));
      }
      struct Panel {
        std::string scenario;
        std::vector<std::string> others;
        std::vector<std::size_t> points;
      };
      std::vector<Panel> panels;
      for (const std::string& s : scenarios) {
        for (const auto& [others, ps] : slices) panels.push_back({s, others, ps});
      }
      if (panels.size() > kMaxPanels) {
        Note(
            fmt::format("sweep.{}.*: {} panels (scenarios × the other axes' values); the first {} "
                        "are drawn.",
                        KeySlug(axis.key), panels.size(), kMaxPanels));
        panels.resize(kMaxPanels);
      }
      for (const char* metric : metrics) {
        const MetricText words = DescribeMetric(metric);
        const std::string unit = unit_of(metric);
        Figure& f = Add(fmt::format("sweep.{}.{}", KeySlug(axis.key), metric), section);
        f.title = fmt::format("{} against {}\n{}", words.title, axis.key, counts);
        f.sources = "summary.json (grid.points[].groups)";
        DataFile data;
        std::string body;
        bool any_spread = false;
        std::vector<std::pair<int, std::size_t>> blocks;  // block index, controller
        std::optional<std::pair<double, double>> extent;
        std::vector<std::vector<int>> panel_blocks(panels.size());
        for (std::size_t k = 0; k < panels.size(); ++k) {
          for (std::size_t c = 0; c < controllers.size(); ++c) {
            const int block =
                data.Block(fmt::format("{} × {}, {}: summary.json grid points", panels[k].scenario,
                                       controllers[c], metric),
                           {"x", "value", "mean", "ci95_low", "ci95_high", "n", "grid_point"});
            panel_blocks[k].push_back(block);
            for (const std::size_t p : panels[k].points) {
              const std::vector<std::string> v = point_values(p);
              const std::size_t vi = static_cast<std::size_t>(
                  std::find(axis.values.begin(), axis.values.end(), v[a]) - axis.values.begin());
              const PointStat st = StatOf(points[p], panels[k].scenario, controllers[c], metric);
              if (st.mean) {
                extent = extent ? std::pair{std::min(extent->first, *st.mean),
                                            std::max(extent->second, *st.mean)}
                                : std::pair{*st.mean, *st.mean};
              }
              if (st.spread.any()) {
                any_spread = true;
                extent = std::pair{std::min(extent->first, *st.spread.low),
                                   std::max(extent->second, *st.spread.high)};
              }
              data.Row({numeric ? Num(xs[vi]) : fmt::format("{}", vi), v[a],
                        st.mean ? Num(*st.mean) : "", st.spread.any() ? Num(*st.spread.low) : "",
                        st.spread.any() ? Num(*st.spread.high) : "", fmt::format("{}", st.n),
                        fmt::format("{}", p)});
            }
          }
        }
        f.data = data.Take();
        f.caption = fmt::format(
            "{} ({}) against the grid value of {}, one line per controller (its colour); {}. "
            "Each point is the mean over the {} seeds of one grid point (summary.json, "
            "grid.points[].groups), never pooled over points{}.",
            words.title, metric, axis.key,
            any_spread ? "the band is the 95 % confidence interval over the seeds"
                       : "no band: the runs of each point are identical",
            seeds,
            axes.size() > 1 ? "; each panel holds the other axes at the values in its title" : "");
        std::vector<std::string> legend;
        for (const std::string& c : controllers) legend.push_back(c);
        const int cols = static_cast<int>(std::min<std::size_t>(panels.size(), 3));
        Grid grid{static_cast<int>((panels.size() + 2) / 3), cols};
        f.height_px = 150 + grid.rows * 330;
        const Ticks ticks = MakeTicks(PaddedRange(extent.value_or(std::pair{0.0, 1.0}), 0.0, 0.08));
        grid.left_px = LeftMarginPx(ticks.label_px);
        grid.hgap_px = LeftMarginPx(ticks.label_px) + 10.0;
        grid.right_px = std::max(170.0, LegendPx(legend));
        grid.top_px = 118.0;
        grid.vgap_px = 90.0;
        const std::vector<Box> boxes = Boxes(f, grid);
        std::string& b = f.body;
        b = Preamble() + fmt::format("set multiplot title {} font title_font\n", Q(f.title)) +
            KeyAt(f, grid.right_px, 118.0) + YTicks(ticks) +
            fmt::format("set ylabel {}\nset xlabel {}\n", Q(AxisLabel(words.axis, unit)),
                        Q(axis.key));
        if (numeric) {
          const double lo = *std::min_element(xs.begin(), xs.end());
          const double hi = *std::max_element(xs.begin(), xs.end());
          const double pad = 0.05 * (hi - lo);
          b += fmt::format("set xrange [{}:{}]\nset xtics (", Num(lo - pad), Num(hi + pad));
          for (std::size_t i = 0; i < axis.values.size(); ++i) {
            b += fmt::format("{}{} {}", i ? ", " : "", Q(axis.values[i]), Num(xs[i]));
          }
          b += ")\n";
        } else {
          b += fmt::format("set xrange [-0.3:{}]\nset xtics (",
                           Num(static_cast<double>(axis.values.size()) - 0.7));
          for (std::size_t i = 0; i < axis.values.size(); ++i) {
            b += fmt::format("{}{} {}", i ? ", " : "", Q(axis.values[i]), i);
          }
          b += ")\n";
        }
        for (std::size_t k = 0; k < panels.size(); ++k) {
          b += At(boxes[k]);
          std::vector<std::string> held;
          std::size_t o = 0;
          for (std::size_t x = 0; x < axes.size(); ++x) {
            if (x == a) continue;
            held.push_back(fmt::format("{} = {}", axes[x].key, panels[k].others[o++]));
          }
          b += fmt::format(
              "set title {}\n",
              Q(scenarios.size() > 1 || !held.empty()
                    ? fmt::format("{}{}{}", scenarios.size() > 1 ? panels[k].scenario : "",
                                  scenarios.size() > 1 && !held.empty() ? ", " : "", Joined(held))
                    : panels[k].scenario));
          std::string plot;
          for (std::size_t c = 0; c < controllers.size(); ++c) {
            const std::string colour = Colour(controllers[c]);
            const int block = panel_blocks[k][c];
            if (any_spread) {
              plot += fmt::format(
                  "{}\"{}.dat\" index {} using 1:4:5 with filledcurves fc rgb {} fillstyle "
                  "transparent solid 0.18 noborder notitle",
                  plot.empty() ? "plot " : ", \\\n  ", f.id, block, Q(colour));
            }
            plot += fmt::format(
                "{}\"{}.dat\" index {} using 1:3 with linespoints {} pt 7 ps 0.9 title {}",
                plot.empty() ? "plot " : ", \\\n  ", f.id, block, LineStyle(colour, 1.8),
                Q(k == 0 ? controllers[c] : std::string()));
          }
          b += plot + "\n";
          if (k == 0) b += "unset key\n";
        }
        b += "unset multiplot\n";
      }
    }
    // Two axes: a heat map of each metric's mean over the first two, one panel per scenario ×
    // controller (other axes held at their first values).
    std::vector<std::size_t> two;
    for (std::size_t a = 0; a < axes.size() && two.size() < 2; ++a) {
      if (axes[a].values.size() >= 2) two.push_back(a);
    }
    if (two.size() < 2) return;
    const SweepAxis& ax = axes[two[0]];
    const SweepAxis& ay = axes[two[1]];
    std::vector<std::size_t> cells;  // the points in the map: other axes at their first value
    for (std::size_t p = 0; p < points.size(); ++p) {
      const std::vector<std::string> v = point_values(p);
      if (v.size() != axes.size()) continue;
      bool first = true;
      for (std::size_t x = 0; x < axes.size(); ++x) {
        if (x != two[0] && x != two[1]) first = first && v[x] == axes[x].values.front();
      }
      if (first) cells.push_back(p);
    }
    std::vector<std::pair<std::string, std::string>> panels;
    for (const std::string& s : scenarios) {
      for (const std::string& c : controllers) panels.emplace_back(s, c);
    }
    if (panels.size() > kMaxPanels) panels.resize(kMaxPanels);
    for (const char* metric : metrics) {
      const MetricText words = DescribeMetric(metric);
      const std::string unit = unit_of(metric);
      Figure& f = Add(
          fmt::format("sweep.heatmap.{}.{}.{}", KeySlug(ax.key), KeySlug(ay.key), metric), section);
      f.title = fmt::format("{}: mean over the seeds on {} × {}\n{}", words.title, ax.key, ay.key,
                            counts);
      f.sources = "summary.json (grid.points[].groups)";
      f.caption = fmt::format(
          "The mean of {} ({}) over the {} seeds at each grid point, one map per {}; the colour "
          "scale (light to dark orange, not a controller colour) is shared and every cell prints "
          "its value (blank: undefined).{}",
          words.title, metric, seeds, scenarios.size() > 1 ? "scenario × controller" : "controller",
          axes.size() > 2 ? " The other grid axes are held at their first values." : "");
      DataFile data;
      std::optional<std::pair<double, double>> extent;
      std::vector<int> blocks;
      for (const auto& [scenario, controller] : panels) {
        blocks.push_back(data.Block(
            fmt::format("{} × {}, {}: summary.json grid points", scenario, controller, metric),
            {"i", "j", "mean", "grid_point"}));
        for (const std::size_t p : cells) {
          const std::vector<std::string> v = point_values(p);
          const auto i =
              std::find(ax.values.begin(), ax.values.end(), v[two[0]]) - ax.values.begin();
          const auto j =
              std::find(ay.values.begin(), ay.values.end(), v[two[1]]) - ay.values.begin();
          const PointStat st = StatOf(points[p], scenario, controller, metric);
          if (st.mean) {
            extent = extent ? std::pair{std::min(extent->first, *st.mean),
                                        std::max(extent->second, *st.mean)}
                            : std::pair{*st.mean, *st.mean};
          }
          data.Row({fmt::format("{}", i), fmt::format("{}", j), st.mean ? Num(*st.mean) : "NaN",
                    fmt::format("{}", p)});
        }
      }
      f.data = data.Take();
      const int cols = static_cast<int>(std::min<std::size_t>(panels.size(), 3));
      Grid grid{static_cast<int>((panels.size() + 2) / 3), cols};
      f.height_px = 150 + grid.rows * 360;
      double label = 0.0;
      for (const std::string& v : ay.values) label = std::max(label, TextWidthPx(v, kFontPx));
      grid.left_px = LeftMarginPx(label);
      grid.hgap_px = LeftMarginPx(label) + 10.0;
      grid.right_px = 150.0;
      grid.top_px = 118.0;
      grid.vgap_px = 90.0;
      const std::vector<Box> boxes = Boxes(f, grid);
      const auto range = extent.value_or(std::pair{0.0, 1.0});
      std::string& b = f.body;
      b = Preamble() + fmt::format("set multiplot title {} font title_font\n", Q(f.title)) +
          "unset key\nset datafile missing \"NaN\"\n"
          "set style fill solid 1.0 noborder\n"
          "set palette defined (0 \"#fff5eb\", 1 \"#fdd0a2\", 2 \"#fd8d3c\", 3 \"#d94801\")\n" +
          fmt::format("set cbrange [{}:{}]\n", Num(range.first),
                      Num(range.second > range.first ? range.second : range.first + 1.0)) +
          fmt::format("set xrange [-0.5:{}]\nset yrange [-0.5:{}]\n",
                      Num(static_cast<double>(ax.values.size()) - 0.5),
                      Num(static_cast<double>(ay.values.size()) - 0.5)) +
          fmt::format("set xlabel {}\nset ylabel {}\nset cblabel {}\n", Q(ax.key), Q(ay.key),
                      Q(AxisLabel(words.axis, unit)));
      std::string xt, yt;
      for (std::size_t i = 0; i < ax.values.size(); ++i)
        xt += fmt::format("{}{} {}", i ? ", " : "", Q(ax.values[i]), i);
      for (std::size_t j = 0; j < ay.values.size(); ++j)
        yt += fmt::format("{}{} {}", j ? ", " : "", Q(ay.values[j]), j);
      b += fmt::format("set xtics ({})\nset ytics ({})\nset grid noxtics noytics\n", xt, yt);
      for (std::size_t k = 0; k < panels.size(); ++k) {
        b += At(boxes[k]);
        b += fmt::format(
            "set title {} textcolor rgb {}\n",
            Q(scenarios.size() > 1 ? fmt::format("{} × {}", panels[k].first, panels[k].second)
                                   : panels[k].second),
            Q(Colour(panels[k].second)));
        b += k + 1 == panels.size() ? "set colorbox\n" : "unset colorbox\n";
        b += fmt::format(
            "plot \"{0}.dat\" index {1} using 1:2:3 with image notitle, \\\n  \"\" index {1} "
            "using 1:2:(sprintf(\"%.3g\", $3)) with labels textcolor rgb \"#000000\" "
            "notitle\n",
            f.id, blocks[k]);
      }
      b += "unset multiplot\n";
    }
  }

  const Results& r_;
  std::map<std::string, std::size_t> colour_;  // controller label -> palette index
  FigurePlan plan_;
  std::set<std::string> ids_;
};

}  // namespace

std::string ControllerColour(const Results& results, const std::string& controller) {
  return Planner(results).Colour(controller);
}

FigurePlan PlanFigures(const Results& results) {
  return Planner(results).Plan();
}

std::string FigureScript(const Figure& figure) {
  // `reset session`: the report runs many scripts in one gnuplot, and `reset` alone keeps some
  // state (user variables). Even `reset session` keeps the multiplot fill order in gnuplot 5.4
  // (a metrics figure drawn after an inputs figure came out columns first), so every
  // `set multiplot layout` states its order and direction.
  std::string s = fmt::format(
      "# {}\n# Data: {}.dat, from {}.\n# Drawn by `rotorlab report`; run `gnuplot {}.gp` in this "
      "folder to draw it again.\nreset session\n",
      figure.title, figure.id, figure.sources, figure.id);
  // One layout for three terminals: the text is the same share of the canvas in each, so the
  // margins made for it hold in every one — pngcairo's 11 pt, the SVG's 14 user units of its view
  // box, and on the PDF's canvas of the figure's pixels at 96 per inch 15.5 pt (pdfcairo's text
  // comes out at about 0.65 of pngcairo's for the same size and canvas; measured by rendering
  // both). Scaled to a 6.5-in text width, the PDF's text is 8 pt.
  s += fmt::format(
      "set terminal pngcairo size {},{} enhanced font \"DejaVu Sans,11\" background rgb "
      "\"white\"\nset output \"{}.png\"\ntitle_font = \",13\"\n",
      figure.width_px, figure.height_px, figure.id);
  s += figure.body;
  s += "unset output\n";
  s += fmt::format(
      "set terminal svg size {},{} dynamic enhanced font \"DejaVu Sans,14\" background rgb "
      "\"white\"\nset output \"{}.svg\"\ntitle_font = \",17\"\n",
      figure.width_px, figure.height_px, figure.id);
  s += figure.body;
  s += "unset output\n";
  s += fmt::format(
      "set terminal pdfcairo size {}in,{}in enhanced font \"DejaVu Sans,15.5\" linewidth 1.2 "
      "background rgb \"white\"\nset output \"{}.pdf\"\ntitle_font = \",18.3\"\n",
      Num(figure.width_px / 96.0), Num(figure.height_px / 96.0), figure.id);
  s += figure.body;
  s += "unset output\n";
  return s;
}

}  // namespace rotorlab::report
