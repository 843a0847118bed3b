// io/trace_writer: the figure traces of a run (issue 6) on hand-built logs with closed-form bin
// statistics, and docs/experiment-output.md in step with their columns.

#include "rotorlab/io/trace_writer.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "rotorlab/core/sim_log.h"

namespace rotorlab::io {
namespace {

// A log of `rows` rows at `hz`; `fill(row, log)` sets the columns of each row (t is set here, every
// other column defaults to 0).
SimLog MakeLog(std::size_t rows, double hz,
               const std::function<void(std::size_t, SimLog&)>& fill = nullptr) {
  SimLog log(rows);
  for (std::size_t r = 0; r < rows; ++r) {
    if (!log.BeginRow()) ADD_FAILURE() << "log full at row " << r;
    for (std::size_t c = 0; c < kLogColumnCount; ++c) log.Set(static_cast<LogColumn>(c), 0.0);
    log.Set(LogColumn::kT, static_cast<double>(r) / hz);
    if (fill) fill(r, log);
  }
  return log;
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  std::size_t Col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return i;
    }
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  double At(std::size_t row, const std::string& name) const {
    return std::stod(rows.at(row).at(Col(name)));
  }
};

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

Csv Parse(const std::string& text) {
  Csv csv;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) {
    if (csv.header.empty()) {
      csv.header = Split(line);
    } else {
      csv.rows.push_back(Split(line));
      EXPECT_EQ(csv.rows.back().size(), csv.header.size()) << line;
    }
  }
  return csv;
}

TEST(TraceWriter, StrideIsTheLogRateOverTheTraceRate) {
  TraceOptions options;  // 10 Hz
  EXPECT_EQ(TraceStride(MakeLog(2001, 1000.0), options), 100u);
  EXPECT_EQ(TraceStride(MakeLog(201, 100.0), options), 10u);
  EXPECT_EQ(TraceStride(MakeLog(41, 8.0), options), 1u);  // slower than the trace: every row
  EXPECT_EQ(TraceStride(MakeLog(1, 1000.0), options), 1u);
  options.trace_hz = 30.0;  // 1000/30 = 33.3 rows: the nearest whole number
  EXPECT_EQ(TraceStride(MakeLog(2001, 1000.0), options), 33u);
}

// A 500-Hz square wave in U2, a ramp in Omega1 and in x: the point samples are the log's values at
// the trace rows, the envelope of the square wave is [-1, 1] with mean 0 (a point sample would
// always read +1: aliasing), and the ramp's bin statistics are those of the bin's row indices.
TEST(TraceWriter, PointSamplesAndBinStatisticsMatchTheClosedForm) {
  const std::size_t rows = 2001;  // 2 s at 1 kHz
  const SimLog log = MakeLog(rows, 1000.0, [](std::size_t r, SimLog& l) {
    const double t = static_cast<double>(r) / 1000.0;
    l.Set(LogColumn::kX, 3.0 * t);
    l.Set(LogColumn::kZRef, 1.0 + t);
    l.Set(LogColumn::kU2, r % 2 == 0 ? 1.0 : -1.0);
    l.Set(LogColumn::kOmega1, 100.0 + static_cast<double>(r));
    l.Set(LogColumn::kDx, 0.5);
  });
  const Csv csv = Parse(FormatTraceCsv(log));
  ASSERT_EQ(csv.rows.size(), 21u);  // rows 0, 100, ..., 2000
  for (std::size_t k = 0; k < csv.rows.size(); ++k) {
    const std::size_t r = 100 * k;
    const double t = static_cast<double>(r) / 1000.0;
    EXPECT_EQ(csv.rows[k][csv.Col("t")], fmt::format("{}", t));  // exact
    EXPECT_NEAR(csv.At(k, "x"), 3.0 * t, 1e-5 * (1.0 + 3.0 * t));
    EXPECT_NEAR(csv.At(k, "z_ref"), 1.0 + t, 1e-5);
    EXPECT_EQ(csv.At(k, "U2_min"), -1.0);
    EXPECT_EQ(csv.At(k, "U2_max"), 1.0);
    EXPECT_NEAR(csv.At(k, "U2_mean"), 0.0, 0.021) << k;  // at most one unpaired row per bin
    EXPECT_EQ(csv.At(k, "d_x_mean"), 0.5);
    // The bin of row r: rows r - 50 ... r + 49, the first from 0 and the last to the end.
    const std::size_t lo = r >= 50 ? r - 50 : 0;
    const std::size_t hi = r + 100 >= rows ? rows - 1 : r + 49;
    EXPECT_NEAR(csv.At(k, "Omega1_min"), 100.0 + static_cast<double>(lo), 1e-9) << k;
    EXPECT_NEAR(csv.At(k, "Omega1_max"), 100.0 + static_cast<double>(hi), 1e-9) << k;
    EXPECT_NEAR(csv.At(k, "Omega1_mean"), 100.0 + 0.5 * static_cast<double>(lo + hi), 1e-3) << k;
  }
}

// Every log row is in exactly one bin: a single spike shows in one bin's maximum, wherever it is.
TEST(TraceWriter, BinsTileTheLog) {
  const std::size_t rows = 1037;  // not a whole number of bins
  for (const std::size_t spike : {std::size_t{0}, std::size_t{49}, std::size_t{50},
                                  std::size_t{549}, std::size_t{550}, std::size_t{1036}}) {
    const SimLog log = MakeLog(rows, 1000.0, [&](std::size_t r, SimLog& l) {
      l.Set(LogColumn::kU1, r == spike ? 7.0 : 0.0);
    });
    const Csv csv = Parse(FormatTraceCsv(log));
    int hits = 0;
    for (std::size_t k = 0; k < csv.rows.size(); ++k) hits += csv.At(k, "U1_max") == 7.0 ? 1 : 0;
    EXPECT_EQ(hits, 1) << "spike at row " << spike;
  }
}

TEST(TraceWriter, NonFiniteValuesStayVisible) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const SimLog log = MakeLog(301, 1000.0, [&](std::size_t r, SimLog& l) {
    l.Set(LogColumn::kZHat, r < 150 ? nan : 2.0);    // before the first fix
    l.Set(LogColumn::kDhatZ, r == 120 ? nan : 1.0);  // one bad sample in the second bin
  });
  const Csv csv = Parse(FormatTraceCsv(log));
  ASSERT_EQ(csv.rows.size(), 4u);
  EXPECT_EQ(csv.rows[0][csv.Col("z_hat")], "nan");
  EXPECT_EQ(csv.rows[1][csv.Col("z_hat")], "nan");
  EXPECT_EQ(csv.rows[2][csv.Col("z_hat")], "2");
  EXPECT_EQ(csv.rows[0][csv.Col("dhat_z_mean")], "1");
  EXPECT_EQ(csv.rows[1][csv.Col("dhat_z_mean")], "nan");
  EXPECT_EQ(csv.rows[2][csv.Col("dhat_z_mean")], "1");
}

TEST(TraceWriter, SixSignificantDigits) {
  const SimLog log = MakeLog(2, 1000.0, [](std::size_t, SimLog& l) {
    l.Set(LogColumn::kY, 0.123456789);
    l.Set(LogColumn::kVz, -1234567.0);
  });
  const Csv csv = Parse(FormatTraceCsv(log));
  EXPECT_EQ(csv.rows[0][csv.Col("y")], "0.123457");
  EXPECT_EQ(csv.rows[0][csv.Col("vz")], "-1.23457e+06");
}

TEST(TraceWriter, WindowIsEveryRowAroundTheOnset) {
  ScenarioParams scenario;
  scenario.horizon_s = 100.0;
  EXPECT_TRUE(scenario.disturbances.empty());
  TraceWindow w = DefaultTraceWindow(scenario, 100.0);
  EXPECT_EQ(w.begin_s, 0.0);  // no onset: the start of the run
  EXPECT_EQ(w.end_s, 1.0);

  const SimLog log = MakeLog(3001, 1000.0, [](std::size_t r, SimLog& l) {
    l.Set(LogColumn::kU3, static_cast<double>(r));
  });
  const Csv csv = Parse(FormatTraceWindowCsv(log, {1.25, 1.5}));
  EXPECT_EQ(fmt::format("{}", fmt::join(csv.header, ",")),
            "t,U1,U2,U3,U4,Omega1,Omega2,Omega3,Omega4");
  ASSERT_EQ(csv.rows.size(), 251u);  // 1.250 ... 1.500 s at 1 kHz, both ends included
  for (std::size_t k = 0; k < csv.rows.size(); ++k) {
    EXPECT_EQ(csv.At(k, "U3"), 1250.0 + static_cast<double>(k));
  }
}

TEST(TraceWriter, WindowStartsBeforeTheOnsetAndEndsInsideTheLog) {
  ScenarioParams scenario;
  scenario.horizon_s = 100.0;
  PayloadParams payload;
  payload.start_s = 40.0;
  scenario.disturbances.push_back(payload);
  const TraceOptions options;  // 1 s, from 0.25 s before the onset
  TraceWindow w = DefaultTraceWindow(scenario, 100.0, options);
  EXPECT_DOUBLE_EQ(w.begin_s, 39.75);
  EXPECT_DOUBLE_EQ(w.end_s, 40.75);
  w = DefaultTraceWindow(scenario, 12.5, options);  // the run diverged at 12.5 s
  EXPECT_DOUBLE_EQ(w.begin_s, 11.5);
  EXPECT_DOUBLE_EQ(w.end_s, 12.5);
  w = DefaultTraceWindow(scenario, 0.4, options);  // shorter than the window
  EXPECT_DOUBLE_EQ(w.begin_s, 0.0);
}

TEST(TraceWriter, WritesBothFilesIntoTheRunFolder) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / fmt::format("rotorlab_trace_{}", ::getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  ScenarioParams scenario;
  scenario.horizon_s = 2.0;
  const SimLog log = MakeLog(2001, 1000.0);
  WriteRunTraces(dir, scenario, log);
  std::ifstream trace(dir / "trace.csv"), window(dir / "trace_window.csv");
  std::stringstream a, b;
  a << trace.rdbuf();
  b << window.rdbuf();
  EXPECT_EQ(a.str(), FormatTraceCsv(log));
  EXPECT_EQ(b.str(), FormatTraceWindowCsv(log, {0.0, 1.0}));
  std::filesystem::remove_all(dir);
}

TEST(TraceWriterDoc, ExperimentOutputNamesEveryTraceColumn) {
  std::ifstream in("docs/experiment-output.md");  // tests run from the repository root
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  ASSERT_FALSE(doc.empty()) << "docs/experiment-output.md not found";
  const SimLog log = MakeLog(2, 1000.0);
  for (const std::string& file : {FormatTraceCsv(log), FormatTraceWindowCsv(log, {0.0, 1.0})}) {
    for (const std::string& column : Split(file.substr(0, file.find('\n')))) {
      // Families are documented once: `U1_min` ... as `<input>_min`; the plain names as they are.
      const bool family = column.starts_with("U") && column.find('_') != std::string::npos;
      const bool rotor = column.starts_with("Omega") && column.find('_') != std::string::npos;
      const bool mean =
          column.ends_with("_mean") && (column.starts_with("d_") || column.starts_with("dhat_"));
      if (family || rotor || mean) continue;
      EXPECT_NE(doc.find(fmt::format("`{}`", column)), std::string::npos)
          << "docs/experiment-output.md does not name `" << column << "`";
    }
  }
  for (const char* pattern :
       {"`<input>_min`, `<input>_mean`, `<input>_max`", "`<d>_mean`", "## Figure traces"}) {
    EXPECT_NE(doc.find(pattern), std::string::npos) << pattern;
  }
}

}  // namespace
}  // namespace rotorlab::io
