#pragma once
// The summary tables for papers (issue 17, docs/report.md#tables): per study and scenario,
// tables/<study>.<scenario>.tex (LaTeX with booktabs: \toprule, \midrule, \bottomrule; each value
// as mean ± the half-width of its 95 % confidence interval over the seeds; units in the header)
// and tables/<study>.<scenario>.csv (the same numbers unrounded, mean and half-width in columns of
// their own). From summary.json only; a sweep's rows are its grid points × controllers.

#include <string>
#include <vector>

#include "rotorlab/report/results.h"

namespace rotorlab::report {

struct TableFile {
  std::string stem;  // "<study>.<scenario>"
  std::string tex;
  std::string csv;
};

std::vector<TableFile> FormatTables(const Results& results);

// "0.145 ± 0.022" style rounding: the half-width to two significant digits and the mean to the
// same decimal place; without a half-width, the mean to three significant digits. {mean, half}.
std::pair<std::string, std::string> RoundWithInterval(double mean, std::optional<double> half);

}  // namespace rotorlab::report
