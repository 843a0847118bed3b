#include "rotorlab/report/viewer.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <system_error>

#include "rotorlab/config/config_error.h"
#include "rotorlab/config/scenario_reader.h"
#include "rotorlab/io/file_writer.h"
#include "rotorlab/io/output_folder.h"
#include "rotorlab/report/figure_rules.h"
#include "rotorlab/report/figures.h"
#include "rotorlab/report/gnuplot.h"
#include "rotorlab/report/results.h"
#include "rotorlab/report/viewer_page.h"

#ifndef ROTORLAB_THREE_JS_DIR
#define ROTORLAB_THREE_JS_DIR "/usr/share/javascript/three"
#endif

namespace rotorlab::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The series a run carries on the page, by name: the sampled ones first, then the bin means.
constexpr std::array<const char*, 6> kSampled = {"x", "y", "z", "phi", "theta", "psi"};
constexpr std::array<const char*, 14> kMeaned = {"Omega1", "Omega2", "Omega3", "Omega4", "U1",
                                                 "U2",     "U3",     "U4",     "d_x",    "d_y",
                                                 "d_z",    "dhat_x", "dhat_y", "dhat_z"};

struct Run {
  std::string label;
  std::string colour;
  std::string note;  // "diverged at 12.3 s", say
  std::vector<double> t;
  std::vector<std::vector<double>> series;  // kSampled then kMeaned
};

struct Scene {
  std::string name;
  double arm_m = 0.25;
  std::vector<double> t, x_ref, y_ref, z_ref;
  std::vector<Run> runs;
};

std::optional<double> Number(std::string_view s) {
  double v = 0.0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size()) return std::nullopt;
  return v;
}

std::vector<std::string_view> Fields(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

// A log.csv (docs/log-format.md), columns by name, decimated: every `stride`-th row point-sampled
// for the pose and the reference, the bin of rows around it averaged for the rotor speeds, the
// inputs and the disturbances. Throws ReportInputError for anything but a complete log.
Scene ReadLog(const fs::path& path, std::size_t max_samples, std::string& decimation) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ReportInputError(fmt::format("{}: cannot read", path.string()));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.empty()) throw ReportInputError(fmt::format("{}: empty file", path.string()));
  if (text.back() != '\n') {
    const std::size_t lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
    throw ReportInputError(fmt::format(
        "{}:{}: the last line ends without a newline: the log is truncated (the run was cut "
        "off while writing)",
        path.string(), lines + 1));
  }
  std::size_t pos = text.find('\n');
  const std::vector<std::string_view> header = Fields(std::string_view(text).substr(0, pos));
  const auto column = [&](std::string_view name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) {
      throw ReportInputError(
          fmt::format("{}:1: no column '{}' (docs/log-format.md)", path.string(), name));
    }
    return static_cast<std::size_t>(it - header.begin());
  };
  std::vector<std::size_t> cols = {column("t"), column("x_ref"), column("y_ref"), column("z_ref")};
  for (const char* c : kSampled) cols.push_back(column(c));
  for (const char* c : kMeaned) cols.push_back(column(c));
  std::vector<std::vector<double>> values(cols.size());
  std::size_t line_no = 1;
  ++pos;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    const std::string_view line = std::string_view(text).substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    const std::vector<std::string_view> f = Fields(line);
    if (f.size() != header.size()) {
      throw ReportInputError(fmt::format("{}:{}: {} fields, the header has {}", path.string(),
                                         line_no, f.size(), header.size()));
    }
    for (std::size_t k = 0; k < cols.size(); ++k) {
      const std::optional<double> v = Number(f[cols[k]]);
      if (!v) {
        throw ReportInputError(fmt::format("{}:{}: {}: '{}' is not a number", path.string(),
                                           line_no, header[cols[k]], f[cols[k]]));
      }
      values[k].push_back(*v);
    }
  }
  const std::size_t rows = values[0].size();
  if (rows < 2) {
    throw ReportInputError(
        fmt::format("{}: {} data rows; a flight needs at least two", path.string(), rows));
  }
  const std::size_t stride = std::max<std::size_t>(1, (rows + max_samples - 1) / max_samples);
  const double dt = (values[0].back() - values[0].front()) / static_cast<double>(rows - 1);
  decimation =
      stride == 1
          ? fmt::format("log.csv: all {} rows ({:.4g} Hz)", rows, 1.0 / dt)
          : fmt::format(
                "log.csv: {} rows at {:.4g} Hz, shown every {}th row ({:.4g} Hz); the pose is "
                "sampled, the rotor speeds, inputs and disturbances are means over each {}-row "
                "bin",
                rows, 1.0 / dt, stride, 1.0 / (dt * static_cast<double>(stride)), stride);
  Scene scene;
  Run run;
  run.series.resize(kSampled.size() + kMeaned.size());
  const std::size_t half = stride / 2;
  for (std::size_t r = 0; r < rows; r += stride) {
    scene.t.push_back(values[0][r]);
    scene.x_ref.push_back(values[1][r]);
    scene.y_ref.push_back(values[2][r]);
    scene.z_ref.push_back(values[3][r]);
    run.t.push_back(values[0][r]);
    for (std::size_t k = 0; k < kSampled.size(); ++k) run.series[k].push_back(values[4 + k][r]);
    const std::size_t b0 = r >= half ? r - half : 0;
    const std::size_t b1 = std::min(rows, r + stride - half);
    for (std::size_t k = 0; k < kMeaned.size(); ++k) {
      const std::vector<double>& v = values[4 + kSampled.size() + k];
      double sum = 0.0;
      for (std::size_t i = b0; i < b1; ++i) sum += v[i];
      run.series[kSampled.size() + k].push_back(sum / static_cast<double>(b1 - b0));
    }
  }
  scene.runs.push_back(std::move(run));
  return scene;
}

std::string ReadText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return "";
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// An experiment's traced runs, scenario by scenario in group order.
std::vector<Scene> ReadExperiment(const Results& r, std::size_t max_samples,
                                  std::string& decimation) {
  std::vector<Scene> scenes;
  std::size_t largest = 0;
  for (const GroupRun& g : r.groups) {
    if (!g.trace || g.trace->rows.size() < 2) continue;
    const CsvTable& t = *g.trace;
    auto it = std::find_if(scenes.begin(), scenes.end(),
                           [&](const Scene& s) { return s.name == g.scenario; });
    if (it == scenes.end()) {
      scenes.push_back({});
      it = scenes.end() - 1;
      it->name = g.scenario;
      if (g.params) it->arm_m = g.params->airframe.arm_length_m;
    }
    const std::size_t stride =
        std::max<std::size_t>(1, (t.rows.size() + max_samples - 1) / max_samples);
    largest = std::max(largest, stride);
    const auto value = [&](std::size_t row, std::string_view c) {
      const std::optional<std::size_t> col = t.Find(c);
      return col ? ParseNumber(t.rows[row][*col]).value_or(std::nan("")) : std::nan("");
    };
    Run run;
    run.label = g.controller;
    run.colour = ControllerColour(r, g.controller);
    const std::vector<std::string>* m = r.MetricsRow(g.scenario, g.controller, g.seed);
    const std::optional<std::size_t> exit = r.metrics.Find("exit_status");
    if (m != nullptr && exit && (*m)[*exit] == "diverged") run.note = "diverged";
    run.series.resize(kSampled.size() + kMeaned.size());
    const bool longest = it->t.size() < (t.rows.size() + stride - 1) / stride;
    if (longest) {
      it->t.clear();
      it->x_ref.clear();
      it->y_ref.clear();
      it->z_ref.clear();
    }
    for (std::size_t row = 0; row < t.rows.size(); row += stride) {
      run.t.push_back(value(row, "t"));
      if (longest) {
        it->t.push_back(value(row, "t"));
        it->x_ref.push_back(value(row, "x_ref"));
        it->y_ref.push_back(value(row, "y_ref"));
        it->z_ref.push_back(value(row, "z_ref"));
      }
      for (std::size_t k = 0; k < kSampled.size(); ++k) {
        run.series[k].push_back(value(row, kSampled[k]));
      }
      for (std::size_t k = 0; k < kMeaned.size(); ++k) {
        run.series[kSampled.size() + k].push_back(value(row, std::string(kMeaned[k]) + "_mean"));
      }
    }
    it->runs.push_back(std::move(run));
  }
  if (scenes.empty()) {
    throw ReportInputError(fmt::format(
        "{}: the experiment has no traced runs (runs/<scenario>/<controller>/seed-<n>/trace.csv, "
        "written for each group's first seed by rotorlab run)",
        r.dir.string()));
  }
  decimation =
      largest == 1
          ? fmt::format(
                "trace.csv of each group's first seed (seed {}): 10 Hz; the pose is sampled, the "
                "rotor speeds, inputs and disturbances are 100-ms means",
                r.seeds.front())
          : fmt::format("trace.csv of each group's first seed (seed {}), every {}th row",
                        r.seeds.front(), largest);
  return scenes;
}

// Numbers in the page: five significant digits (a tenth of a millimetre on a 10-m path).
void AppendArray(std::string& out, const std::vector<double>& v) {
  out += '[';
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out += ',';
    out += std::isfinite(v[i]) ? fmt::format("{:.5g}", v[i]) : "null";
  }
  out += ']';
}

std::string JsonString(std::string_view s) {
  std::string out = json(std::string(s)).dump();
  // Inside <script>: no "</" sequence.
  std::string safe;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (out[i] == '<') {
      safe += "\\u003c";
    } else {
      safe += out[i];
    }
  }
  return safe;
}

std::string DataJson(const std::string& title, const std::string& decimation,
                     const std::vector<Scene>& scenes) {
  std::string out = fmt::format("{{\"title\":{},\"decimation\":{},\"sampled\":[", JsonString(title),
                                JsonString(decimation));
  for (std::size_t k = 0; k < kSampled.size(); ++k)
    out += fmt::format("{}\"{}\"", k ? "," : "", kSampled[k]);
  out += "],\"meaned\":[";
  for (std::size_t k = 0; k < kMeaned.size(); ++k)
    out += fmt::format("{}\"{}\"", k ? "," : "", kMeaned[k]);
  out += "],\"scenes\":[";
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    const Scene& sc = scenes[s];
    out += fmt::format("{}{{\"name\":{},\"arm\":{},\"t\":", s ? "," : "", JsonString(sc.name),
                       sc.arm_m);
    AppendArray(out, sc.t);
    out += ",\"x_ref\":";
    AppendArray(out, sc.x_ref);
    out += ",\"y_ref\":";
    AppendArray(out, sc.y_ref);
    out += ",\"z_ref\":";
    AppendArray(out, sc.z_ref);
    out += ",\"runs\":[";
    for (std::size_t r = 0; r < sc.runs.size(); ++r) {
      const Run& run = sc.runs[r];
      out += fmt::format("{}{{\"label\":{},\"colour\":{},\"note\":{},\"t\":", r ? "," : "",
                         JsonString(run.label), JsonString(run.colour), JsonString(run.note));
      AppendArray(out, run.t);
      out += ",\"series\":[";
      for (std::size_t k = 0; k < run.series.size(); ++k) {
        if (k) out += ',';
        AppendArray(out, run.series[k]);
      }
      out += "]}";
    }
    out += "]}";
  }
  out += "]}";
  return out;
}

std::string ReadScript(const fs::path& path) {
  std::error_code ec;
  const fs::path real = fs::canonical(path, ec);
  std::string text = ec ? std::string() : ReadText(real);
  if (text.empty()) {
    throw ToolError(fmt::format(
        "{}: not found; the viewer inlines three.js from Debian's libjs-three (scripts/setup "
        "installs it)",
        path.string()));
  }
  // Inside an inline <script>, "</script" would end it.
  for (std::size_t i = text.find("</script"); i != std::string::npos;
       i = text.find("</script", i + 2)) {
    text.replace(i, 2, "<\\/");
  }
  return text;
}

}  // namespace

std::string FormatViewerPage(const std::filesystem::path& dir, const ViewerOptions& options,
                             ViewerSummary* summary) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw ReportInputError(fmt::format("{}: not a folder", dir.string()));
  }
  std::vector<Scene> scenes;
  std::string decimation, title;
  const std::size_t max_samples = std::max<std::size_t>(options.max_samples, 2);
  if (fs::exists(dir / "log.csv", ec)) {
    std::string controller = "run";
    try {
      const json s = json::parse(ReadText(dir / "summary.json"));
      if (s.contains("controller") && s["controller"].is_string()) {
        controller = s["controller"].get<std::string>();
      }
    } catch (const json::exception&) {
      // A log without its summary is still a flight; the run is labelled "run".
    }
    Scene scene = ReadLog(dir / "log.csv", max_samples, decimation);
    scene.name =
        dir.filename().empty() ? dir.parent_path().filename().string() : dir.filename().string();
    const std::string yaml = ReadText(dir / "scenario.yaml");
    if (!yaml.empty()) {
      try {
        const ScenarioParams p = ParseScenario(yaml, (dir / "scenario.yaml").string());
        scene.arm_m = p.airframe.arm_length_m;
        scene.name = p.name.empty() ? scene.name : p.name;
      } catch (const ConfigError&) {
        // The log is what is drawn; an unreadable scenario.yaml only costs the arm length.
      }
    }
    scene.runs.front().label = controller;
    scene.runs.front().colour = std::string(kControllerPalette[0]);
    title = fmt::format("{} × {}", scene.name, controller);
    scenes.push_back(std::move(scene));
  } else if (fs::exists(dir / "manifest.json", ec)) {
    const Results r = ReadResults(dir);
    scenes = ReadExperiment(r, max_samples, decimation);
    title = fmt::format("experiment {}", r.summary.value("name", dir.filename().string()));
  } else {
    throw ReportInputError(fmt::format(
        "{}: no log.csv (rotorlab simulate) and no manifest.json (rotorlab run): nothing to view",
        dir.string()));
  }
  const fs::path three =
      options.three_dir.empty() ? fs::path(ROTORLAB_THREE_JS_DIR) : options.three_dir;
  const std::string three_js = ReadScript(three / "three.min.js");
  const std::string orbit_js = ReadScript(three / "examples/js/controls/OrbitControls.js");
  std::size_t runs = 0;
  for (const Scene& s : scenes) runs += s.runs.size();
  if (summary != nullptr) {
    summary->scenarios = scenes.size();
    summary->runs = runs;
    summary->samples = scenes.front().t.size();
    summary->decimation = decimation;
  }
  return ViewerPageHtml(title, DataJson(title, decimation, scenes), three_js, orbit_js);
}

ViewerSummary WriteViewer(const std::filesystem::path& dir, const ViewerOptions& options) {
  ViewerSummary s;
  const std::string html = FormatViewerPage(dir, options, &s);
  s.file = options.out.empty() ? dir / "view.html" : options.out;
  // Into DIR: the folder of a run or an experiment, locked while the page is written and the page
  // recorded in its journal (io/output_folder.h). --out FILE elsewhere is a file of the user's.
  std::unique_ptr<io::OutputFolder> folder;
  if (options.out.empty()) {
    io::FolderRequest request;
    request.kind = "view";
    request.add_to = {"simulate", "experiment", "merge"};
    request.out_flag = "--out FILE";
    folder = io::OutputFolder::Open(dir, request);
  }
  io::WriteFileAtomic(s.file, html);
  return s;
}

}  // namespace rotorlab::report
