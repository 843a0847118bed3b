#include "rotorlab/config/comparability.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <optional>
#include <set>
#include <vector>

#include "rotorlab/config/params_text.h"
#include "rotorlab/core/params.h"
#include "rotorlab/estimation/estimation_params.h"

namespace rotorlab {
namespace {

// Walks a declared struct (core/params.h) as the resolved-scenario writer does
// (scenario_writer.cc), one dotted key per scalar, vector, matrix or enum field: sections and
// presets nest ("airframe.mass_kg", "airframe.preset"), a kind gives its selector and its fields
// ("controller.name", "controller.x.k"), a list of kinds is indexed ("disturbances[0].type",
// "disturbances[0].mean_mps2"). Values are the writer's text, strings unquoted.
void Flatten(const ParamSchema& schema, const void* object, const std::string& prefix,
             std::map<std::string, std::string>& out) {
  void* obj = const_cast<void*>(object);  // the access functions take void*; nothing is written
  for (const ParamField& f : schema.fields()) {
    const std::string key = prefix.empty() ? f.key : prefix + "." + f.key;
    switch (f.type) {
      case ParamType::kSection:
        Flatten(*f.section, f.address(obj), key, out);
        break;
      case ParamType::kPreset:
        out[key + "." + f.selector] = f.preset_name(object);
        Flatten(*f.section, f.address(obj), key, out);
        break;
      case ParamType::kKind: {
        const auto& value = *static_cast<const ParamsValue*>(f.address(obj));
        out[key + "." + f.selector] = value.info().written_name;
        Flatten(*value.info().schema, value.data(), key, out);
        break;
      }
      case ParamType::kKindList: {
        const std::size_t n = f.list_size(object);
        if (n == 0) out[key] = "[]";
        for (std::size_t i = 0; i < n; ++i) {
          const ParamsValue& value = *f.list_at(obj, i);
          const std::string item = fmt::format("{}[{}]", key, i);
          out[item + "." + f.selector] = value.info().written_name;
          Flatten(*value.info().schema, value.data(), item, out);
        }
        break;
      }
      case ParamType::kString:
        out[key] = f.Ref<std::string>(object);
        break;
      default:
        out[key] = config_internal::FormatScalarField(f, object);
        break;
    }
  }
}

}  // namespace

std::map<std::string, std::string> FlattenScenario(const ScenarioParams& scenario) {
  std::map<std::string, std::string> out;
  Flatten(SchemaOf<ScenarioParams>(), &scenario, "", out);
  out.erase("seed");
  const ResolvedEstimation e = ResolveEstimation(scenario);
  out["effective.observer"] = std::string(ObserverKindName(e.observer.kind));
  out["effective.state_source"] = std::string(StateSourceName(e.state_source));
  out["effective.motor_lag"] = e.plant_motor_lag ? "true" : "false";
  out["effective.motor_model"] = e.motor_model ? "true" : "false";
  return out;
}

std::optional<double> ScenarioNumberAt(const std::string& yaml, const std::string& key) {
  YAML::Node node = YAML::Load(yaml);
  std::size_t start = 0;
  while (start <= key.size()) {
    std::size_t end = key.find_first_of(".[", start);
    if (end == std::string::npos) end = key.size();
    std::string part = key.substr(start, end - start);
    if (!part.empty() && part.back() == ']') part.pop_back();
    if (!part.empty()) {
      const bool index =
          std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; });
      if (index && node.IsSequence()) {
        const std::size_t i = std::stoul(part);
        if (i >= node.size()) return std::nullopt;
        node = node[i];
      } else if (node.IsMap() && node[part]) {
        node = node[part];
      } else {
        return std::nullopt;
      }
    }
    start = end + 1;
  }
  if (!node.IsScalar()) return std::nullopt;
  try {
    return node.as<double>();
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
}

void FillComparability(ExperimentPlan& plan) {
  // The first run of each group stands for it: the runs of a group differ in their seed only.
  std::vector<const ScenarioParams*> first(plan.groups.size(), nullptr);
  const std::size_t seeds = plan.seeds.size();
  for (std::size_t g = 0; g < plan.groups.size(); ++g) {
    if (g * seeds < plan.runs.size()) first[g] = &plan.runs[g * seeds].params;
  }
  std::map<std::size_t, std::map<std::string, std::string>> flat;
  const auto flat_of = [&](std::size_t g) -> const std::map<std::string, std::string>& {
    auto it = flat.find(g);
    if (it == flat.end()) it = flat.emplace(g, FlattenScenario(*first[g])).first;
    return it->second;
  };
  for (ExperimentStudy& study : plan.studies) {
    study.comparability.clear();
    const std::size_t nc = study.controllers.size();
    std::map<std::string, std::vector<std::optional<std::string>>> rows;
    for (std::size_t si = 0; si < study.scenarios.size(); ++si) {
      bool complete = true;
      for (std::size_t c = 0; c < nc; ++c) {
        const std::size_t g = study.groups.at(si * nc + c);
        complete = complete && first[g] != nullptr;
      }
      if (!complete || nc < 2) continue;
      std::set<std::string> keys;
      for (std::size_t c = 0; c < nc; ++c) {
        for (const auto& [k, v] : flat_of(study.groups[si * nc + c])) keys.insert(k);
      }
      for (const std::string& k : keys) {
        if (rows.contains(k)) continue;
        std::vector<std::optional<std::string>> values;
        for (std::size_t c = 0; c < nc; ++c) {
          const auto& f = flat_of(study.groups[si * nc + c]);
          const auto it = f.find(k);
          values.push_back(it == f.end() ? std::nullopt : std::optional<std::string>(it->second));
        }
        bool differ = false;
        for (const auto& v : values) differ = differ || v != values.front();
        if (differ) rows.emplace(k, std::move(values));
      }
    }
    for (auto& [k, v] : rows) study.comparability.push_back(ComparabilityRow{k, std::move(v)});
  }
}

}  // namespace rotorlab
