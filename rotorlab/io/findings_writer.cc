#include "rotorlab/io/findings_writer.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>
#include <utility>

#include "rotorlab/control/controller_registry.h"
#include "rotorlab/control/sliding_mode_params.h"
#include "rotorlab/experiment/summary.h"
#include "rotorlab/io/markdown_text.h"
#include "rotorlab/metrics/run_metrics.h"
#include "rotorlab/sim/gain_check.h"

namespace rotorlab::io {
namespace {

using md::Code;
using md::Sig;
using nlohmann::json;

// ------------------------------------------------------------------ JSON

json OptionalNumber(const std::optional<double>& v) {
  return v ? json(*v) : json(nullptr);
}

json Interval(const std::optional<double>& low, const std::optional<double>& high) {
  if (!low || !high) return nullptr;
  return json::array({*low, *high});
}

// "0.5" -> 0.5, "true" -> true, "null" -> null, anything else stays text.
json TypedValue(const std::string& text) {
  if (text == "true") return true;
  if (text == "false") return false;
  if (text == "null") return nullptr;
  if (!text.empty()) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() + text.size() && std::isfinite(v)) return v;
  }
  return text;
}

// ------------------------------------------------------------------ reading summary.json

const json* FindStudy(const json& summary, std::string_view name) {
  if (!summary.contains("studies") || !summary["studies"].is_array()) return nullptr;
  for (const json& s : summary["studies"]) {
    if (s.value("name", "") == name) return &s;
  }
  return nullptr;
}

std::optional<double> Num(const json& j, std::string_view key) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number()) return std::nullopt;
  return it->get<double>();
}

struct Ci {
  std::optional<double> low, high;
};

Ci CiOf(const json& f) {
  const auto it = f.find("ci95");
  if (it == f.end() || !it->is_array() || it->size() != 2) return {};
  return {(*it)[0].get<double>(), (*it)[1].get<double>()};
}

std::string_view UnitOf(std::string_view metric) {
  for (const MetricInfo& m : MetricTable()) {
    if (m.name == metric) return m.unit;
  }
  return "";
}

// Differences of a percentage are percentage points.
std::string DiffUnit(std::string_view metric) {
  const std::string_view u = UnitOf(metric);
  if (u == "%") return "pp";
  if (u == "m^2*s") return "m²·s";
  if (u == "1") return "";
  return std::string(u);
}

std::string Noun(std::string_view metric) {
  static const std::map<std::string_view, std::string_view> kNouns = {
      {"steady_state_error_m", "steady-state error"},
      {"rmse_pos_tracking_m", "tracking RMSE"},
      {"ise_pos_after_disturbance", "ISE after the disturbance"},
      {"deviated_time_s", "time deviated"},
      {"chattering_tracking_pct", "chattering"},
      {"control_energy_excess_tracking_pct", "control-energy excess"},
      {"settling_time_s", "settling time"},
      {"overshoot_pct", "overshoot"},
  };
  const auto it = kNouns.find(metric);
  return it != kNouns.end() ? std::string(it->second) : fmt::format("`{}`", metric);
}

bool Detectable(const json& f);

// "−0.241 m [−0.262, −0.220]" (the interval at its own precision; no interval for n = 1).
std::string DeltaText(const json& f) {
  const std::string metric = f.value("metric", "");
  const Ci ci = CiOf(f);
  const double mean = f.value("mean_diff", 0.0);
  const std::string unit = DiffUnit(metric);
  if (f.value("identical", false)) return "exactly 0";
  md::DiffText d = md::Diff(mean, ci.low, ci.high);
  // A difference the interval cannot tell from 0 is shown at the precision of the values (four
  // significant digits of the larger mean), not at the interval's, which for nearly identical
  // runs would be round-off (Δ 0.0000 m [−0.0000, 0.0000] rather than −1.01e-16 m [...]).
  const double scale = std::max(std::abs(f.value("mean_a", 0.0)), std::abs(f.value("mean_b", 0.0)));
  if (!Detectable(f) && ci.low && ci.high && scale > 0.0 && std::isfinite(scale)) {
    const int decimals = std::clamp(2 - static_cast<int>(std::floor(std::log10(scale))), 0, 6);
    const std::optional<int> ci_decimals = md::CiDecimals(0.5 * (*ci.high - *ci.low));
    if (!ci_decimals || *ci_decimals > decimals) {
      d = {md::Fixed(mean, decimals),
           fmt::format(" [{}, {}]", md::Fixed(*ci.low, decimals), md::Fixed(*ci.high, decimals))};
    }
  }
  const bool zero = d.mean.find_first_not_of("0.") == std::string::npos;
  std::string out = d.mean.starts_with('-') || zero ? d.mean : "+" + d.mean;
  if (!unit.empty()) out += " " + unit;
  out += d.interval;
  return out;
}

// "−84 %": the difference relative to b's mean (absent when b's mean is 0).
std::string RelativeText(const json& f) {
  const double b = f.value("mean_b", 0.0);
  if (b == 0.0 || !std::isfinite(b)) return "";
  const double rel = 100.0 * f.value("mean_diff", 0.0) / std::abs(b);
  const std::string text = Sig(rel, 2);
  return fmt::format(", {}{} %", text.starts_with('-') || text == "0" ? "" : "+", text);
}

double Strength(const json& f) {
  const double scale = std::max(std::abs(f.value("mean_a", 0.0)), std::abs(f.value("mean_b", 0.0)));
  return scale > 0.0 ? std::abs(f.value("mean_diff", 0.0)) / scale : 0.0;
}

bool Detectable(const json& f) {
  return f.value("verdict", "") != "no detectable difference";
}

std::vector<const json*> FindingsOf(const json& summary, std::string_view study,
                                    std::string_view scenario, std::string_view kind) {
  std::vector<const json*> out;
  if (!summary.contains("findings")) return out;
  for (const json& f : summary["findings"]) {
    if (f.value("study", "") == study && f.value("scenario", "") == scenario &&
        f.value("kind", "") == kind) {
      out.push_back(&f);
    }
  }
  return out;
}

std::string JoinList(const std::vector<std::string>& items, std::string_view last = "and") {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += i + 1 == items.size() ? fmt::format(" {} ", last) : ", ";
    out += items[i];
  }
  return out;
}

// ------------------------------------------------------------------ pair sentences

struct PairFindings {
  std::string a, b;
  std::vector<const json*> items;  // HeadlineMetrics order
  double strength = 0.0;           // the strongest detectable item
  bool any_detectable = false;
  bool all_identical = true;
};

std::string SeedCount(const json& f, bool a_side) {
  const std::size_t wins = f.value(a_side ? "wins_a" : "wins_b", std::size_t{0});
  return fmt::format("{}/{} seeds", wins, f.value("n", std::size_t{0}));
}

// "lower steady-state error (Δ −0.241 m [−0.262, −0.220], −84 %; better on 10 of 10 seeds)"
std::string DetectableItem(const json& f) {
  const double d = f.value("mean_diff", 0.0);
  const bool a_better = f.value("verdict", "") == "a better";
  std::string how = d < 0.0 ? "lower" : "higher";
  std::string seeds;
  if (f.value("constant", false)) {
    seeds = fmt::format("the same on all {} seeds", f.value("n", std::size_t{0}));
  } else {
    seeds = fmt::format("{} on {}", d < 0.0 ? "lower" : "higher", SeedCount(f, a_better));
  }
  return fmt::format("{} {} (Δ {}{}; {})", how, Noun(f.value("metric", "")), DeltaText(f),
                     RelativeText(f), seeds);
}

std::string UndetectableItem(const json& f) {
  if (f.value("n", std::size_t{0}) < 2) {
    return fmt::format("{} (Δ {}, one seed only: no interval)", Noun(f.value("metric", "")),
                       DeltaText(f));
  }
  return fmt::format("{} (Δ {})", Noun(f.value("metric", "")), DeltaText(f));
}

// The same finding read the other way round: b − a.
json Flip(const json& f) {
  json g = f;
  g["a"] = f.value("b", "");
  g["b"] = f.value("a", "");
  g["mean_a"] = f.value("mean_b", 0.0);
  g["mean_b"] = f.value("mean_a", 0.0);
  g["wins_a"] = f.value("wins_b", std::size_t{0});
  g["wins_b"] = f.value("wins_a", std::size_t{0});
  g["mean_diff"] = -f.value("mean_diff", 0.0);
  const Ci ci = CiOf(f);
  g["ci95"] = ci.low && ci.high ? json::array({-*ci.high, -*ci.low}) : json(nullptr);
  const std::string v = f.value("verdict", "");
  g["verdict"] = v == "a better" ? "b better" : v == "b better" ? "a better" : v;
  return g;
}

// One sentence per pair. Its subject is the controller that is better on the pair's strongest
// difference, so every Δ in it reads "subject − other".
std::string PairSentence(const PairFindings& pair) {
  PairFindings p = pair;
  std::vector<json> flipped;
  const json* strongest = nullptr;
  for (const json* f : p.items) {
    if (Detectable(*f) && (strongest == nullptr || Strength(*f) > Strength(*strongest))) {
      strongest = f;
    }
  }
  if (strongest != nullptr && strongest->value("verdict", "") == "b better") {
    std::swap(p.a, p.b);
    flipped.reserve(p.items.size());
    for (const json* f : p.items) flipped.push_back(Flip(*f));
    for (std::size_t i = 0; i < flipped.size(); ++i) p.items[i] = &flipped[i];
  }
  std::vector<std::string> a_better, b_better, none, identical;
  std::set<std::size_t> ns;
  for (const json* f : p.items) {
    ns.insert(f->value("n", std::size_t{0}));
    if (f->value("identical", false)) {
      identical.push_back(Noun(f->value("metric", "")));
    } else if (!Detectable(*f)) {
      none.push_back(UndetectableItem(*f));
    }
  }
  std::vector<const json*> detectable;
  for (const json* f : p.items) {
    if (Detectable(*f)) detectable.push_back(f);
  }
  std::stable_sort(detectable.begin(), detectable.end(),
                   [](const json* x, const json* y) { return Strength(*x) > Strength(*y); });
  for (const json* f : detectable) {
    (f->value("verdict", "") == "a better" ? a_better : b_better).push_back(DetectableItem(*f));
  }
  const std::string a = Code(p.a), b = Code(p.b);
  const std::string n = ns.size() == 1 ? fmt::format("n = {}", *ns.begin()) : "n varies";
  if (p.all_identical) {
    return fmt::format(
        "{} and {} gave identical results on every seed: every headline difference is exactly 0 "
        "({}).",
        a, b, n);
  }
  std::string s;
  const bool one_seed = std::all_of(p.items.begin(), p.items.end(), [](const json* f) {
    return f->value("n", std::size_t{0}) < 2;
  });
  if (one_seed) {
    return fmt::format("{} and {} have one common seed only, so nothing is claimed: {}.", a, b,
                       JoinList(none));
  }
  if (!p.any_detectable) {
    s = fmt::format("{} and {} are indistinguishable on every headline metric ({}): {}", a, b, n,
                    JoinList(none));
    if (!identical.empty())
      s += fmt::format("; identical on every seed in {}", JoinList(identical));
    return s + ".";
  }
  // The better side first: "a has lower X ... than b, but higher Y ...".
  if (!a_better.empty()) {
    s = fmt::format("{} has {} than {}", a, JoinList(a_better), b);
    if (!b_better.empty()) s += fmt::format(", but {}", JoinList(b_better));
  } else {
    s = fmt::format("{} has {} than {}", a, JoinList(b_better), b);
  }
  s += fmt::format(" ({})", n);
  if (!none.empty()) s += fmt::format("; no detectable difference in {}", JoinList(none, "or"));
  if (!identical.empty()) s += fmt::format("; identical on every seed in {}", JoinList(identical));
  return s + ".";
}

std::vector<PairFindings> GroupPairs(const std::vector<const json*>& findings) {
  std::vector<PairFindings> pairs;
  for (const json* f : findings) {
    const std::string a = f->value("a", ""), b = f->value("b", "");
    auto it = std::find_if(pairs.begin(), pairs.end(),
                           [&](const PairFindings& p) { return p.a == a && p.b == b; });
    if (it == pairs.end()) {
      pairs.push_back(PairFindings{a, b, {}, 0.0, false, true});
      it = pairs.end() - 1;
    }
    it->items.push_back(f);
    it->all_identical = it->all_identical && f->value("identical", false);
    if (Detectable(*f)) {
      it->any_detectable = true;
      it->strength = std::max(it->strength, Strength(*f));
    }
  }
  return pairs;
}

constexpr std::size_t kMaxDetectablePairs = 8;
constexpr std::size_t kMaxQuietPairs = 6;

void WriteScenarioFindings(std::string& out, const json& summary, const json& study,
                           const std::string& scenario, std::size_t scenarios) {
  const std::string name = study.value("name", "");
  std::vector<PairFindings> pairs = GroupPairs(FindingsOf(summary, name, scenario, "pair"));
  if (pairs.empty()) {
    out += fmt::format(
        "**Findings{}.** No pair of controllers has a completed run on a common "
        "seed, so nothing is compared.\n\n",
        scenarios > 1 ? fmt::format(" on {}", Code(scenario)) : "");
    return;
  }
  std::vector<const PairFindings*> loud, quiet;
  for (const PairFindings& p : pairs) (p.any_detectable ? loud : quiet).push_back(&p);
  std::stable_sort(loud.begin(), loud.end(), [](const PairFindings* x, const PairFindings* y) {
    return x->strength > y->strength;
  });
  out += fmt::format(
      "**Findings{}** (paired by seed: Δ = the sentence's first controller − its second, with "
      "the 95 % CI of the mean difference, Student t; a difference is stated only where the CI "
      "excludes 0; %: relative to the second controller's mean; strongest first):\n\n",
      scenarios > 1 ? fmt::format(" on {}", Code(scenario)) : "");
  for (std::size_t i = 0; i < loud.size() && i < kMaxDetectablePairs; ++i) {
    out += "* ";
    out += PairSentence(*loud[i]);
    out += '\n';
  }
  for (std::size_t i = 0; i < quiet.size() && i < kMaxQuietPairs; ++i) {
    out += "* ";
    out += PairSentence(*quiet[i]);
    out += '\n';
  }
  const std::size_t left =
      (loud.size() > kMaxDetectablePairs ? loud.size() - kMaxDetectablePairs : 0) +
      (quiet.size() > kMaxQuietPairs ? quiet.size() - kMaxQuietPairs : 0);
  if (left > 0) {
    out += fmt::format(
        "* {} of the {} pairs {} in the appendix (All pairwise findings) and in "
        "summary.json `findings`.\n",
        left == 1 ? std::string("The one other") : fmt::format("The other {}", left), pairs.size(),
        left == 1 ? "is" : "are");
  }
  out += "\n";
}

// ------------------------------------------------------------------ design

void WriteDesign(std::string& out, const json& summary, const json& study,
                 const std::string& scenario, std::size_t scenarios) {
  const json& design = study["design"];
  const std::string name = study.value("name", "");
  std::vector<std::string> factor_names;
  for (const json& f : design["factors"]) factor_names.push_back(Code(f.value("name", "")));
  const std::string where = scenarios > 1 ? fmt::format(" on {}", Code(scenario)) : "";

  // Main effects, one sentence per factor and level pair.
  std::vector<const json*> mains = FindingsOf(summary, name, scenario, "main_effect");
  std::map<std::pair<std::string, std::string>, std::vector<const json*>> by_factor;
  std::vector<std::pair<std::string, std::string>> order;
  for (const json* f : mains) {
    const auto key =
        std::make_pair(f->value("factor", ""), f->value("a", "") + "|" + f->value("b", ""));
    if (!by_factor.contains(key)) order.push_back(key);
    by_factor[key].push_back(f);
  }
  std::string text = fmt::format(
      "**Main effects{}** (design {}: the paired difference between two levels of a factor, "
      "averaged over the other factors' levels, seed by seed).",
      where, JoinList(factor_names, "×"));
  for (const auto& key : order) {
    const std::vector<const json*>& items = by_factor[key];
    std::vector<std::string> shown, none;
    for (const json* f : items) {
      if (f->value("identical", false)) {
        none.push_back(fmt::format("{} (exactly 0)", Noun(f->value("metric", ""))));
      } else if (Detectable(*f)) {
        shown.push_back(fmt::format("{} {} (Δ {}{})",
                                    f->value("mean_diff", 0.0) < 0.0 ? "lowers" : "raises",
                                    Noun(f->value("metric", "")), DeltaText(*f), RelativeText(*f)));
      } else {
        none.push_back(UndetectableItem(*f));
      }
    }
    const json& first = *items.front();
    text += fmt::format(" {} → {} of {}", Code(first.value("b", "")), Code(first.value("a", "")),
                        Code(key.first));
    if (!shown.empty()) text += fmt::format(" {}", JoinList(shown));
    if (!none.empty()) {
      text += fmt::format("{}no detectable effect on {}", shown.empty() ? ": " : "; ",
                          JoinList(none, "or"));
    }
    text += ".";
  }
  out += text + "\n\n";

  // The attribution: one table, a row per metric.
  if (!design.contains("gain") || !design["gain"].is_object()) return;
  const std::string from = design["gain"].value("from", "");
  const std::string to = design["gain"].value("to", "");
  const std::vector<const json*> gains = FindingsOf(summary, name, scenario, "gain");
  const std::vector<const json*> shares = FindingsOf(summary, name, scenario, "attribution");
  const std::vector<const json*> inter = FindingsOf(summary, name, scenario, "interaction");
  if (gains.empty()) return;
  std::vector<std::string> factors;  // in the order the attribution lists them
  for (const json* f : shares) {
    if (std::find(factors.begin(), factors.end(), f->value("factor", "")) == factors.end()) {
      factors.push_back(f->value("factor", ""));
    }
  }
  out += fmt::format(
      "**Attribution{}**: how much of the gain from {} to {} each factor explains (its Shapley "
      "share: the factor's effect averaged over the orders in which the factors can be changed, "
      "seed by seed, so the shares add up to the gain; 95 % CI over seeds). A share is given only "
      "where the gain itself is detectable.\n\n",
      where, Code(from), Code(to));
  std::string header = fmt::format("| metric | gain {} − {} |", Code(to), Code(from));
  std::string rule = "|---|---|";
  for (const std::string& f : factors) {
    header += fmt::format(" {} | share |", Code(f));
    rule += "---|---|";
  }
  if (!inter.empty()) {
    header += " interaction |";
    rule += "---|";
  }
  out += header + "\n" + rule + "\n";
  for (const json* g : gains) {
    const std::string metric = g->value("metric", "");
    const bool gain_detectable = Detectable(*g);
    std::string row = fmt::format("| {} | {}{} |", Noun(metric), DeltaText(*g),
                                  gain_detectable ? "" : " (not detectable)");
    for (const std::string& factor : factors) {
      const json* s = nullptr;
      for (const json* x : shares) {
        if (x->value("metric", "") == metric && x->value("factor", "") == factor) s = x;
      }
      if (s == nullptr) {
        row += " — | — |";
        continue;
      }
      const std::optional<double> share = Num(*s, "share_pct");
      const std::string share_text =
          gain_detectable && share ? fmt::format("{} %", Sig(*share, 2)) : "—";
      row +=
          fmt::format(" {}{} | {} |", DeltaText(*s), Detectable(*s) ? "" : " (n.s.)", share_text);
    }
    if (!inter.empty()) {
      const json* x = nullptr;
      for (const json* i : inter) {
        if (i->value("metric", "") == metric) x = i;
      }
      row += x != nullptr ? fmt::format(" {}{} |", DeltaText(*x), Detectable(*x) ? "" : " (n.s.)")
                          : " — |";
    }
    out += row + "\n";
  }
  out += fmt::format(
      "\nEach factor's column is its contribution to the gain (moving it from {}'s level to {}'s), "
      "n.s.: its CI includes 0; the interaction is what the two factors do together beyond their "
      "separate effects (split evenly between them in the shares).\n\n",
      Code(from), Code(to));
}

// ------------------------------------------------------------------ comparability

std::string ValueText(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_null()) return "null";
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number()) return fmt::format("{:.6g}", v.get<double>());
  return v.dump();
}

void WriteComparability(std::string& out, const json& summary, const json& study) {
  const std::vector<std::string> controllers =
      study.value("controllers", std::vector<std::string>{});
  const json comp = study.value("comparability", json::object());
  if (controllers.size() < 2) return;
  // Keys of another controller family (absent for some) are counted, not listed: a PID has no
  // sliding-surface slope to compare with an SMC's.
  std::vector<std::string> shown;
  std::size_t family_keys = 0;
  for (const auto& [key, values] : comp.items()) {
    // A reference, not the binding itself: clang 14 (the fuzz build) cannot capture a binding.
    const auto& by_controller = values;
    const bool everywhere =
        std::all_of(controllers.begin(), controllers.end(),
                    [&](const std::string& c) { return by_controller.contains(c); });
    if (!everywhere && key.starts_with("controller.") && key != "controller.name") {
      ++family_keys;
    } else {
      shown.push_back(key);
    }
  }
  if (shown.empty()) {
    out +=
        "**What differs between these controllers**: nothing but the controller: every "
        "resolved scenario key is the same for all of them.\n\n";
  } else {
    out +=
        "**What differs between these controllers** (every resolved scenario key whose value "
        "is not the same for all of them; `effective.*`: what the run really uses once the "
        "presets and paper mode are applied; — : the key does not exist for that "
        "controller):\n\n";
    std::string header = "| key |";
    std::string rule = "|---|";
    for (const std::string& c : controllers) {
      header += fmt::format(" {} |", Code(c));
      rule += "---|";
    }
    out += header + "\n" + rule + "\n";
    for (const std::string& key : shown) {
      std::string row = fmt::format("| `{}` |", key);
      for (const std::string& c : controllers) {
        row += fmt::format(" {} |", comp[key].contains(c) ? ValueText(comp[key][c]) : "—");
      }
      out += row + "\n";
    }
    out += "\n";
  }
  if (family_keys > 0) {
    out += fmt::format(
        "Besides these, {} gain keys exist for some of these controllers only (each controller "
        "family has its own gains, at their defaults unless listed above); summary.json "
        "`comparability` lists them.\n\n",
        family_keys);
  }
  // The switching-gain warnings of the study's groups.
  std::vector<std::string> warnings;
  bool any_with_observer = false, any_without_observer = false;
  const std::vector<std::string> scenarios = study.value("scenarios", std::vector<std::string>{});
  if (summary.contains("switching_gain_warnings")) {
    std::map<std::pair<std::string, std::string>, std::vector<std::string>> by_group;
    std::vector<std::pair<std::string, std::string>> order;
    for (const json& w : summary["switching_gain_warnings"]) {
      const std::string s = w.value("scenario", ""), c = w.value("controller", "");
      if (std::find(scenarios.begin(), scenarios.end(), s) == scenarios.end() ||
          std::find(controllers.begin(), controllers.end(), c) == controllers.end()) {
        continue;
      }
      const auto key = std::make_pair(s, c);
      if (!by_group.contains(key)) order.push_back(key);
      by_group[key].push_back(fmt::format("{} {} < {}{}", w.value("channel", ""),
                                          Sig(w.value("gain", 0.0)), Sig(w.value("bound", 0.0)),
                                          w.value("unit", "") == "m/s^2" ? " m/s²" : " rad/s²"));
    }
    for (const auto& key : order) {
      bool observer = false;
      for (const json& w : summary["switching_gain_warnings"]) {
        if (w.value("scenario", "") == key.first && w.value("controller", "") == key.second) {
          observer = w.value("observer", false);
        }
      }
      (observer ? any_with_observer : any_without_observer) = true;
      warnings.push_back(fmt::format(
          "{}{} ({}; {})", Code(key.second), scenarios.size() > 1 ? " on " + Code(key.first) : "",
          JoinList(by_group[key]), observer ? "an observer compensates d̂" : "no observer"));
    }
  }
  if (!warnings.empty()) {
    std::string closing;
    if (any_without_observer) {
      closing +=
          " Without an observer the reaching term cannot hold the sliding surface against such a "
          "disturbance, so part of those controllers' deviation is built into their gains, not "
          "their reaching law.";
    }
    if (any_with_observer) {
      closing +=
          " With the observer, k only has to cover the residual |d − d̂| (about 3|ḋ|/ω_o), not "
          "the disturbance itself.";
    }
    out += fmt::format(
        "**Switching gain below the disturbance bound** (k < the bound the scenario's disturbances "
        "imply, D1: |μ| + 3σ; docs/model.md §7.1): {}.{}\n\n",
        JoinList(warnings), closing);
  }
}

void WriteTuning(std::string& out, const json& study) {
  if (!study.contains("tuning") || !study["tuning"].is_object()) return;
  const json& t = study["tuning"];
  std::vector<std::string> seeds;
  if (t.contains("seeds") && t["seeds"].is_array()) {
    for (const json& s : t["seeds"]) seeds.push_back(s.dump());
  }
  if (!t.value("done", true)) {
    // A plan summarised without its search (a library caller that runs a tuned study's plan as
    // it was read; the CLI tunes it first, Python refuses it): the labels fly the experiment's own
    // gains, and the page must not say they were tuned.
    out += fmt::format(
        "**Tuning not run**: this study's controllers are to be tuned with `{}` for `{}` on the "
        "training seeds {}, but these runs were made without the search (`rotorlab run` and "
        "`rotorlab reproduce` tune), so every label flies the experiment's own gains.\n\n",
        t.value("method", ""), t.value("objective", ""), JoinList(seeds));
    return;
  }
  out += fmt::format(
      "**Tuning**: each controller tuned with `{}` ({} evaluations at most, optimizer seed {}) for "
      "`{}` on the training seeds {}, disjoint from this experiment's seeds, which are therefore "
      "held out; the tuned gains are in `{}`.\n\n",
      t.value("method", ""), t.value("budget", 0), t.value("optimizer_seed", 0),
      t.value("objective", ""), JoinList(seeds), t.value("folder", "tuned/"));
  if (!t.contains("controllers")) return;
  out +=
      "| controller | tuned values | objective on the training seeds | evaluations |\n"
      "|---|---|---|---|\n";
  for (const auto& [label, c] : t["controllers"].items()) {
    std::vector<std::string> values;
    if (c.contains("tuned") && c["tuned"].is_object()) {
      for (const auto& [key, v] : c["tuned"].items()) {
        values.push_back(fmt::format("`{}` = {}", key, ValueText(v)));
      }
    }
    const std::optional<double> before = Num(c, "objective_start");
    const std::optional<double> after = Num(c, "objective_best");
    out += fmt::format("| {} | {} | {} → {} | {} |\n", Code(label), JoinList(values),
                       before ? Sig(*before, 4) : "—", after ? Sig(*after, 4) : "—",
                       c.value("evaluations", 0));
  }
  out += "\n";
}

// ------------------------------------------------------------------ differences

struct Difference {
  std::string setting;
  std::string paper;
  std::string used;
  std::string source;
  // Comparability keys (prefixes): a study measures the setting when two of its controllers
  // differ in these keys and in nothing else.
  std::vector<std::string> keys;
  std::string otherwise;  // what to say when no study varies it
};

// Do controllers i and j of the study differ, and only in keys with one of these prefixes?
bool CleanContrast(const ExperimentStudy& study, std::size_t i, std::size_t j,
                   const std::vector<std::string>& prefixes) {
  bool differ = false;
  for (const ComparabilityRow& row : study.comparability) {
    if (row.values[i] == row.values[j]) continue;
    const bool matched = std::any_of(prefixes.begin(), prefixes.end(),
                                     [&](const std::string& p) { return row.key.starts_with(p); });
    if (!matched) return false;
    differ = true;
  }
  return differ;
}

std::string Fmt(double v) {
  return Sig(v, 4);
}

}  // namespace

json FindingsToJson(const std::vector<Finding>& findings) {
  json out = json::array();
  for (const Finding& f : findings) {
    json e = json::object();
    e["study"] = f.study;
    e["scenario"] = f.scenario;
    e["metric"] = std::string(f.metric);
    e["kind"] = std::string(FindingKindName(f.kind));
    e["factor"] = f.factor.empty() ? json(nullptr) : json(f.factor);
    e["a"] = f.a;
    e["b"] = f.b;
    e["mean_diff"] = f.mean_diff;
    e["ci95"] = Interval(f.ci95_low, f.ci95_high);
    e["n"] = f.n;
    e["verdict"] = std::string(VerdictName(f.verdict));
    e["sd_diff"] = f.sd_diff;
    e["mean_a"] = f.mean_a;
    e["mean_b"] = f.mean_b;
    e["win_rate"] = f.win_rate;
    e["wins_a"] = f.wins_a;
    e["wins_b"] = f.wins_b;
    e["ties"] = f.ties;
    e["identical"] = f.identical;
    e["constant"] = f.constant;
    e["share_pct"] = OptionalNumber(f.share_pct);
    out.push_back(std::move(e));
  }
  return out;
}

json DesignToJson(const ExperimentStudy& study) {
  if (!study.design) return nullptr;
  const FactorialDesign& d = *study.design;
  json factors = json::array();
  for (const DesignFactor& f : d.factors) {
    factors.push_back({{"name", f.name}, {"levels", f.levels}});
  }
  json cells = json::object();
  for (std::size_t c = 0; c < study.controllers.size() && c < d.cells.size(); ++c) {
    json levels = json::array();
    for (std::size_t f = 0; f < d.factors.size(); ++f) {
      levels.push_back(d.factors[f].levels.at(d.cells[c][f]));
    }
    cells[study.controllers[c]] = std::move(levels);
  }
  json gain = nullptr;
  if (d.gain_from && d.gain_to) gain = {{"from", *d.gain_from}, {"to", *d.gain_to}};
  return {{"factors", std::move(factors)}, {"cells", std::move(cells)}, {"gain", std::move(gain)}};
}

json ComparabilityToJson(const ExperimentStudy& study) {
  json out = json::object();
  for (const ComparabilityRow& row : study.comparability) {
    json values = json::object();
    for (std::size_t c = 0; c < row.values.size() && c < study.controllers.size(); ++c) {
      if (row.values[c]) values[study.controllers[c]] = TypedValue(*row.values[c]);
    }
    out[row.key] = std::move(values);
  }
  return out;
}

json TuningToJson(const ExperimentStudy& study) {
  if (!study.tuning) return nullptr;
  const StudyTuning& t = *study.tuning;
  json controllers = json::object();
  for (const TunedController& c : t.controllers) {
    json tuned = json::object();
    for (const std::string& o : c.tuned) {
      const std::size_t eq = o.find('=');
      tuned[o.substr(0, eq)] = TypedValue(o.substr(eq + 1));
    }
    controllers[c.label] = {{"params", c.params},
                            {"start", c.start},
                            {"tuned", std::move(tuned)},
                            {"objective_start", OptionalNumber(c.objective_start)},
                            {"objective_best", OptionalNumber(c.objective_best)},
                            {"evaluations", c.evaluations}};
  }
  return {{"objective", t.objective}, {"method", t.method},
          {"budget", t.budget},       {"optimizer_seed", t.optimizer_seed},
          {"seeds", t.seeds},         {"done", t.done},
          {"folder", "tuned/"},       {"controllers", std::move(controllers)}};
}

json GainWarningsToJson(const ExperimentPlan& plan) {
  json out = json::array();
  const std::size_t seeds = plan.seeds.size();
  for (std::size_t g = 0; g < plan.groups.size(); ++g) {
    if (g * seeds >= plan.runs.size()) continue;
    for (const GainShortfall& s : SwitchingGainShortfalls(plan.runs[g * seeds].params)) {
      out.push_back({{"scenario", plan.groups[g].scenario},
                     {"controller", plan.groups[g].controller},
                     {"channel", s.channel},
                     {"gain_key", s.gain_key},
                     {"gain", s.gain},
                     {"bound", s.bound},
                     {"unit", s.unit},
                     {"sources", s.sources},
                     {"observer", s.observer}});
    }
  }
  return out;
}

json DifferencesFromPaperToJson(const ExperimentPlan& plan) {
  json out = json::array();
  if (plan.runs.empty()) return out;
  const ScenarioParams& s = plan.runs.front().params;
  // The first run with an observer, for the bandwidths actually used.
  const ScenarioParams* observed = nullptr;
  for (const RunSpec& r : plan.runs) {
    if (ResolveEstimation(r.params).observer.kind != ObserverKind::kNone) {
      observed = &r.params;
      break;
    }
  }
  const ObserverParams& o =
      observed != nullptr ? ResolveEstimation(*observed).observer : s.estimation.observer.settings;
  const QuadrotorParams& a = s.airframe;
  const auto* sliding = s.controller.As<SlidingModeParams>();

  std::vector<Difference> list = {
      {"accelerometer sampling",
       "f̃_B = f_B + n_a sampled at 100 Hz (a point sample)",
       s.sensors.accel_averaging ? "integrating: the mean specific force over each 10-ms period "
                                   "(`sensors.accel_averaging: true`)"
                                 : "point sample (`sensors.accel_averaging: false`)",
       "docs/model.md §3: a point sample aliases the loop-synchronous rotor chattering of a "
       "sign-law "
       "SMC into a bias of the position estimate",
       {"sensors.accel_averaging"},
       ""},
      {"disturbance-observer bandwidths",
       "\"non-negative\" bandwidths, no values (eqs. 28–35)",
       fmt::format("LESO ω_o = {} rad/s (x, y, z, 100 Hz) and {} rad/s (φ, θ, ψ, 500 Hz), "
                   "{} discretisation",
                   Fmt(o.position_bandwidth_radps), Fmt(o.attitude_bandwidth_radps),
                   o.discretisation == EsoDiscretisation::kEuler ? "forward-Euler" : "ZOH"),
       "docs/model.md §10.1 (2–6 rad/s and 15–60 rad/s were stable; 10 rad/s in position raised "
       "chattering and saturation)",
       {"estimation.observer.position_bandwidth_radps",
        "estimation.observer.attitude_bandwidth_radps"},
       "not varied here (a sweep over `estimation.observer.position_bandwidth_radps` measures it, "
       "docs/sweeps.md)"},
      {"which controllers get the observer",
       "C-SMC and C-FSMC without the DO, C-DLSDF with it",
       "the presets (`estimation.observer.kind: preset`: none for smc and fsmc, the LESO for "
       "dlsdf); "
       "the fair comparison gives all three the LESO",
       "docs/model.md §15.2",
       {"effective.observer", "estimation.observer"},
       ""},
      {"Table 4 (FSMC rules)",
       "duplicated labels (NS twice, PB/NB mislabelled) and row NB = NB NB NB NB NB NS Z",
       "the Toeplitz table k(i, j) = clip(i + j, −3, 3), row NB = NB NB NB NB NM NS Z",
       "docs/model.md §7.3 (errata E16, E17): the only table consistent with the other rows",
       {},
       "not measured: the printed table cannot be implemented as written"},
      {"Table 5 and the signed distance",
       "G = signed distance to the switching line, membership functions \"with different x-index "
       "values\", α unspecified",
       fmt::format("G = (ξ_sn + α ξ_o)/√(1 + α²), α = {}, triangles at 0.1414 k",
                   sliding != nullptr ? Fmt(sliding->alpha) : std::string("1")),
       "docs/model.md §7.4 (erratum E18)",
       {},
       "not measured (no alternative reading is implemented)"},
      {"sliding surface",
       "s_f = ė − c e (eq. 21), unstable for c > 0",
       "s = ė + λe, e = r − y",
       "docs/model.md §7.1 (erratum E12)",
       {},
       "not measured: the printed surface diverges"},
      {"rotor coefficients and rotor speed",
       fmt::format(
           "Table 3: K_t = 0.0221, K_d = 0.00748, so Ω_h = 17.5 rad/s (167 rpm) for 2.75 kg"),
       fmt::format("airframe `{}`: K_t = {}, K_d = {}, Ω_h = {} rad/s, J_r = {}", a.name,
                   Fmt(a.thrust_coeff), Fmt(a.drag_coeff), Fmt(a.hover_rotor_speed()),
                   Fmt(a.rotor_inertia_kgm2)),
       "docs/model.md §2.1 (Table 3 kept as the default; the realistic preset has Ω_h = 500 rad/s)",
       {"airframe"},
       ""},
      {"motor lag",
       "the DO block \"includes a delay of motors\" (Fig. 11), no time constant",
       s.plant.motor_lag ? fmt::format("first-order rotor lag τ_m = {} s in the plant and in the "
                                       "controller-side motor model",
                                       Fmt(a.motor_time_constant_s))
                         : std::string("off"),
       "docs/model.md §2.2 (measured together with the true state: paper mode changes both)",
       {"effective.motor_lag", "effective.motor_model", "plant.motor_lag", "paper_mode",
        "effective.state_source"},
       ""},
      {"state the baselines see",
       "unclear whether C-SMC and C-FSMC use the estimator (open question Q1)",
       "every controller sees the position estimator, AHRS and gyro (`estimation.state_source: "
       "estimator`); paper mode gives SMC and FSMC the true state without motor lag",
       "docs/model.md §11, §15.2",
       {"effective.state_source", "estimation.state_source"},
       ""},
      {"channel gains",
       "no gain values",
       sliding != nullptr
           ? fmt::format("λ, ρ, k of docs/model.md §7.5 (position k = {}/{}/{} m/s²)",
                         Fmt(sliding->x.k), Fmt(sliding->y.k), Fmt(sliding->z.k))
           : std::string("each controller's documented defaults"),
       "docs/model.md §7.5; with D1 the position k is below |μ| + 3σ (see the switching-gain "
       "warnings)",
       {"controller.x", "controller.y", "controller.z", "controller.roll", "controller.pitch",
        "controller.yaw"},
       "not measured as a paired comparison (no study runs a controller at two sets of gains); "
       "tuned-comparison gives each tuned controller's objective on its training seeds at the "
       "default gains and at the tuned ones"},
      {"disturbance magnitudes",
       "a random disturbance from 25 s, amplitudes not given",
       "D1: μ = (0.5, −0.4, −0.6) m/s², σ = 0.4 m/s² held 0.1 s, low-passed τ = 0.3 s",
       "docs/model.md §13",
       {"disturbances"},
       "the robustness study runs the stronger D1 and other disturbances on other scenarios"},
      {"trajectory and initial condition",
       "a helix, parameters not given",
       "r = 2 m, 25 s per turn, z0 = 1 m, climb 0.1 m/s, from rest at the origin (so the run "
       "starts 2.24 m off the path)",
       "docs/model.md §4",
       {},
       "the tracking-phase metrics (from `metrics.tracking_start_s`) leave the take-off out"},
      {"metric definitions",
       "chattering, control input energy and steady-state error in Table 6 without definitions",
       "docs/metrics.md (M1–M8) and docs/model.md §14; the tables use the tracking phase",
       "docs/model.md §14 (erratum E25); the paper's Table 6 numbers are not comparable",
       {},
       "not comparable with the paper's numbers"},
      {"execution time",
       "\"100 s / 50 s\" (uninterpretable)",
       "median and p99 per call of a dedicated replay pass (docs/experiment-output.md)",
       "docs/model.md §14 (M9)",
       {},
       "machine-dependent; not comparable"},
  };
  for (const Difference& d : list) {
    std::vector<std::string> studies;
    for (const ExperimentStudy& st : plan.studies) {
      bool measures = false;
      const std::size_t n = st.controllers.size();
      for (std::size_t i = 0; i < n && !measures && !d.keys.empty(); ++i) {
        for (std::size_t j = i + 1; j < n && !measures; ++j) {
          measures = CleanContrast(st, i, j, d.keys);
        }
      }
      if (measures) studies.push_back(st.name);
    }
    out.push_back({{"setting", d.setting},
                   {"paper", d.paper},
                   {"used", d.used},
                   {"source", d.source},
                   {"measured_by", studies},
                   {"note", d.otherwise}});
  }
  return out;
}

std::string FormatStudyPreambleMarkdown(const json& summary, std::string_view name) {
  const json* study = FindStudy(summary, name);
  if (study == nullptr) return "";
  std::string out;
  const std::vector<std::string> scenarios = study->value("scenarios", std::vector<std::string>{});
  for (const std::string& scenario : scenarios) {
    WriteScenarioFindings(out, summary, *study, scenario, scenarios.size());
    if (study->contains("design") && (*study)["design"].is_object()) {
      WriteDesign(out, summary, *study, scenario, scenarios.size());
    }
  }
  WriteTuning(out, *study);
  WriteComparability(out, summary, *study);
  return out;
}

std::string FormatFindingsAppendixMarkdown(const json& summary) {
  std::string out;
  if (!summary.contains("findings") || !summary.contains("studies")) return out;
  for (const json& study : summary["studies"]) {
    const std::string name = study.value("name", "");
    std::string rows;
    for (const json& f : summary["findings"]) {
      if (f.value("study", "") != name) continue;
      const std::string kind = f.value("kind", "");
      std::string what;
      if (kind == "pair" || kind == "gain") {
        what = fmt::format("{} − {}", Code(f.value("a", "")), Code(f.value("b", "")));
      } else {
        what = fmt::format("{}: {} − {}", Code(f.value("factor", "")), Code(f.value("a", "")),
                           Code(f.value("b", "")));
      }
      const std::optional<double> share = Num(f, "share_pct");
      const std::string rel = RelativeText(f);
      rows += fmt::format("| {} | {} | {} | {} | {} | {}{} | {} | {} |\n",
                          Code(f.value("scenario", "")), kind, Code(f.value("metric", "")), what,
                          DeltaText(f), rel.empty() ? "—" : rel.substr(2),
                          share ? fmt::format(" (share {} %)", Sig(*share, 2)) : "",
                          f.value("n", 0), f.value("verdict", ""));
    }
    if (rows.empty()) continue;
    out += fmt::format("### Study `{}`\n\n", name);
    out +=
        "| scenario | kind | metric | comparison | Δ [95 % CI] | relative | n | verdict |\n"
        "|---|---|---|---|---|---|---|---|\n";
    out += rows + "\n";
  }
  return out;
}

std::string FormatDifferencesMarkdown(const json& summary) {
  std::string out;
  if (!summary.contains("differences_from_paper")) return out;
  out +=
      "Every setting where these runs depart from the paper's description (Abro et al. 2021), "
      "where the choice comes from, the value used, and the study of this experiment that "
      "measures its effect:\n\n";
  for (const json& d : summary["differences_from_paper"]) {
    std::vector<std::string> studies;
    if (d.contains("measured_by") && d["measured_by"].is_array()) {
      for (const json& s : d["measured_by"]) studies.push_back(Code(s.get<std::string>()));
    }
    const std::string measured =
        studies.empty() ? d.value("note", std::string("not measured in this experiment"))
                        : fmt::format("measured by {}", JoinList(studies));
    out += fmt::format("* **{}.** Paper: {}. Used: {}. From: {}. Effect: {}.\n",
                       d.value("setting", ""), d.value("paper", ""), d.value("used", ""),
                       d.value("source", ""),
                       measured.empty() ? "not measured in this experiment" : measured);
  }
  out += "\n";
  return out;
}

}  // namespace rotorlab::io
