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

namespace rotorlab::report {
namespace {

using nlohmann::json;

// Twenty colours that stay apart on white and read as lines: Tableau 10 without its grey (grey
// and black are the measurements and the reference here), then darker hues (Tableau 20b, Dark2).
constexpr std::array<std::string_view, 20> kPalette = {
    "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
    "#bcbd22", "#17becf", "#393b79", "#637939", "#8c6d31", "#843c39", "#7b4173",
    "#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#e6ab02", "#000080"};
// Rotors 1-4 and the inputs in the per-controller input figure (one controller per figure, so
// these name channels, not controllers): ColorBrewer Dark2.
constexpr std::array<std::string_view, 4> kChannel = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a"};
constexpr std::string_view kReference = "#000000";
constexpr std::string_view kMuted = "#555555";
// The error and input axes of a tracking run fit the run after this: the take-off from the origin,
// metres off the path, would otherwise set the scale.
constexpr double kFitAfterTakeOffS = 3.0;

// ------------------------------------------------------------------ text helpers

// A label as a file name and HTML id part.
std::string Slug(std::string_view label) {
  std::string out(label);
  for (char& c : out) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_';
    if (!ok) c = '_';
  }
  return out;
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

// 1, 2, 2.5 or 5 times a power of ten, the nearest at or above `raw` (> 0).
double NiceStep(double raw) {
  if (!(raw > 0.0) || !std::isfinite(raw)) return 1.0;
  const double scale = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * scale >= raw * (1.0 - 1e-9)) return m * scale;
  }
  return 10.0 * scale;
}

// An explicit y range around [lo, hi] with a margin; a constant signal gets a small range of its
// own instead of gnuplot's "empty y range" warning.
std::string YRange(std::pair<double, double> e) {
  const double span = e.second - e.first;
  const double pad = span > 0.0 ? 0.06 * span : std::max(1e-3 * std::abs(e.first), 1e-6);
  return fmt::format("set yrange [{}:{}]\n", Num(e.first - pad), Num(e.second + pad));
}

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

// Panels in a grid with a shared legend in the right margin; the bottom and top margins are
// fixed in pixels (the x label and the title need the same room whatever the figure's height).
std::string StackedLayout(int rows, int cols, const Figure& f, double right = 0.83) {
  const double bottom = 78.0 / f.height_px;
  const double top = 1.0 - 80.0 / f.height_px;
  return fmt::format(
      "set multiplot layout {},{} rowsfirst downwards margins 0.07,{},{},{} spacing 0.08,{} "
      "title {} font title_font\n",
      rows, cols, Num(right), Num(bottom), Num(top), Num(60.0 / f.height_px), Q(f.title));
}

// The legend just right of the plots, whose right edge is at `right` (screen fraction).
std::string KeyInRightMargin(const Figure& f, double right = 0.83) {
  return fmt::format(
      "set key at screen {}, screen {} left top Left reverse samplen 2.5 spacing 1.2 width 1 "
      "box lc rgb \"#bbbbbb\" opaque\n",
      Num(right + 0.015), Num(1.0 - 80.0 / f.height_px));
}

// Lines drawn later are thinner, so that a controller whose curve another one covers still shows
// at its edges (two presets can coincide in a noise-free run).
double OverlaidWidth(std::size_t i, std::size_t n) {
  if (n < 2) return 1.6;
  const double step = std::min(0.5, 1.2 / static_cast<double>(n - 1));
  return 1.4 + step * static_cast<double>(n - 1 - i);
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

class Planner {
 public:
  explicit Planner(const Results& r) : r_(r) { AssignColours(); }

  std::string Colour(const std::string& controller) const {
    const auto it = colour_.find(controller);
    return std::string(kPalette[it == colour_.end() ? 0 : it->second]);
  }

  FigurePlan Plan() {
    for (const GroupRun& g : r_.groups) {
      for (const std::string& p : g.problems) {
        Note(fmt::format("{} × {}, {}: {}; its figures leave it out.", g.scenario, g.controller,
                         SeedText(g.seed), p));
      }
    }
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
        Bars(st, scenario, section, step, onset.has_value());
        if (scenario_done.insert(scenario).second) {
          Estimator(scenario, section, onset);
          Observer(scenario, section, onset, params);
        }
        if (st.controllers.size() > kMaxOverlaid) {
          Note(fmt::format(
              "Study {} compares {} controllers on {}: its time plot shows the position error norm "
              "only, and it has no per-controller 3-D or input figures (the studies with at most "
              "{} controllers have them).",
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
    std::vector<int> uses(kPalette.size(), 0);
    for (const std::vector<std::string>& set : sets) {
      std::set<std::size_t> taken;
      for (const std::string& c : set) {
        if (const auto it = colour_.find(c); it != colour_.end()) taken.insert(it->second);
      }
      for (const std::string& c : set) {
        if (colour_.contains(c)) continue;
        std::size_t best = 0;
        bool found = false;
        for (std::size_t i = 0; i < kPalette.size(); ++i) {
          if (taken.contains(i)) continue;
          if (!found || uses[i] < uses[best]) best = i;
          found = true;
          if (uses[i] == 0) break;
        }
        if (!found) best = colour_.size() % kPalette.size();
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

  // x, y, z against the reference and the error norm, one panel each.
  // Three stacked panels, one per axis: the reference (data block `ref`, its column = the
  // group's + 3) dashed under each group's trace (block i, column `axes[a].second`). The key sits
  // on the first panel only; `xlabel_last` puts "t [s]" under the last.
  std::string OverlaidAxes(const Figure& f, int ref, const std::vector<const GroupRun*>& groups,
                           const std::array<std::pair<const char*, int>, 3>& axes,
                           bool xlabel_last) const {
    std::string b;
    for (std::size_t a = 0; a < axes.size(); ++a) {
      if (xlabel_last && a + 1 == axes.size()) b += "set xlabel \"t [s]\"\n";
      b += fmt::format("set ylabel {}\n", Q(axes[a].first));
      b += fmt::format("plot \"{}.dat\" index {} using 1:{} with lines {} dt 2 title \"reference\"",
                       f.id, ref, axes[a].second + 3, LineStyle(kReference, 1.4));
      for (std::size_t i = 0; i < groups.size(); ++i) {
        b += fmt::format(", \\\n  \"\" index {} using 1:{} with lines {} title {}", i,
                         axes[a].second,
                         LineStyle(Colour(groups[i]->controller), OverlaidWidth(i, groups.size())),
                         Q(LegendLabel(r_, *groups[i])));
      }
      b += "\n";
      if (a == 0) b += "unset key\nunset label 1\n";
    }
    return b;
  }

  void Position(const Study& st, const std::string& scenario, const std::string& section,
                const std::vector<const GroupRun*>& groups, std::optional<double> onset,
                bool step) {
    Figure& f = Add(fmt::format("{}.{}.position", Slug(scenario), Slug(st.name)), section);
    f.title = fmt::format("{} — {} — {}: position against the reference", scenario,
                          ControllersTitle(groups), SeedText(groups.front()->seed));
    f.caption = fmt::format(
        "Position x, y, z of each controller (colours) against the reference (black, dashed) and "
        "the error norm ‖p_ref − p‖, on the first seed's run; the dotted line marks the "
        "disturbance onset, the grey dashed one the deviation threshold of {} m (docs/metrics.md "
        "M8). The curves are samples of the run's trace ({}).{}",
        Num(MetricOptions{}.deviation_threshold_m), TraceRate(*groups.front()->trace),
        TakeOffNote(step, "The error axis"));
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
        const double ex = Value(t, row, "x_ref") - Value(t, row, "x");
        const double ey = Value(t, row, "y_ref") - Value(t, row, "y");
        const double ez = Value(t, row, "z_ref") - Value(t, row, "z");
        fields.push_back(fmt::format("{:.6g}", std::sqrt(ex * ex + ey * ey + ez * ez)));
        data.Row(fields);
      }
    }
    f.data = data.Take();
    std::string& b = f.body;
    b = Preamble() + StackedLayout(4, 1, f) + KeyInRightMargin(f) + OnsetMarks(onset, true);
    b += OverlaidAxes(f, ref, groups, {{{"x [m]", 2}, {"y [m]", 3}, {"z [m]", 4}}}, false);
    b += "set xlabel \"t [s]\"\nset ylabel \"‖p_ref − p‖ [m]\"\n" + ErrorRange(groups, step);
    b += ThresholdLabel();
    b += fmt::format("plot {} with lines lc rgb \"#888888\" dt 2 lw 1.2 notitle",
                     Num(MetricOptions{}.deviation_threshold_m));
    for (std::size_t i = 0; i < groups.size(); ++i) {
      b += fmt::format(", \\\n  \"{}.dat\" index {} using 1:8 with lines {} notitle", f.id, i,
                       LineStyle(Colour(groups[i]->controller), OverlaidWidth(i, groups.size())));
    }
    b += "\nunset multiplot\n";
  }

  std::string ThresholdLabel() const {
    return fmt::format(
        "set label 2 {} at graph 1, first {} offset 0.8,0 left front textcolor rgb "
        "\"#666666\"\n",
        Q(fmt::format("threshold {} m", Num(MetricOptions{}.deviation_threshold_m))),
        Num(MetricOptions{}.deviation_threshold_m));
  }

  // The error norm's y range: from 0 to its largest value after the take-off transient of a
  // tracking run (which starts metres off the path and would squash the rest), and at least past
  // the deviation threshold; a step run is shown whole.
  static std::string ErrorRange(const std::vector<const GroupRun*>& groups, bool step) {
    if (step) return "set yrange [0:*]\n";
    double top = 1.4 * MetricOptions{}.deviation_threshold_m;
    for (const GroupRun* g : groups) {
      const CsvTable& t = *g->trace;
      for (const std::size_t row : RowsBetween(t, kFitAfterTakeOffS, 1e300)) {
        const double ex = Value(t, row, "x_ref") - Value(t, row, "x");
        const double ey = Value(t, row, "y_ref") - Value(t, row, "y");
        const double ez = Value(t, row, "z_ref") - Value(t, row, "z");
        const double e = std::sqrt(ex * ex + ey * ey + ez * ez);
        if (std::isfinite(e)) top = std::max(top, 1.1 * e);
      }
    }
    return fmt::format("set yrange [0:{}]\n", Num(top));
  }

  // The block whose run is longest carries the reference (a diverged run's trace stops early).
  static int ReferenceBlock(const std::vector<const GroupRun*>& groups) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < groups.size(); ++i) {
      if (groups[i]->trace->rows.size() > groups[best]->trace->rows.size()) best = i;
    }
    return static_cast<int>(best);
  }

  // Many controllers: the error norm only.
  void ErrorNorm(const Study& st, const std::string& scenario, const std::string& section,
                 const std::vector<const GroupRun*>& groups, std::optional<double> onset,
                 bool step) {
    Figure& f = Add(fmt::format("{}.{}.error", Slug(scenario), Slug(st.name)), section);
    f.title = fmt::format("{} — {} controllers — {}: position error norm", scenario, groups.size(),
                          SeedText(groups.front()->seed));
    f.caption = fmt::format(
        "The position error norm ‖p_ref − p‖ of each controller of study {} on the first seed's "
        "run ({}); the dotted line marks the disturbance onset, the grey dashed one the deviation "
        "threshold of {} m.{}",
        st.name, TraceRate(*groups.front()->trace), Num(MetricOptions{}.deviation_threshold_m),
        TakeOffNote(step, "The axis"));
    f.sources = Sources(groups);
    f.height_px = 560;
    DataFile data;
    for (const GroupRun* g : groups) {
      const CsvTable& t = *g->trace;
      data.Block(fmt::format("{}: {}", g->controller, TraceSource(*g)), {"t", "error_norm"});
      for (std::size_t row = 0; row < t.rows.size(); ++row) {
        const double ex = Value(t, row, "x_ref") - Value(t, row, "x");
        const double ey = Value(t, row, "y_ref") - Value(t, row, "y");
        const double ez = Value(t, row, "z_ref") - Value(t, row, "z");
        data.Row({t.rows[row][t.Require("t")],
                  fmt::format("{:.6g}", std::sqrt(ex * ex + ey * ey + ez * ez))});
      }
    }
    f.data = data.Take();
    std::string& b = f.body;
    b = Preamble() + fmt::format("set title {} font title_font\n", Q(f.title)) +
        fmt::format(
            "set lmargin at screen 0.07\nset rmargin at screen 0.80\nset bmargin at screen "
            "{}\nset tmargin at screen {}\n",
            Num(78.0 / f.height_px), Num(1.0 - 80.0 / f.height_px)) +
        KeyInRightMargin(f, 0.80) + OnsetMarks(onset, true) + ThresholdLabel() +
        "set xlabel \"t [s]\"\nset ylabel \"‖p_ref − p‖ [m]\"\n" + ErrorRange(groups, step);
    b += fmt::format("plot {} with lines lc rgb \"#888888\" dt 2 lw 1.2 notitle",
                     Num(MetricOptions{}.deviation_threshold_m));
    for (std::size_t i = 0; i < groups.size(); ++i) {
      b += fmt::format(", \\\n  \"{}.dat\" index {} using 1:2 with lines {} title {}", f.id, i,
                       LineStyle(Colour(groups[i]->controller), OverlaidWidth(i, groups.size())),
                       Q(LegendLabel(r_, *groups[i])));
    }
    b += "\n";
  }

  void Velocity(const Study& st, const std::string& scenario, const std::string& section,
                const std::vector<const GroupRun*>& groups, std::optional<double> onset) {
    Figure& f = Add(fmt::format("{}.{}.velocity", Slug(scenario), Slug(st.name)), section);
    f.title = fmt::format("{} — {} — {}: linear velocity against the reference", scenario,
                          ControllersTitle(groups), SeedText(groups.front()->seed));
    f.caption = fmt::format(
        "Velocity v_x, v_y, v_z of each controller against the reference velocity (black, "
        "dashed), first seed ({}); the dotted line marks the disturbance onset.",
        TraceRate(*groups.front()->trace));
    f.sources = Sources(groups);
    f.height_px = 850;
    DataFile data;
    const std::vector<std::string> cols = {"t", "vx", "vy", "vz", "vx_ref", "vy_ref", "vz_ref"};
    for (const GroupRun* g : groups) {
      CopyBlock(data, fmt::format("{}: {}", g->controller, TraceSource(*g)), *g->trace, cols,
                RowsBetween(*g->trace, -1e300, 1e300));
    }
    f.data = data.Take();
    const int ref = ReferenceBlock(groups);
    std::string& b = f.body;
    b = Preamble() + StackedLayout(3, 1, f) + KeyInRightMargin(f) + OnsetMarks(onset, true);
    b += OverlaidAxes(f, ref, groups, {{{"v_x [m/s]", 2}, {"v_y [m/s]", 3}, {"v_z [m/s]", 4}}},
                      true);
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
    f.caption = fmt::format(
        "The step response of each stepped axis for each controller, first seed ({}). Grey band: "
        "the settling band around the final value, max({} × |step|, {} m) "
        "(docs/metrics.md M5); dashed coloured line: the peak the overshoot metric "
        "overshoot_<axis>_pct of the run implies; dotted vertical line: the settling time "
        "settling_time_s (the slowest axis, so the same in every panel); the values are printed "
        "in each panel. The metrics come from the 1-kHz log (metrics.csv), the curves from the "
        "trace, so a peak can differ from its line by up to a sample.",
        TraceRate(t0), Num(options.settle_band_fraction), Num(options.settle_floor_m));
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
    b = Preamble() + StackedLayout(static_cast<int>(axes.size()), 1, f, 0.8) +
        KeyInRightMargin(f, 0.8) + fmt::format("set xrange [0:{}]\n", Num(t_max));
    int object = 10;
    for (std::size_t a = 0; a < axes.size(); ++a) {
      const AxisStep& s = axes[a];
      b += "unset object\nunset arrow\nunset label\n";
      b += fmt::format(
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
          b += fmt::format(
              "set arrow {} from graph 0, first {} to graph 1, first {} nohead lc rgb {} dt 2 lw "
              "1.2 front\n",
              ++object, Num(level), Num(level), Q(colour));
        }
        if (ts) {
          b += fmt::format(
              "set arrow {} from {}, graph 0 to {}, graph 1 nohead lc rgb {} dt 3 lw 1.5 front\n",
              ++object, Num(*ts), Num(*ts), Q(colour));
        }
        const double y = up ? 0.06 + 0.075 * static_cast<double>(groups.size() - 1 - i)
                            : 0.72 - 0.075 * static_cast<double>(i);
        b += fmt::format("set label {} {} at graph 0.985, graph {} right front textcolor rgb {}\n",
                         ++object,
                         Q(fmt::format("{}: overshoot {}, settling time {}", groups[i]->controller,
                                       os ? fmt::format("{:.3g} %", *os) : std::string("n/a"),
                                       ts ? fmt::format("{:.3g} s", *ts) : std::string("never"))),
                         Num(y), Q(colour));
      }
      b += fmt::format(
          "set label 2 {} at graph 0.015, first {} offset 0,{} left front textcolor rgb "
          "\"#555555\"\n",
          Q(fmt::format("settling band ±{} m", Num(s.band))),
          Num(up ? s.final - s.band : s.final + s.band), up ? "-0.8" : "0.8");
      b += YRange(range);
      if (a + 1 == axes.size()) b += "set xlabel \"t [s]\"\n";
      b += fmt::format("set ylabel {}\n", Q(fmt::format("{} [m]", s.axis)));
      const int col = 2 + static_cast<int>(s.axis[0] - 'x');
      b += fmt::format("plot \"{}.dat\" index 0 using 1:{} with lines {} dt 2 title \"reference\"",
                       f.id, col + 3, LineStyle(kReference, 1.4));
      for (std::size_t i = 0; i < groups.size(); ++i) {
        b += fmt::format(", \\\n  \"\" index {} using 1:{} with lines {} title {}", i, col,
                         LineStyle(Colour(groups[i]->controller), OverlaidWidth(i, groups.size())),
                         Q(LegendLabel(r_, *groups[i])));
      }
      b += "\n";
      if (a == 0) b += "unset key\n";
    }
    b += "unset multiplot\n";
  }

  // Mean and 95 % interval over the seeds (summary.json) of a few metrics, one panel each.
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
    f.title = fmt::format("{} — {}: metrics over {} seed{} (mean and 95 % CI)", scenario, who,
                          seeds, seeds == 1 ? "" : "s");
    f.caption =
        "Bars: the mean over the seeds of each metric (summary.json); whiskers: its 95 % "
        "confidence interval (Student t, none for a single run); \"n/a\": undefined in every run. "
        "Diverged runs are left out of the statistics (see the failure rate in the table).";
    f.sources = "summary.json";
    f.height_px = controllers.size() > kMaxOverlaid ? 860 : 760;
    DataFile data;
    std::string& b = f.body;
    b = Preamble() +
        fmt::format(
            "set multiplot layout 2,3 rowsfirst downwards margins 0.075,0.99,{},0.88 spacing "
            "0.08,{} title {} font "
            "title_font\n",
            controllers.size() > kMaxOverlaid ? "0.13" : "0.08",
            controllers.size() > kMaxOverlaid ? "0.17" : "0.12", Q(f.title)) +
        "unset key\nset boxwidth 0.65\nset grid noxtics ytics\n" +
        fmt::format("set xrange [-0.6:{}]\n", Num(static_cast<double>(controllers.size()) - 0.4));
    std::string xtics;
    for (std::size_t i = 0; i < controllers.size(); ++i) {
      xtics += fmt::format("{}{} {}", i == 0 ? "" : ", ", Q(controllers[i]), i);
    }
    b += fmt::format("set xtics ({}) {}\n", xtics,
                     controllers.size() > 3 ? "rotate by -35 left" : "");
    for (std::size_t m = 0; m < metrics.size(); ++m) {
      const int block =
          data.Block(fmt::format("{}: mean and ci95 from summary.json", metrics[m]),
                     {"i", "controller", "mean", "ci95_low", "ci95_high", "n", "colour"});
      std::string unit, better;
      bool negative = false;
      double largest = 0.0;  // of |mean| and |CI ends| over the controllers
      std::vector<std::size_t> missing;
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
            mean = Num(ms["mean"].get<double>());
            negative = negative || ms["mean"].get<double>() < 0.0;
            largest = std::max(largest, std::abs(ms["mean"].get<double>()));
          }
          if (ms["ci95"].is_array() && ms["ci95"].size() == 2) {
            low = Num(ms["ci95"][0].get<double>());
            high = Num(ms["ci95"][1].get<double>());
            negative = negative || ms["ci95"][0].get<double>() < 0.0;
            largest = std::max({largest, std::abs(ms["ci95"][0].get<double>()),
                                std::abs(ms["ci95"][1].get<double>())});
          }
          if (ms["n"].is_number()) n = fmt::format("{}", ms["n"].get<std::size_t>());
        }
        if (mean.empty()) missing.push_back(i);
        const std::string colour = Colour(controllers[i]);
        data.Row({fmt::format("{}", i), controllers[i], mean, low, high, n,
                  fmt::format("{}", std::stoi(colour.substr(1), nullptr, 16))});
      }
      b += "unset label\n";
      for (const std::size_t i : missing) {
        b += fmt::format("set label {} \"n/a\" at {}, graph 0.06 center front\n", 10 + i, i);
      }
      // Two title lines and the unit on the y axis: a long metric name fits its panel.
      b +=
          fmt::format("set title {}\nset ylabel {}\n",
                      Q(fmt::format("{}{}", metrics[m],
                                    better.empty() ? "" : fmt::format("\n({} is better)", better))),
                      Q(fmt::format("[{}]", unit)));
      if (missing.size() == controllers.size()) {
        // Undefined in every run of every controller (a 10-s run has no deviation metric, say):
        // an empty panel that says so, not a plot of nothing.
        b += "set yrange [0:1]\nunset xzeroaxis\nplot 1/0 notitle\n";
        continue;
      }
      if (largest == 0.0) {
        // Zero in every run (no deviation on S2, say): bars of height 0 are invisible, so each
        // controller's panel slot says "0" (and gnuplot gets a range instead of an empty one).
        for (std::size_t i = 0; i < controllers.size(); ++i) {
          if (std::find(missing.begin(), missing.end(), i) != missing.end()) continue;
          b += fmt::format("set label {} \"0\" at {}, graph 0.06 center front\n", 10 + i, i);
        }
        b += "set yrange [0:1]\nunset xzeroaxis\n";
      } else {
        b += negative ? "set yrange [*:*]\nset xzeroaxis lt -1\n"
                      : "set yrange [0:*]\nunset xzeroaxis\n";
      }
      b += fmt::format(
          "plot \"{0}.dat\" index {1} using 1:3:7 with boxes fillstyle solid 0.85 border lc rgb "
          "\"#333333\" lc rgb variable, \\\n  \"\" index {1} using 1:4:(0):($5-$4) with vectors "
          "heads "
          "size screen 0.008,90 lc rgb \"#000000\" lw 1.4\n",
          f.id, block);
    }
    b += "unset multiplot\n";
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
    const double end = LastTime(t);
    double zoom0 = onset ? *onset : 0.5 * end;
    if (g->window && !g->window->rows.empty()) zoom0 = Value(*g->window, 0, "t");
    zoom0 = std::max(0.0, std::min(zoom0, end - 5.0));
    const double zoom1 = std::min(end, zoom0 + 5.0);

    Figure& f = Add(fmt::format("{}.{}.estimator", Slug(scenario), Slug(g->controller)), section);
    f.title = fmt::format("{} × {}, {}: position estimator, z axis", scenario, g->controller,
                          SeedText(g->seed));
    f.caption = fmt::format(
        "The position estimator (spec §9) on the z axis: the true z and v_z (black), the last GPS "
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
    b = Preamble() + StackedLayout(2, 2, f, 0.8) + KeyInRightMargin(f, 0.8);
    for (int panel = 0; panel < 4; ++panel) {
      const bool zoom = panel % 2 == 1;
      const bool velocity = panel >= 2;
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

  // Fig. 23: true and estimated lumped disturbance per channel (bin means).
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
    Figure& f = Add(fmt::format("{}.{}.observer", Slug(scenario), Slug(g->controller)), section);
    f.title = fmt::format("{} × {}, {}: disturbance observer", scenario, g->controller,
                          SeedText(g->seed));
    f.caption = fmt::format(
        "The true lumped disturbance d per control channel (black; docs/log-format.md, d_*) and "
        "the observer's estimate d̂ ({} observer, colour of {}); both are means over the {} "
        "bins of trace.csv, so ripple faster than the bins is averaged out. Translational "
        "channels in m/s², rotational ones in rad/s².",
        ObserverKindName(ResolveEstimation(*g->params).observer.kind), g->controller,
        BinText(*g->trace));
    f.sources = TraceSource(*g);
    f.height_px = 900;
    const std::array<std::pair<const char*, const char*>, 6> channels = {{{"x", "d_x [m/s²]"},
                                                                          {"phi", "d_φ [rad/s²]"},
                                                                          {"y", "d_y [m/s²]"},
                                                                          {"theta", "d_θ [rad/s²]"},
                                                                          {"z", "d_z [m/s²]"},
                                                                          {"psi", "d_ψ [rad/s²]"}}};
    std::vector<std::string> cols = {"t"};
    for (const auto& [c, label] : channels) {
      cols.push_back(fmt::format("d_{}_mean", c));
      cols.push_back(fmt::format("dhat_{}_mean", c));
    }
    DataFile data;
    CopyBlock(data, fmt::format("{}: {}", g->controller, TraceSource(*g)), *g->trace, cols,
              RowsBetween(*g->trace, -1e300, 1e300));
    f.data = data.Take();
    std::string& b = f.body;
    b = Preamble() + StackedLayout(3, 2, f, 0.81) + KeyInRightMargin(f, 0.81) +
        OnsetMarks(onset, true);
    for (std::size_t i = 0; i < channels.size(); ++i) {
      if (i >= 4) b += "set xlabel \"t [s]\"\n";
      b += fmt::format("set ylabel {}\n", Q(channels[i].second));
      b += fmt::format(
          "plot \"{0}.dat\" using 1:{1} with lines {2} title \"true d\", \"\" using 1:{3} with "
          "lines {4} title \"estimate\"\n",
          f.id, 2 + 2 * i, LineStyle(kReference, 1.2), 3 + 2 * i,
          LineStyle(Colour(g->controller), 1.3));
      if (i == 0) b += "unset key\nunset label 1\n";
    }
    b += "unset multiplot\n";
  }

  void Trajectory3d(const GroupRun& g, const std::string& section) {
    Figure& f = Add(fmt::format("{}.{}.trajectory", Slug(g.scenario), Slug(g.controller)), section);
    f.title =
        fmt::format("{} × {}, {}: 3-D trajectory", g.scenario, g.controller, SeedText(g.seed));
    f.caption = fmt::format(
        "The flown path of {} (colour) against the reference (black, dashed), first seed "
        "({}); the dot marks the start.",
        g.controller, TraceRate(*g.trace));
    f.sources = TraceSource(g);
    f.width_px = 800;
    f.height_px = 680;
    DataFile data;
    CopyBlock(data, fmt::format("{}: {}", g.controller, TraceSource(g)), *g.trace,
              {"t", "x", "y", "z", "x_ref", "y_ref", "z_ref"},
              RowsBetween(*g.trace, -1e300, 1e300));
    f.data = data.Take();
    std::string& b = f.body;
    b = Preamble() + fmt::format("set title {} font title_font\n", Q(f.title)) +
        "set xlabel \"x [m]\" offset 0,-0.5\nset ylabel \"y [m]\" offset 0,-0.5\n"
        "set zlabel \"z [m]\" rotate parallel offset 1,0\n"
        "set view 62, 35\nset view equal xy\nset xyplane relative 0\nset grid x y z\n"
        "set key at screen 0.02, screen 0.95 left top Left reverse box lc rgb \"#bbbbbb\" opaque\n"
        "set lmargin 4\nset rmargin 4\n";
    // Whole ticks of one step on x and y (equal scales); y's first tick is left unlabelled, as it
    // sits at the corner where x's last one is.
    const std::vector<std::size_t> all = RowsBetween(*g.trace, -1e300, 1e300);
    const auto ex = Extent(*g.trace, all, {"x", "x_ref"});
    const auto ey = Extent(*g.trace, all, {"y", "y_ref"});
    if (ex && ey) {
      const double step = NiceStep(std::max(ex->second - ex->first, ey->second - ey->first) / 6.0);
      const double x0 = std::floor(ex->first / step) * step,
                   x1 = std::ceil(ex->second / step) * step;
      const double y0 = std::floor(ey->first / step) * step,
                   y1 = std::ceil(ey->second / step) * step;
      b += fmt::format("set xrange [{0}:{1}]\nset xtics {0}, {2}, {1}\n", Num(x0), Num(x1),
                       Num(step));
      b += fmt::format("set yrange [{0}:{1}]\nset ytics {2}, {3}, {1}\n", Num(y0), Num(y1),
                       Num(y0 + step), Num(step));
    }
    b += fmt::format(
        "splot \"{0}.dat\" using 5:6:7 with lines {1} dt 2 title \"reference\", \"\" using 2:3:4 "
        "with lines {2} title {3}, \"\" every ::0::0 using 2:3:4 with points pt 7 ps 1.2 lc rgb "
        "{4} title \"start\"\n",
        f.id, LineStyle(kReference, 1.2), LineStyle(Colour(g.controller), 1.6),
        Q(LegendLabel(r_, g)), Q(Colour(g.controller)));
  }

  // Rotor speeds and U1..U4: the whole run as per-bin envelopes (min-max band, mean line) and the
  // full-rate window, so a sign-switching input shows as what it is.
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
    // The take-off transient of a tracking run spans several times the range of the rest; the
    // whole-run panels fit the rest and let the first seconds leave the frame (the caption says
    // so). A step run is its transient, so it is shown whole.
    const double fit_from = step ? 0.0 : kFitAfterTakeOffS;
    f.caption = fmt::format(
        "Left: the whole run as {} envelopes (trace.csv: the band spans each bin's minimum to "
        "maximum, the line is its mean), so fast switching shows as a wide band instead of "
        "aliasing into noise{}. Right: {}. Colours name rotors and inputs here, not controllers; "
        "U2 = F4 − F2 and U3 = F3 − F1 are force differences (torques l·U2, l·U3).",
        BinText(*g.trace),
        step ? ""
             : fmt::format("; the y axes fit t ≥ {} s, so the take-off transient may leave "
                           "the frame",
                           Num(kFitAfterTakeOffS)),
        zoom ? fmt::format("every sample of the 1-kHz log from {} to {} s (trace_window.csv; the "
                           "yellow strip on the left)",
                           Num(w0), Num(w1))
             : "no full-rate window (trace_window.csv missing)");
    f.sources = TraceSource(g) + (zoom ? ", " + TraceSource(g, "trace_window.csv") : "");
    f.height_px = 1150;
    DataFile data;
    std::vector<std::string> cols = {"t"};
    for (const char* s : {"U1", "U2", "U3", "U4", "Omega1", "Omega2", "Omega3", "Omega4"}) {
      for (const char* stat : {"min", "mean", "max"}) cols.push_back(fmt::format("{}_{}", s, stat));
    }
    CopyBlock(data, fmt::format("envelopes: {}", TraceSource(g)), *g.trace, cols,
              RowsBetween(*g.trace, -1e300, 1e300));
    if (zoom) {
      CopyBlock(data, fmt::format("full rate: {}", TraceSource(g, "trace_window.csv")), *g.window,
                {"t", "U1", "U2", "U3", "U4", "Omega1", "Omega2", "Omega3", "Omega4"},
                RowsBetween(*g.window, -1e300, 1e300));
    }
    f.data = data.Take();
    // Columns in block 0: signal s (0 = U1 ... 7 = Omega4) has min, mean, max at 2 + 3s, 3 + 3s,
    // 4 + 3s; in block 1 the sample is at 2 + s.
    struct Panel {
      const char* ylabel;
      std::vector<int> signals;
    };
    const std::array<Panel, 4> panels = {
        {{"Ω [rad/s]", {4, 5, 6, 7}}, {"U1 [N]", {0}}, {"U2, U3 [N]", {1, 2}}, {"U4 [N·m]", {3}}}};
    const std::array<const char*, 8> names = {"U1", "U2", "U3", "U4", "Ω1", "Ω2", "Ω3", "Ω4"};
    const auto channel_colour = [&](const Panel& p, std::size_t k) {
      return p.signals.size() == 1 ? std::string(kMuted) : std::string(kChannel[k]);
    };
    const std::vector<std::size_t> fit_rows = RowsBetween(*g.trace, fit_from, 1e300);
    const std::vector<std::size_t> window_rows =
        zoom ? RowsBetween(*g.window, -1e300, 1e300) : std::vector<std::size_t>{};
    std::string& b = f.body;
    // Four rows between screen 0.06 and 0.92 with 0.05 between them: each row's top, where its
    // legend goes (in the right margin).
    constexpr double kTop = 0.92, kBottom = 0.06, kGap = 0.05;
    const double row_height = (kTop - kBottom - 3 * kGap) / 4.0;
    b = Preamble() + fmt::format(
                         "set multiplot layout 4,2 columnsfirst downwards margins 0.07,0.87,{},{} "
                         "spacing 0.09,{} "
                         "title {} font title_font\n",
                         Num(kBottom), Num(kTop), Num(kGap), Q(f.title));
    for (int column = 0; column < 2; ++column) {
      const bool window = column == 1;
      if (window && !zoom) break;
      b += window ? "unset arrow 1\nunset object 5\nunset key\n" : OnsetMarks(onset, false);
      if (!window && zoom) {
        b += fmt::format(
            "set object 5 rect from {}, graph 0 to {}, graph 1 fc rgb \"#fff1c1\" fillstyle solid "
            "1.0 noborder behind\n",
            Num(w0), Num(w1));
      }
      if (window && onset && *onset >= w0 && *onset <= w1) b += OnsetMarks(onset, false);
      for (std::size_t p = 0; p < panels.size(); ++p) {
        const Panel& panel = panels[p];
        if (!window) {
          b += fmt::format(
              "set key at screen 0.885, screen {} left top Left reverse samplen 2 width 1 box lc "
              "rgb \"#bbbbbb\" opaque\n",
              Num(kTop - static_cast<double>(p) * (row_height + kGap)));
        }
        b += p + 1 == panels.size() ? "set xlabel \"t [s]\"\n" : "unset xlabel\n";
        b += fmt::format("set ylabel {}\n", Q(panel.ylabel));
        b += p == 0 ? fmt::format("set title {}\n",
                                  Q(window ? fmt::format("full rate, {}–{} s", Num(w0), Num(w1))
                                           : fmt::format("whole run: {} min–max bands and means",
                                                         BinText(*g.trace))))
                    : "unset title\n";
        std::vector<std::string> extent_columns;
        for (const int s : panel.signals) {
          const std::string name = cols[1 + 3 * static_cast<std::size_t>(s)];  // "<signal>_min"
          const std::string signal = name.substr(0, name.size() - 4);
          if (window) {
            extent_columns.push_back(signal);
          } else {
            extent_columns.push_back(signal + "_min");
            extent_columns.push_back(signal + "_max");
          }
        }
        const std::optional<std::pair<double, double>> extent =
            window ? Extent(*g.window, window_rows, extent_columns)
                   : Extent(*g.trace, fit_rows, extent_columns);
        b += extent ? YRange(*extent) : "set yrange [*:*]\n";
        std::string plot;
        for (std::size_t k = 0; k < panel.signals.size(); ++k) {
          const int s = panel.signals[k];
          const std::string colour = channel_colour(panel, k);
          const std::string sep = plot.empty() ? "plot " : ", \\\n  ";
          if (window) {
            plot += fmt::format("{}\"{}.dat\" index 1 using 1:{} with lines {} notitle", sep, f.id,
                                2 + s, LineStyle(colour, 1.0));
          } else {
            plot += fmt::format(
                "{}\"{}.dat\" index 0 using 1:{}:{} with filledcurves fc rgb {} fillstyle "
                "transparent solid 0.35 noborder notitle, \\\n  \"\" index 0 using 1:{} with "
                "lines {} title {}",
                sep, f.id, 2 + 3 * s, 4 + 3 * s, Q(colour), 3 + 3 * s, LineStyle(colour, 0.8),
                Q(names[static_cast<std::size_t>(s)]));
          }
        }
        b += plot + "\n";
      }
    }
    b += "unset multiplot\n";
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
  // The SVG's text is in the units of its 1200-px view box, which the page shows at about that
  // width; pngcairo's points come out larger, so the SVG takes a larger size to read the same.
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
  return s;
}

}  // namespace rotorlab::report
