#include "rotorlab/report/tables.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "rotorlab/experiment/run_scoring.h"
#include "rotorlab/report/figure_rules.h"
#include "rotorlab/report/slug.h"

namespace rotorlab::report {
namespace {

using nlohmann::json;

std::string Slug(std::string_view label) {
  return SlugOf(label, /*keep_dots=*/false);
}

std::string TexEscape(std::string_view text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '_':
      case '%':
      case '&':
      case '#':
      case '$':
      case '{':
      case '}':
        out += '\\';
        out += c;
        break;
      case '\\':
        out += "\\textbackslash{}";
        break;
      case '~':
        out += "\\textasciitilde{}";
        break;
      case '^':
        out += "\\textasciicircum{}";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// A unit for a LaTeX header: "m^2*s" -> "m$^2$\,s", "%" -> "\%".
std::string TexUnit(std::string_view unit) {
  if (unit == "1" || unit.empty()) return "";
  std::string out;
  for (std::size_t i = 0; i < unit.size(); ++i) {
    const char c = unit[i];
    if (c == '^' && i + 1 < unit.size()) {
      out += fmt::format("$^{}$", unit[i + 1]);
      ++i;
    } else if (c == '*') {
      out += "\\,";
    } else if (c == '%') {
      out += "\\%";
    } else {
      out += c;
    }
  }
  return out;
}

std::string CsvField(std::string_view text) {
  std::string out(text);
  std::replace(out.begin(), out.end(), ',', ';');
  return out;
}

std::optional<double> Number(const json& v) {
  return v.is_number() ? std::optional<double>(v.get<double>()) : std::nullopt;
}

struct Column {
  std::string metric;
  std::string header;  // words, the unit added
};

struct Row {
  std::vector<std::string> keys;  // grid values (sweeps), then the controller
  const json* group = nullptr;    // a summary.json group: runs, failures, metrics
};

std::vector<std::string> MetricsOf(bool step, bool disturbed) {
  if (step) {
    return {"settling_time_s", "overshoot_pct", "steady_state_error_m", "chattering_pct",
            "control_energy_excess_pct"};
  }
  std::vector<std::string> m = {"rmse_pos_m", "steady_state_error_m", "chattering_pct",
                                "control_energy_excess_pct"};
  m.push_back(disturbed ? "ise_pos_after_disturbance" : "ise_pos");
  return m;
}

std::string UnitOf(const std::vector<Row>& rows, const std::string& metric) {
  for (const Row& r : rows) {
    const json ms =
        r.group->contains("metrics") ? (*r.group)["metrics"].value(metric, json()) : json();
    if (ms.is_object() && ms.contains("unit") && ms["unit"].is_string())
      return ms["unit"].get<std::string>();
  }
  return "";
}

TableFile Format(const std::string& study, const std::string& study_title,
                 const std::string& scenario, const std::vector<std::string>& key_names,
                 const std::vector<Row>& rows, bool step, bool disturbed, std::size_t seeds) {
  TableFile t;
  t.stem = Slug(study) + "." + Slug(scenario);
  const std::vector<std::string> metrics = MetricsOf(step, disturbed);
  // LaTeX.
  std::string cols(key_names.size() + 2, 'l');
  cols += std::string(metrics.size(), 'r');
  std::string& x = t.tex;
  x += fmt::format(
      "% {} — {}: {} (rotorlab report, from summary.json).\n% Mean ± half-width of the 95 % "
      "confidence interval (Student t) over {} seeds; a plain value where the runs do not "
      "differ.\n% Needs \\usepackage{{booktabs}}.\n",
      study, scenario, study_title, seeds);
  x += fmt::format("\\begin{{tabular}}{{{}}}\n\\toprule\n", cols);
  std::vector<std::string> head;
  for (const std::string& k : key_names)
    head.push_back(fmt::format("\\texttt{{{}}}", TexEscape(k)));
  head.emplace_back("controller");
  head.emplace_back("runs");
  for (const std::string& m : metrics) {
    // The short name of the figures' axes (RMSE, SSE, chattering, ...): a column header.
    const MetricText words = DescribeMetric(m);
    const std::string unit = TexUnit(UnitOf(rows, m));
    head.push_back(unit.empty() ? TexEscape(words.axis)
                                : fmt::format("{} ({})", TexEscape(words.axis), unit));
  }
  for (std::size_t i = 0; i < head.size(); ++i) x += (i ? " & " : "") + head[i];
  x += " \\\\\n\\midrule\n";
  // CSV.
  std::string& c = t.csv;
  std::vector<std::string> chead = {"study", "scenario"};
  for (const std::string& k : key_names) chead.push_back(CsvField(k));
  chead.insert(chead.end(), {"controller", "runs", "failures"});
  for (const std::string& m : metrics) {
    const std::string unit = PrettyUnit(UnitOf(rows, m));
    const std::string u = unit.empty() ? "" : fmt::format(" [{}]", unit);
    chead.push_back(fmt::format("{} mean{}", m, u));
    chead.push_back(fmt::format("{} ci95 half-width{}", m, u));
  }
  for (std::size_t i = 0; i < chead.size(); ++i) c += (i ? "," : "") + chead[i];
  c += "\n";
  for (const Row& r : rows) {
    const json& g = *r.group;
    std::vector<std::string> cells;
    for (std::size_t k = 0; k < r.keys.size(); ++k) {
      cells.push_back(k + 1 == r.keys.size() ? fmt::format("\\texttt{{{}}}", TexEscape(r.keys[k]))
                                             : TexEscape(r.keys[k]));
    }
    const std::string runs = g.contains("runs") ? g["runs"].dump() : "";
    const std::string failures = g.contains("failures") ? g["failures"].dump() : "";
    cells.push_back(runs);
    std::vector<std::string> crow = {CsvField(study), CsvField(scenario)};
    for (const std::string& k : r.keys) crow.push_back(CsvField(k));
    crow.insert(crow.end(), {runs, failures});
    for (const std::string& m : metrics) {
      const json ms = g.contains("metrics") ? g["metrics"].value(m, json()) : json();
      const std::optional<double> mean =
          ms.is_object() ? Number(ms.value("mean", json())) : std::nullopt;
      std::optional<double> half;
      if (ms.is_object()) {
        const json ci = ms.value("ci95", json());
        if (ci.is_array() && ci.size() == 2) {
          const Spread sp =
              IntervalIfRunsDiffer(Number(ms.value("sd", json())), Number(ci[0]), Number(ci[1]));
          if (sp.any()) half = 0.5 * (*sp.high - *sp.low);
        }
      }
      if (!mean) {
        cells.emplace_back("n/a");
        crow.emplace_back("");
        crow.emplace_back("");
        continue;
      }
      const auto [m_text, h_text] = RoundWithInterval(*mean, half);
      cells.push_back(half ? fmt::format("${} \\pm {}$", m_text, h_text)
                           : fmt::format("${}$", m_text));
      crow.push_back(fmt::format("{}", *mean));
      crow.push_back(half ? fmt::format("{}", *half) : "");
    }
    for (std::size_t i = 0; i < cells.size(); ++i) x += (i ? " & " : "") + cells[i];
    x += " \\\\\n";
    for (std::size_t i = 0; i < crow.size(); ++i) c += (i ? "," : "") + crow[i];
    c += "\n";
  }
  x += "\\bottomrule\n\\end{tabular}\n";
  return t;
}

}  // namespace

std::pair<std::string, std::string> RoundWithInterval(double mean, std::optional<double> half) {
  if (!half || !(*half > 0.0) || !std::isfinite(*half)) {
    return {fmt::format("{:.3g}", mean), ""};
  }
  // Two significant digits of the half-width set the decimal place of both.
  const int place = static_cast<int>(std::floor(std::log10(*half))) - 1;
  const int decimals = std::max(0, -place);
  const double scale = std::pow(10.0, place);
  const double h = std::round(*half / scale) * scale;
  const double m = std::round(mean / scale) * scale;
  return {fmt::format("{:.{}f}", m == 0.0 ? 0.0 : m, decimals),
          fmt::format("{:.{}f}", h, decimals)};
}

std::vector<TableFile> FormatTables(const Results& r) {
  std::vector<TableFile> out;
  const json& grid = r.summary.contains("grid") ? r.summary["grid"] : json();
  std::vector<std::string> keys;
  if (grid.is_object()) {
    for (const json& a : grid.value("axes", json::array())) keys.push_back(a.value("key", ""));
  }
  const bool sweep = !keys.empty() && grid.value("points", json::array()).size() >= 2;
  for (const json& st : r.summary["studies"]) {
    const std::string study = st.value("name", "");
    for (const json& sc : st.value("scenarios", json::array())) {
      const std::string scenario = sc.get<std::string>();
      const ScenarioParams* params = nullptr;
      for (const GroupRun& g : r.groups) {
        if (g.scenario == scenario && g.params) params = &*g.params;
      }
      const bool step =
          params != nullptr && MakeRunMetricContext(*params).reference_kind == ReferenceKind::kStep;
      const bool disturbed = params != nullptr && DisturbanceOnset(*params).has_value();
      std::vector<Row> rows;
      const auto add = [&](const json& groups, std::vector<std::string> prefix) {
        for (const json& c : st.value("controllers", json::array())) {
          for (const json& g : groups) {
            if (g.value("scenario", "") != scenario || g.value("controller", "") != c) continue;
            std::vector<std::string> k = prefix;
            k.push_back(c.get<std::string>());
            rows.push_back({k, &g});
          }
        }
      };
      if (sweep) {
        for (const json& p : grid["points"]) {
          std::vector<std::string> values;
          for (const json& v : p.value("values", json::array()))
            values.push_back(v.is_string() ? v.get<std::string>() : v.dump());
          add(p["groups"], values);
        }
      } else {
        add(r.summary["groups"], {});
      }
      if (rows.empty()) continue;
      out.push_back(Format(study, st.value("title", ""), scenario,
                           sweep ? keys : std::vector<std::string>{}, rows, step, disturbed,
                           r.seeds.size()));
    }
  }
  return out;
}

}  // namespace rotorlab::report
