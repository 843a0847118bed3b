#pragma once
// The report's figures (issue 6, docs/report.md#figures), planned from the result files: for each
// figure its gnuplot data file (numbers copied from trace.csv, trace_window.csv, metrics.csv and
// summary.json) and the gnuplot commands that draw it. gnuplot.h renders them as PNG and SVG.
//
// Per study and scenario: position (x, y, z and the error norm against the reference, the
// disturbance onset marked; the error norm alone when more than kMaxOverlaid controllers share
// the plot), the linear velocities (circle, diamond), the step response with its settling band and
// overshoot (step scenarios) and the metric bars with 95 % confidence intervals over the seeds.
// Per scenario, once: the position estimator (true, GPS and estimated z and v_z) and the
// disturbance observer (true and estimated d per channel). Per scenario x controller, once, for the
// studies with at most kMaxOverlaid controllers: the 3-D trajectory and the rotor speeds and
// inputs with their full-rate zoom. Every controller keeps one colour in every figure.

#include <cstddef>
#include <string>
#include <vector>

#include "rotorlab/report/results.h"

namespace rotorlab::report {

// Above this many controllers a study's time plots show the error norm only, and its groups get no
// per-controller figures (they would repeat the studies that show them).
inline constexpr std::size_t kMaxOverlaid = 4;

struct Figure {
  std::string id;       // file stem in figures/ and the HTML anchor, e.g. "s1-paper.smc.inputs"
  std::string section;  // where the HTML places it: "<study>/<scenario>"
  std::string title;    // the figure's title line: scenario, controller(s), seed
  std::string caption;  // how to read it (plain text)
  std::string sources;  // the files its numbers come from, relative to the results folder
  int width_px = 1200;
  int height_px = 800;
  std::string
      data;  // <id>.dat: comma-separated, '#' comment lines, blocks split by two blank lines
  std::string body;  // gnuplot commands that draw it once a terminal is set
};

struct FigurePlan {
  std::vector<Figure> figures;
  std::vector<std::string> notes;  // what was left out, and why
};

FigurePlan PlanFigures(const Results& results);

// The colour of a controller label, the same in every figure: one of 20, chosen so that the
// controllers of each study differ (the first study's take the first colours). "#rrggbb".
std::string ControllerColour(const Results& results, const std::string& controller);

// The complete gnuplot script of a figure: it draws the body three times, into <id>.png
// (pngcairo), <id>.svg and <id>.pdf (pdfcairo, vector, for LaTeX), reading <id>.dat from the
// working directory.
std::string FigureScript(const Figure& figure);

}  // namespace rotorlab::report
