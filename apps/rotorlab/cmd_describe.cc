// `rotorlab describe controller|trajectory|disturbance NAME [--format text|json]` and
// `rotorlab describe scenario`: every parameter with its unit, default, valid range and meaning,
// read from the declarations (rotorlab/config/param_docs.h). Plugin kinds are described like the
// built-ins.
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.h"
#include "rotorlab/config/param_docs.h"
#include "rotorlab/sim/scenario.h"

namespace rotorlab::cli {
namespace {

using nlohmann::json;

struct DescribeOptions {
  std::string role;
  std::string name;
  std::string format = "text";
};

// A default as JSON: numbers, booleans, null and lists as such, everything else as text.
json DefaultJson(const std::string& text) {
  if (text == "true") return true;
  if (text == "false") return false;
  if (text == "null") return nullptr;
  if (!text.empty() && (text.front() == '[' || text.front() == '"' || text.front() == '-' ||
                        (text.front() >= '0' && text.front() <= '9'))) {
    const json parsed = json::parse(text, nullptr, false);
    if (!parsed.is_discarded()) return parsed;
  }
  return text;
}

void PrintText(const std::string& heading, const std::vector<ParamRow>& rows) {
  fmt::print("{}\n\n", heading);
  std::size_t wk = 3, wu = 4, wd = 7, wv = 5;
  for (const ParamRow& r : rows) {
    wk = std::max(wk, r.key.size());
    wu = std::max(wu, r.unit.size());
    wd = std::max(wd, std::min<std::size_t>(r.default_value.size(), 40));
    wv = std::max(wv, std::min<std::size_t>(r.valid.size(), 40));
  }
  fmt::print("{:<{}}  {:<{}}  {:<{}}  {:<{}}  {}\n", "key", wk, "unit", wu, "default", wd, "valid",
             wv, "meaning");
  for (const ParamRow& r : rows) {
    fmt::print("{:<{}}  {:<{}}  {:<{}}  {:<{}}  {}\n", r.key, wk, r.unit.empty() ? "-" : r.unit, wu,
               r.default_value, wd, r.valid, wv, r.description);
  }
}

int Describe(const DescribeOptions& opt) {
  std::vector<ParamRow> rows;
  json out;
  std::string heading;
  if (opt.role == "scenario") {
    if (!opt.name.empty()) {
      fmt::print(stderr, "rotorlab describe: scenario takes no NAME (got '{}')\n", opt.name);
      return kExitBadInput;
    }
    static const ScenarioParams kDefaults;
    rows = DescribeParams(SchemaOf<ScenarioParams>(), &kDefaults, true);
    heading =
        "scenario file keys (docs/scenario-format.md); a controller's, trajectory's or "
        "disturbance's own keys: rotorlab describe ROLE NAME";
    out = {{"role", "scenario"}};
  } else {
    const KindRegistryBase* registry = RegistryOfRole(opt.role);
    if (opt.name.empty()) {
      fmt::print(stderr, "rotorlab describe: {}: a NAME is required; valid names: {}\n", opt.role,
                 registry->NameList());
      return kExitBadInput;
    }
    const KindInfo* kind = registry->FindInfo(opt.name);
    if (kind == nullptr) {
      fmt::print(stderr, "rotorlab describe: unknown {} '{}'; valid names: {}\n", opt.role,
                 opt.name, registry->NameList());
      return kExitBadInput;
    }
    rows = DescribeParams(*kind->schema, kind->defaults, true);
    heading = fmt::format("{} {}: {} [{}]", opt.role, kind->name, kind->description, kind->origin);
    out = {{"role", opt.role},
           {"name", kind->name},
           {"description", kind->description},
           {"origin", kind->origin},
           {"written_as", kind->written_name}};
  }
  if (opt.format == "json") {
    json params = json::array();
    for (const ParamRow& r : rows) {
      params.push_back({{"key", r.key},
                        {"type", r.type},
                        {"unit", r.unit},
                        {"default", DefaultJson(r.default_value)},
                        {"valid", r.valid},
                        {"description", r.description}});
    }
    out["parameters"] = params;
    fmt::print("{}\n", out.dump(2));
  } else {
    PrintText(heading, rows);
  }
  return kExitOk;
}

}  // namespace

void RegisterDescribe(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<DescribeOptions>();
  auto* cmd = app.add_subcommand(
      "describe",
      "Print every parameter of a controller, trajectory or disturbance (or of the scenario file) "
      "with unit, default, valid range and meaning");
  cmd->add_option("role", opt->role, "controller | trajectory | disturbance | scenario")
      ->required()
      ->check(CLI::IsMember({"controller", "trajectory", "disturbance", "scenario"}));
  cmd->add_option("name", opt->name, "the kind's name (rotorlab list ROLEs)");
  cmd->add_option("--format", opt->format, "text (default) or json")
      ->check(CLI::IsMember({"text", "json"}));
  cmd->callback([opt, &exit_code] { exit_code = Describe(*opt); });
}

}  // namespace rotorlab::cli
