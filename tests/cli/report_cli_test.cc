// `rotorlab report` and `rotorlab run --report` as a user runs them (issue 6): a tiny experiment
// (S1 with its disturbance moved to 4 s, and the S7 step; two controllers, two seeds, 8 s), then
// every figure as PNG and SVG, the figures' data against the files they come from (and a trace
// against the log of its run), the page opened by a headless Chromium (the DOM holds every table
// and figure, the screenshot is not blank) and a second report identical to the first; and, on
// small hand-written folders, bad input and a missing or failing gnuplot.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <unordered_set>
#include <vector>

#if defined(ROTORLAB_HAVE_ZLIB)
#include <zlib.h>
#endif

#include "cli_runner.h"
#include "figure_data.h"
#include "rotorlab/core/fnv1a.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using rotorlab::cli_test::Lines;
using rotorlab::cli_test::ReadFile;
using rotorlab::cli_test::Result;

// ---------------------------------------------------------------- CSV and data files

using rotorlab::test_support::CommaFields;
using rotorlab::test_support::DataBlock;

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t Col(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return static_cast<std::size_t>(it - header.begin());
  }
  double At(std::size_t row, const std::string& name) const {
    return std::stod(rows.at(row).at(Col(name)));
  }
};

Table ReadCsv(const fs::path& path) {
  Table t;
  std::stringstream ss(ReadFile(path));
  std::string line;
  while (std::getline(ss, line)) {
    if (t.header.empty()) {
      t.header = CommaFields(line);
    } else {
      t.rows.push_back(CommaFields(line));
    }
  }
  return t;
}

std::vector<DataBlock> ReadDat(const fs::path& path) {
  return rotorlab::test_support::ParseDataBlocks(ReadFile(path));
}

// ---------------------------------------------------------------- PNG

struct Png {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::size_t colours = 0;      // distinct RGB values (counted up to 5000)
  double off_background = 0.0;  // share of pixels that differ from the top-left one
  bool decoded = false;
  std::vector<unsigned char> image;  // the unfiltered pixels, row by row
};

std::uint32_t Be32(const std::string& s, std::size_t at) {
  return (static_cast<std::uint32_t>(static_cast<unsigned char>(s[at])) << 24) |
         (static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 1])) << 16) |
         (static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 2])) << 8) |
         static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 3]));
}

// Size from IHDR; with zlib, the pixels of an 8-bit, non-interlaced grey/RGB/RGBA image
// (gnuplot's pngcairo and Chromium's screenshots) are inflated and unfiltered for their statistics.
Png ReadPng(const fs::path& path) {
  Png png;
  const std::string s = ReadFile(path);
  if (s.size() < 33 || s.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || s.compare(12, 4, "IHDR") != 0) {
    return png;
  }
  png.width = Be32(s, 16);
  png.height = Be32(s, 20);
#if defined(ROTORLAB_HAVE_ZLIB)
  const int depth = static_cast<unsigned char>(s[24]);
  const int type = static_cast<unsigned char>(s[25]);
  const int interlace = static_cast<unsigned char>(s[28]);
  const int channels = type == 0 ? 1 : type == 2 ? 3 : type == 4 ? 2 : type == 6 ? 4 : 0;
  if (depth != 8 || channels == 0 || interlace != 0) return png;
  std::string idat;
  for (std::size_t at = 8; at + 12 <= s.size();) {
    const std::uint32_t length = Be32(s, at);
    const std::string type_name = s.substr(at + 4, 4);
    if (type_name == "IDAT") idat += s.substr(at + 8, length);
    if (type_name == "IEND") break;
    at += 12 + length;
  }
  const std::size_t stride = static_cast<std::size_t>(png.width) * channels;
  std::vector<unsigned char> raw((stride + 1) * png.height);
  uLongf size = raw.size();
  if (uncompress(raw.data(), &size, reinterpret_cast<const Bytef*>(idat.data()), idat.size()) !=
          Z_OK ||
      size != raw.size()) {
    return png;
  }
  std::vector<unsigned char> image(stride * png.height);
  for (std::size_t y = 0; y < png.height; ++y) {
    const unsigned char filter = raw[y * (stride + 1)];
    const unsigned char* in = &raw[y * (stride + 1) + 1];
    unsigned char* out = &image[y * stride];
    const unsigned char* up = y > 0 ? &image[(y - 1) * stride] : nullptr;
    for (std::size_t x = 0; x < stride; ++x) {
      const int a = x >= static_cast<std::size_t>(channels) ? out[x - channels] : 0;
      const int b = up != nullptr ? up[x] : 0;
      const int c = up != nullptr && x >= static_cast<std::size_t>(channels) ? up[x - channels] : 0;
      int predictor = 0;
      switch (filter) {
        case 1:
          predictor = a;
          break;
        case 2:
          predictor = b;
          break;
        case 3:
          predictor = (a + b) / 2;
          break;
        case 4: {
          const int p = a + b - c;
          const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
          predictor = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
          break;
        }
        default:
          break;
      }
      out[x] = static_cast<unsigned char>(in[x] + predictor);
    }
  }
  const auto rgb = [&](std::size_t i) {
    const unsigned char* p = &image[i * channels];
    return channels >= 3 ? (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | p[2]
                         : std::uint32_t{p[0]} * 0x010101u;
  };
  std::unordered_set<std::uint32_t> seen;
  const std::uint32_t background = rgb(0);
  std::size_t off = 0;
  const std::size_t pixels = static_cast<std::size_t>(png.width) * png.height;
  for (std::size_t i = 0; i < pixels; ++i) {
    const std::uint32_t v = rgb(i);
    off += v != background ? 1 : 0;
    if (seen.size() < 5000) seen.insert(v);
  }
  png.colours = seen.size();
  png.off_background = static_cast<double>(off) / static_cast<double>(pixels);
  png.decoded = true;
  png.image = std::move(image);
#endif
  return png;
}

// Not blank: many colours and a fair share of the canvas drawn on. Without zlib only the size and
// the file's weight are checked.
void ExpectNotBlank(const fs::path& path, std::uint32_t width, std::uint32_t min_height) {
  const Png png = ReadPng(path);
  EXPECT_EQ(png.width, width) << path;
  EXPECT_GE(png.height, min_height) << path;
  EXPECT_GT(fs::file_size(path), 20000u) << path;
#if defined(ROTORLAB_HAVE_ZLIB)
  ASSERT_TRUE(png.decoded) << path;
  EXPECT_GE(png.colours, 20u) << path;
  EXPECT_GT(png.off_background, 0.02) << path;
  EXPECT_LT(png.off_background, 0.9) << path;
#endif
}

// ---------------------------------------------------------------- the fixture

bool HaveChromium() {
  return std::system("command -v chromium >/dev/null 2>&1") == 0;
}

// Headless Chromium on a page, bounded in time, with every network request made to fail (a proxy
// that is not there, names that do not resolve), so that a page that needs the network shows it.
// `what`: "--dump-dom" (written to `out`) or "--screenshot=<file>".
int Chromium(const fs::path& scratch, const std::string& url, const std::string& what,
             const fs::path& out, const std::string& size = "1280,800") {
  static int n = 0;
  const fs::path profile = scratch / ("chromium-profile-" + std::to_string(++n));
  fs::create_directories(profile);
  const std::string cmd =
      "timeout 90 chromium --headless --no-sandbox --disable-gpu --disable-background-networking "
      "--disable-component-update --disable-sync --no-first-run --hide-scrollbars "
      "--proxy-server=http://127.0.0.1:9 --host-resolver-rules=\"MAP * ~NOTFOUND\" "
      "--virtual-time-budget=4000 --user-data-dir=" +
      profile.string() + " --window-size=" + size + " " + what + " '" + url + "' > " +
      out.string() + " 2> " + (scratch / "chromium.err").string() + " </dev/null";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The viewer page in Chromium at `hash`: the title and #viewer-status of its DOM once loaded.
std::pair<std::string, std::string> ViewerDom(const fs::path& scratch, const fs::path& page,
                                              const std::string& hash) {
  const fs::path dom = scratch / "viewer-dom.html";
  EXPECT_EQ(Chromium(scratch, "file://" + fs::absolute(page).string() + hash, "--dump-dom", dom), 0)
      << ReadFile(scratch / "chromium.err");
  const std::string html = ReadFile(dom);
  std::smatch title, status;
  std::regex_search(html, title, std::regex("<title>([^<]*)</title>"));
  std::regex_search(html, status, std::regex("id=\"viewer-status\"[^>]*>([^<]*)<"));
  return {title.size() > 1 ? title[1].str() : "", status.size() > 1 ? status[1].str() : ""};
}

int Shell(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class ReportCli : public rotorlab::cli_test::CliTest {
 protected:
  // One experiment for the whole suite: its runs and its report take seconds.
  static void SetUpTestSuite() {
    shared_ = fs::temp_directory_path() / ("rotorlab-ReportCli-" + std::to_string(::getpid()));
    fs::remove_all(shared_);
    fs::create_directories(shared_);
    std::ofstream(shared_ / "tiny.yaml")
        << "name: tiny\n"
           "description: \"report test: S1 with an early disturbance and the S7 step\"\n"
           "seeds: {first: 1, count: 2}\n"
           "baseline: fsmc\n"
           "set: [horizon_s=8]\n"
           "scenarios:\n"
           "  - {builtin: s1-paper, label: s1-paper, set: [disturbances.0.start_s=4]}\n"
           "  - s7-step\n"
           "controllers: [fsmc, dlsdf]\n";
    const fs::path out = shared_ / "out";
    run_exit_ =
        Shell(std::string(ROTORLAB_CLI) + " run " + (shared_ / "tiny.yaml").string() + " --out " +
              out.string() + " --jobs 2 --report > " + (shared_ / "run.out").string() + " 2> " +
              (shared_ / "run.err").string() + " </dev/null");
  }
  static void TearDownTestSuite() { fs::remove_all(shared_); }

  void SetUp() override {
    CliTest::SetUp();
    ASSERT_EQ(run_exit_, 0) << ReadFile(shared_ / "run.err");
  }

  static fs::path Out() { return shared_ / "out"; }

  // The figure ids in report.html, in page order.
  static std::vector<std::string> FigureIds(const std::string& html) {
    std::vector<std::string> ids;
    const std::regex re("<figure class=\"fig\" id=\"fig-([^\"]+)\">");
    for (auto it = std::sregex_iterator(html.begin(), html.end(), re); it != std::sregex_iterator();
         ++it) {
      ids.push_back((*it)[1]);
    }
    return ids;
  }

  // The parts of the one test below (gtest_discover_tests runs every test in a process of its
  // own, so each test would run the experiment and its report again).
  void CheckEveryFigureIsDrawn();
  void CheckFigureDataHoldTheNumbersOfTheResultFiles();
  void CheckChromiumShowsTheTablesAndEveryFigure();
  void CheckPapersPagesAndViewer();

  static inline fs::path shared_;
  static inline int run_exit_ = -1;
};

TEST_F(ReportCli, TinyExperimentReport) {
  {
    SCOPED_TRACE("every figure as PNG and SVG; a second report identical");
    ASSERT_NO_FATAL_FAILURE(CheckEveryFigureIsDrawn());
  }
  {
    SCOPED_TRACE("figure data against the result files; a trace against its log");
    ASSERT_NO_FATAL_FAILURE(CheckFigureDataHoldTheNumbersOfTheResultFiles());
  }
  {
    SCOPED_TRACE("headless Chromium");
    ASSERT_NO_FATAL_FAILURE(CheckChromiumShowsTheTablesAndEveryFigure());
  }
  {
    SCOPED_TRACE("PDF figures, LaTeX tables, study pages, the experiment's viewer");
    ASSERT_NO_FATAL_FAILURE(CheckPapersPagesAndViewer());
  }
}

void ReportCli::CheckPapersPagesAndViewer() {
  for (const std::string& id : FigureIds(ReadFile(Out() / "report-tiny.html"))) {
    const std::string pdf = ReadFile(Out() / "figures" / (id + ".pdf"));
    EXPECT_TRUE(pdf.starts_with("%PDF-")) << id;
    EXPECT_GT(pdf.size(), 5000u) << id;
  }
  for (const char* stem : {"tiny.s1-paper", "tiny.s7-step"}) {
    const std::string tex = ReadFile(Out() / "tables" / (std::string(stem) + ".tex"));
    for (const char* rule :
         {"\\toprule", "\\midrule", "\\bottomrule", "\\texttt{fsmc}", "\\texttt{dlsdf}"}) {
      EXPECT_NE(tex.find(rule), std::string::npos) << stem << ": " << rule;
    }
    // Values with their half-widths where the seeds differ; the noise-free step's runs are
    // identical, so its values stand alone.
    EXPECT_EQ(tex.find(" \\pm ") != std::string::npos, std::string(stem) == "tiny.s1-paper")
        << stem;
    EXPECT_NE(tex.find("(m)"), std::string::npos) << stem;  // units in the header
    const Table csv = ReadCsv(Out() / "tables" / (std::string(stem) + ".csv"));
    ASSERT_EQ(csv.rows.size(), 2u) << stem;
    EXPECT_EQ(csv.header.at(0), "study");
  }
  // The table's mean is summary.json's.
  const json summary = json::parse(ReadFile(Out() / "summary.json"));
  const Table csv = ReadCsv(Out() / "tables" / "tiny.s1-paper.csv");
  for (const json& g : summary["groups"]) {
    if (g["scenario"] != "s1-paper") continue;
    for (std::size_t r = 0; r < csv.rows.size(); ++r) {
      if (csv.rows[r][csv.Col("controller")] != g["controller"]) continue;
      EXPECT_EQ(csv.At(r, "rmse_pos_m mean [m]"), g["metrics"]["rmse_pos_m"]["mean"].get<double>());
    }
  }
  // report.html stays small and links each study page; the viewer is beside it.
  EXPECT_LT(fs::file_size(Out() / "report.html"), 5u * 1024 * 1024);
  const std::string html = ReadFile(Out() / "report.html");
  EXPECT_NE(html.find("href=\"report-tiny.html#fig-s1-paper.tiny.position\""), std::string::npos);
  EXPECT_NE(html.find("href=\"view.html#scenario=s7-step\""), std::string::npos);
  ASSERT_TRUE(fs::exists(Out() / "view.html"));
  if (!HaveChromium()) GTEST_SKIP() << "chromium is not installed (scripts/setup installs it)";
  const auto [title, status] = ViewerDom(dir_, Out() / "view.html", "#scenario=s7-step&t=2");
  EXPECT_TRUE(title.starts_with("rotorlab view")) << title;
  EXPECT_EQ(status, "ready: 81 samples");  // 8 s of trace at 10 Hz, both ends
}

void ReportCli::CheckEveryFigureIsDrawn() {
  const std::string out = ReadFile(shared_ / "run.out");
  EXPECT_NE(out.find("report: 13 figures, 2 tables, 2 pages, 3-D viewer view.html -> "),
            std::string::npos)
      << out;
  EXPECT_EQ(ReadFile(shared_ / "run.err").find("gnuplot:"), std::string::npos)
      << "gnuplot warned:\n"
      << ReadFile(shared_ / "run.err");
  const std::vector<std::string> ids = FigureIds(ReadFile(Out() / "report-tiny.html"));
  const std::set<std::string> expected = {
      "s1-paper.tiny.position",    "s1-paper.tiny.metrics",    "s1-paper.dlsdf.estimator",
      "s1-paper.dlsdf.observer",   "s1-paper.fsmc.trajectory", "s1-paper.fsmc.inputs",
      "s1-paper.dlsdf.trajectory", "s1-paper.dlsdf.inputs",    "s7-step.tiny.position",
      "s7-step.tiny.step",         "s7-step.tiny.metrics",     "s7-step.fsmc.inputs",
      "s7-step.dlsdf.inputs"};
  EXPECT_EQ(std::set<std::string>(ids.begin(), ids.end()), expected);
  EXPECT_EQ(ids.size(), expected.size());  // each once
  for (const std::string& id : ids) {
    const fs::path base = Out() / "figures" / id;
    for (const char* ext : {".dat", ".gp", ".png", ".svg"}) {
      EXPECT_TRUE(fs::exists(base.string() + ext)) << id << ext;
    }
    const std::string script = ReadFile(base.string() + ".gp");
    const std::smatch size = [&] {
      std::smatch m;
      std::regex_search(script, m, std::regex("pngcairo size (\\d+),(\\d+)"));
      return m;
    }();
    ASSERT_EQ(size.size(), 3u) << id;
    const auto width = static_cast<std::uint32_t>(std::stoul(size[1]));
    const auto height = static_cast<std::uint32_t>(std::stoul(size[2]));
    ExpectNotBlank(base.string() + ".png", width, height);
    const std::string svg = ReadFile(base.string() + ".svg");
    EXPECT_NE(svg.find("<svg"), std::string::npos) << id;
    EXPECT_GT(svg.size(), 10000u) << id;
  }
  // The title says scenario, controller(s) and seed.
  const std::string inputs = ReadFile(Out() / "figures" / "s1-paper.fsmc.inputs.gp");
  EXPECT_NE(inputs.find("s1-paper × fsmc, seed 1"), std::string::npos);

  // The report is a function of the files: drawn again by `rotorlab report`, the page is the
  // same byte for byte.
  const std::string before = ReadFile(Out() / "report.html");
  const Result again = Run("report " + Out().string() + " --jobs 2");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("report: 13 figures, 2 tables, 2 pages, 3-D viewer view.html -> "),
            std::string::npos)
      << again.out;
  EXPECT_EQ(ReadFile(Out() / "report.html"), before);
}

// Spot checks of the issue: the figures hold the numbers of the files they are drawn from, and
// the traces hold those of the log.
void ReportCli::CheckFigureDataHoldTheNumbersOfTheResultFiles() {
  int rows_checked = 0;
  std::map<fs::path, Table> tables;
  for (const auto& entry : fs::directory_iterator(Out() / "figures")) {
    if (entry.path().extension() != ".dat") continue;
    for (const DataBlock& block : ReadDat(entry.path())) {
      const std::size_t at = block.source.find(": runs/");
      if (at == std::string::npos) continue;
      const fs::path file = Out() / block.source.substr(at + 2);
      if (!tables.contains(file)) tables[file] = ReadCsv(file);
      const Table& t = tables[file];
      std::map<std::string, std::size_t> row_of_t;
      for (std::size_t r = 0; r < t.rows.size(); ++r) row_of_t[t.rows[r][0]] = r;
      for (std::size_t k = 0; k < block.rows.size(); k += 7) {  // every 7th row
        const auto& row = block.rows[k];
        const auto it = row_of_t.find(row.at(0));
        ASSERT_NE(it, row_of_t.end()) << entry.path() << ": t = " << row[0];
        for (std::size_t c = 0; c < block.columns.size(); ++c) {
          if (block.columns[c] == "error_norm") continue;
          EXPECT_EQ(row.at(c), t.rows[it->second][t.Col(block.columns[c])])
              << entry.path().filename() << " " << block.columns[c] << " t=" << row[0];
        }
        ++rows_checked;
      }
    }
  }
  EXPECT_GT(rows_checked, 300);

  // The bars: summary.json's mean and interval, the mean of the group's rows of metrics.csv.
  const json summary = json::parse(ReadFile(Out() / "summary.json"));
  const Table metrics = ReadCsv(Out() / "metrics.csv");
  int bars = 0;
  for (const DataBlock& block : ReadDat(Out() / "figures" / "s1-paper.tiny.metrics.dat")) {
    const std::string metric = block.source.substr(0, block.source.find(':'));
    for (const auto& row : block.rows) {
      const std::string& controller = row.at(1);
      const json* g = nullptr;
      for (const json& group : summary["groups"]) {
        if (group["scenario"] == "s1-paper" && group["controller"] == controller) g = &group;
      }
      ASSERT_NE(g, nullptr) << controller;
      const json& stats = (*g)["metrics"][metric];
      if (stats["mean"].is_null()) {
        EXPECT_EQ(row.at(2), "") << metric;
        continue;
      }
      EXPECT_EQ(std::stod(row.at(2)), stats["mean"].get<double>()) << metric;
      double sum = 0.0;
      int n = 0;
      for (std::size_t r = 0; r < metrics.rows.size(); ++r) {
        if (metrics.rows[r][metrics.Col("scenario")] != "s1-paper" ||
            metrics.rows[r][metrics.Col("controller")] != controller) {
          continue;
        }
        sum += metrics.At(r, metric);
        ++n;
      }
      ASSERT_EQ(n, 2);
      EXPECT_NEAR(std::stod(row.at(2)), sum / n, 1e-12 * (1.0 + std::abs(sum))) << metric;
      ASSERT_TRUE(stats["ci95"].is_array());
      EXPECT_EQ(std::stod(row.at(3)), stats["ci95"][0].get<double>()) << metric;
      EXPECT_EQ(std::stod(row.at(4)), stats["ci95"][1].get<double>()) << metric;
      ++bars;
    }
  }
  // Six metrics x two controllers; deviated_time_s is undefined in an 8-s run (the deviation
  // detector starts at 15 s), so its bars are "n/a".
  EXPECT_EQ(bars, 10);

  // The trace against the 1-kHz log of the same run (`simulate` repeats it exactly from its
  // scenario.yaml): point samples to six digits, each bin's envelope the log's minimum and
  // maximum over the bin's rows.
  const fs::path run = Out() / "runs" / "s1-paper" / "fsmc" / "seed-1";
  const Result sim =
      Run("simulate " + (run / "scenario.yaml").string() + " --out " + (dir_ / "sim").string());
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const Table log = ReadCsv(dir_ / "sim" / "log.csv");
  const Table trace = ReadCsv(run / "trace.csv");
  ASSERT_EQ(trace.rows.size(), 81u);  // 8 s at 10 Hz, both ends
  for (const std::size_t k : {std::size_t{0}, std::size_t{37}, std::size_t{41}, std::size_t{80}}) {
    const std::size_t r = 100 * k;
    EXPECT_EQ(trace.rows[k][0], log.rows[r][0]);
    for (const char* c : {"x", "z", "vy", "z_ref", "z_hat", "gps_z"}) {
      const double want = log.At(r, c);
      EXPECT_NEAR(trace.At(k, c), want, 5e-6 * std::abs(want) + 1e-300) << c << " k=" << k;
    }
    const std::size_t lo = r >= 50 ? r - 50 : 0;
    const std::size_t hi = k == 80 ? log.rows.size() : r + 50;
    for (const char* c : {"U2", "U3", "Omega1"}) {
      double mn = 1e300, mx = -1e300, sum = 0.0;
      for (std::size_t i = lo; i < hi; ++i) {
        mn = std::min(mn, log.At(i, c));
        mx = std::max(mx, log.At(i, c));
        sum += log.At(i, c);
      }
      const std::string s(c);
      EXPECT_NEAR(trace.At(k, s + "_min"), mn, 5e-6 * std::abs(mn) + 1e-12) << c << " k=" << k;
      EXPECT_NEAR(trace.At(k, s + "_max"), mx, 5e-6 * std::abs(mx) + 1e-12) << c << " k=" << k;
      const double mean = sum / static_cast<double>(hi - lo);
      EXPECT_NEAR(trace.At(k, s + "_mean"), mean, 5e-6 * std::abs(mean) + 1e-9) << c << " k=" << k;
    }
  }
  // Only the first seed of a group has traces.
  EXPECT_FALSE(fs::exists(Out() / "runs" / "s1-paper" / "fsmc" / "seed-2" / "trace.csv"));
}

// Headless Chromium opens the page from file://: the DOM holds every table and every figure with
// its SVG, and the 1280-px screenshot shows something.
void ReportCli::CheckChromiumShowsTheTablesAndEveryFigure() {
  if (Shell("command -v chromium >/dev/null 2>&1") != 0) {
    // The test needs it; scripts/setup (run by `make test`) installs it.
    FAIL() << "chromium is not installed (scripts/setup installs it)";
  }
  const fs::path profile = dir_ / "profile";
  const fs::path shot = dir_ / "shot.png";
  const fs::path dom = dir_ / "dom.html";
  fs::create_directories(profile);
  const std::string cmd =
      "timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-background-networking "
      "--disable-component-update --disable-sync --no-first-run --hide-scrollbars "
      "--user-data-dir=" +
      profile.string() + " --window-size=1280,2400 --screenshot=" + shot.string() +
      " --dump-dom file://" + fs::absolute(Out() / "report.html").string() + " > " + dom.string() +
      " 2> " + (dir_ / "chromium.err").string() + " </dev/null";
  ASSERT_EQ(Shell(cmd), 0) << ReadFile(dir_ / "chromium.err");
  const std::string html = ReadFile(dom);
  ASSERT_FALSE(html.empty());
  for (const std::string id :
       {"table6-tiny-s1-paper", "table2-tiny-s1-paper", "table6-tiny-s7-step",
        "table2-tiny-s7-step", "stats-s1-paper.fsmc", "stats-s1-paper.dlsdf", "stats-s7-step.fsmc",
        "stats-s7-step.dlsdf", "manifest-table", "parameters", "controller-colours",
        "findings-tiny", "differences-from-the-paper"}) {
    EXPECT_NE(html.find("id=\"" + id + "\""), std::string::npos) << id;
  }
  // The findings blocks come from summary.json (findings_html.h), in place of summary.md's own
  // rendering: their markers never reach the page, and the Findings appear once per scenario.
  EXPECT_EQ(html.find("rotorlab:study-preamble"), std::string::npos);
  EXPECT_EQ(html.find("rotorlab:end"), std::string::npos);
  EXPECT_NE(html.find("<strong>Findings on <code>s1-paper</code></strong>"), std::string::npos);
  EXPECT_NE(html.find("What differs between these controllers"), std::string::npos);
  // The figures are on the study's page, as inline SVG.
  const fs::path study_dom = dir_ / "study-dom.html";
  ASSERT_EQ(Chromium(dir_, "file://" + fs::absolute(Out() / "report-tiny.html").string(),
                     "--dump-dom", study_dom),
            0)
      << ReadFile(dir_ / "chromium.err");
  const std::string study = ReadFile(study_dom);
  // On both pages the study's findings block sits in issue 17's study-intro hook, before the
  // first scenario.
  for (const std::string* page : {&html, &study}) {
    const std::size_t intro = page->find("id=\"intro-tiny\"");
    const std::size_t findings = page->find("id=\"findings-tiny\"");
    ASSERT_NE(intro, std::string::npos);
    ASSERT_NE(findings, std::string::npos);
    EXPECT_LT(intro, findings);
    EXPECT_LT(findings, page->find("class=\"scenario\""));
    EXPECT_EQ(page->find("rotorlab:study-preamble"), std::string::npos);
    EXPECT_EQ(page->find("spec §"), std::string::npos);  // docs/model.md is cited instead
  }
  const std::vector<std::string> ids = FigureIds(ReadFile(Out() / "report-tiny.html"));
  ASSERT_EQ(ids.size(), 13u);
  for (const std::string& id : ids) {
    EXPECT_NE(html.find("href=\"report-tiny.html#fig-" + id + "\""), std::string::npos) << id;
    const std::string& page = study;
    const std::size_t at = page.find("id=\"fig-" + id + "\"");
    ASSERT_NE(at, std::string::npos) << id;
    const std::size_t svg = page.find("<svg", at);
    EXPECT_LT(svg, page.find("</figure>", at)) << id << ": no inline SVG";
  }
  ExpectNotBlank(shot, 1280, 2400);
}

// `rotorlab view` on a simulate folder, as a user opens it (issue 17): headless Chromium, every
// request to the network failing, loads the page from file://; it reaches "ready", and the
// screenshots at #t=0 and #t=30 are drawn (not blank) and differ.
class ViewCli : public rotorlab::cli_test::CliTest {};

TEST_F(ViewCli, PlaysASimulatedFlightInChromium) {
  const Result sim = Run("simulate s1-paper --set horizon_s=35 --out " + (dir_ / "sim").string());
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const Result view = Run("view " + (dir_ / "sim").string());
  ASSERT_EQ(view.exit_code, 0) << view.err;
  const fs::path page = dir_ / "sim" / "view.html";
  EXPECT_NE(view.out.find("35001 rows") == std::string::npos ? view.out.find("samples") : 0,
            std::string::npos)
      << view.out;
  const std::string html = ReadFile(page);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find(" src="), std::string::npos);
  EXPECT_NE(html.find("shown every 6th row"), std::string::npos);  // 35,001 rows to <= 6000
  const Result other =
      Run("view " + (dir_ / "sim").string() + " --out " + (dir_ / "elsewhere.html").string());
  ASSERT_EQ(other.exit_code, 0) << other.err;
  EXPECT_EQ(ReadFile(dir_ / "elsewhere.html"), html);

  if (!HaveChromium()) GTEST_SKIP() << "chromium is not installed (scripts/setup installs it)";
  // One Chromium per time: the DOM once loaded (the title, "ready") and the screenshot.
  const std::string url = "file://" + fs::absolute(page).string();
  for (const char* at : {"0", "30"}) {
    const fs::path dom = dir_ / (std::string("dom") + at + ".html");
    ASSERT_EQ(Chromium(dir_, url + "#t=" + at,
                       "--screenshot=" + (dir_ / (std::string("t") + at + ".png")).string() +
                           " --dump-dom",
                       dom),
              0)
        << ReadFile(dir_ / "chromium.err");
    const std::string text = ReadFile(dom);
    std::smatch title, status;
    std::regex_search(text, title, std::regex("<title>([^<]*)</title>"));
    std::regex_search(text, status, std::regex("id=\"viewer-status\"[^>]*>([^<]*)<"));
    ASSERT_EQ(title.size(), 2u) << at;
    EXPECT_TRUE(title[1].str().starts_with("rotorlab view")) << title[1];
    ASSERT_EQ(status.size(), 2u) << at;
    EXPECT_EQ(status[1].str(), "ready: 5834 samples") << at;  // every 6th of 35,001 rows
  }
  ExpectNotBlank(dir_ / "t0.png", 1280, 800);
  ExpectNotBlank(dir_ / "t30.png", 1280, 800);
#if defined(ROTORLAB_HAVE_ZLIB)
  const Png a = ReadPng(dir_ / "t0.png"), b = ReadPng(dir_ / "t30.png");
  ASSERT_EQ(a.image.size(), b.image.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.image.size(); ++i) differ += a.image[i] != b.image[i] ? 1 : 0;
  EXPECT_GT(differ, 2000u);  // the vehicle, the trail, the plots' cursors and the time moved
#endif
}

TEST_F(ViewCli, BadInputIsOneLineAndWritesNothing) {
  const Result sim = Run("simulate s7-step --set horizon_s=2 --out " + (dir_ / "sim").string());
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const std::string log = ReadFile(dir_ / "sim" / "log.csv");
  fs::create_directories(dir_ / "truncated");
  std::ofstream(dir_ / "truncated" / "log.csv") << log.substr(0, log.size() / 2);
  fs::create_directories(dir_ / "ragged");
  std::ofstream(dir_ / "ragged" / "log.csv") << log.substr(0, log.find('\n') + 1) << "0,1,2\n";
  fs::create_directories(dir_ / "empty");
  fs::create_directories(dir_ / "unreadable");
  std::ofstream(dir_ / "unreadable" / "log.csv") << "t,x\n0,1\n";
  for (const auto& [dir, needle] :
       std::vector<std::pair<fs::path, std::string>>{{dir_ / "missing", "not a folder"},
                                                     {dir_ / "empty", "no log.csv"},
                                                     {dir_ / "truncated", "truncated"},
                                                     {dir_ / "ragged", "log.csv:2: 3 fields"},
                                                     {dir_ / "unreadable", "no column 'x_ref'"}}) {
    const Result r = Run("view " + dir.string());
    EXPECT_EQ(r.exit_code, 2) << dir << "\n" << r.err;
    EXPECT_EQ(Lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "view.html")) << dir;
  }
}

// Bad input and a missing or failing gnuplot, on small hand-written folders (no experiment).
class ReportCliInput : public rotorlab::cli_test::CliTest {
 protected:
  // The files of a complete experiment with one study of one group and no run folders: enough
  // for one figure (the metric bars, from summary.json).
  fs::path MinimalResults(const std::string& name) {
    const fs::path d = dir_ / name;
    fs::create_directories(d / ".rotorlab");
    const std::string summary =
        "{\"name\": \"m\", \"seeds\": [1], \"studies\": [{\"name\": \"m\", \"title\": \"M\", "
        "\"scenarios\": [\"s1-paper\"], \"controllers\": [\"smc\"]}], \"groups\": "
        "[{\"scenario\": \"s1-paper\", \"controller\": \"smc\", \"metrics\": {\"rmse_pos_m\": "
        "{\"unit\": \"m\", \"better\": \"lower\", \"n\": 1, \"mean\": 0.5, \"ci95\": "
        "null}}}]}\n";
    const std::string md = "# Experiment `m`\n\n## M\n\n### Scenario `s1-paper`\n";
    const std::string metrics = "index,scenario,controller,seed,rmse_pos_m\n0,s1-paper,smc,1,0.5\n";
    std::ofstream(d / "summary.json") << summary;
    std::ofstream(d / "summary.md") << md;
    std::ofstream(d / "metrics.csv") << metrics;
    // As rotorlab marks an experiment's folder (docs/experiment-output.md): the mark, and the
    // row count and checksums of the result files in the manifest.
    std::ofstream(d / ".rotorlab" / "mark.json")
        << "{\"format\": \"rotorlab-folder-1\", \"kind\": \"experiment\", \"config_hash\": \"\"}\n";
    const nlohmann::json manifest = {
        {"experiment", "m"},
        {"status", "complete"},
        {"files",
         {{"metrics.csv", {{"rows", 1}, {"checksum", Checksum(metrics)}}},
          {"summary.json", {{"checksum", Checksum(summary)}}},
          {"summary.md", {{"checksum", Checksum(md)}}}}}};
    std::ofstream(d / "manifest.json") << manifest.dump() << "\n";
    return d;
  }
  static std::string Checksum(const std::string& text) {
    rotorlab::Fnv1a64 h;
    h.Add(text);
    return h.Hex();
  }
};

TEST_F(ReportCliInput, BadInputIsOneLineAndExitTwo) {
  const fs::path incomplete = dir_ / "incomplete";
  fs::create_directories(incomplete);
  std::ofstream(incomplete / "manifest.json") << "{\"status\": \"interrupted\"}\n";
  const fs::path broken = MinimalResults("broken");
  std::ofstream(broken / "summary.json") << "{\"seeds\": [1], \"groups\": 3";
  const fs::path no_seeds = MinimalResults("no-seeds");
  std::ofstream(no_seeds / "summary.json") << "{\"seeds\": [], \"groups\": [], \"studies\": []}\n";
  const fs::path ragged = MinimalResults("ragged");
  std::ofstream(ragged / "metrics.csv") << "index,scenario,controller,seed\n0,a,b\n";
  for (const auto& [dir, needle] : std::vector<std::pair<fs::path, std::string>>{
           {dir_ / "missing", "missing: not a folder"},
           {incomplete, "summary.json: cannot read"},
           {broken, "summary.json: invalid JSON"},
           {no_seeds, "summary.json: 'seeds' must be a non-empty array"},
           {ragged, "metrics.csv:2: 3 fields, the header has 4"}}) {
    const Result r = Run("report " + dir.string());
    EXPECT_EQ(r.exit_code, 2) << dir << "\n" << r.err;
    EXPECT_EQ(Lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "report.html"));
    EXPECT_FALSE(fs::exists(dir / "figures"));
  }
  const Result jobs = Run("report " + MinimalResults("ok").string() + " --jobs -1");
  EXPECT_EQ(jobs.exit_code, 2);
  EXPECT_EQ(Lines(jobs.err), 1) << jobs.err;
}

// Without gnuplot, or with one that fails, the report says so in one line (exit 1) and leaves the
// previous report and figures as they were; the scratch folder it drew in is gone.
TEST_F(ReportCliInput, MissingOrFailingGnuplotKeepsThePreviousReport) {
  const fs::path d = MinimalResults("results");
  std::ofstream(d / "report.html") << "the previous report\n";
  fs::create_directories(d / "figures");
  std::ofstream(d / "figures" / "old.png") << "old";
  const Result missing =
      Run("report " + d.string() + " --gnuplot " + (dir_ / "no-gnuplot").string());
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_EQ(Lines(missing.err), 1) << missing.err;
  EXPECT_NE(missing.err.find("gnuplot not found"), std::string::npos) << missing.err;

  const fs::path fake = Write("fake-gnuplot", "#!/bin/sh\necho 'broken gnuplot' >&2\nexit 3\n");
  fs::permissions(fake, fs::perms::owner_all);
  const Result failed = Run("report " + d.string() + " --gnuplot " + fake.string());
  EXPECT_EQ(failed.exit_code, 1);
  EXPECT_EQ(Lines(failed.err), 1) << failed.err;
  EXPECT_NE(failed.err.find("broken gnuplot"), std::string::npos) << failed.err;
  EXPECT_NE(failed.err.find("exit 3"), std::string::npos) << failed.err;

  EXPECT_EQ(ReadFile(d / "report.html"), "the previous report\n");
  EXPECT_EQ(ReadFile(d / "figures" / "old.png"), "old");
  for (const auto& e : fs::directory_iterator(d)) {
    EXPECT_EQ(e.path().filename().string().find(".figures.tmp"), std::string::npos) << e.path();
  }
}

}  // namespace
