// `rotorlab export-fll --controller fsmc|dlsdf [--channel NAME] [--scenario FILE] [--out FILE]`:
// the reaching law's rule base as fuzzylite FLL text, so it can be opened in fuzzylite tools. The
// rule base is the same for every channel; --channel adds that channel's input scaling (lambda,
// phi_s, beta_r, g_sn, g_o) as comments, from the scenario's gains or the controller's defaults.
#include <fmt/format.h>

#include <map>
#include <optional>
#include <string>

#include "commands.h"
#include "rotorlab/config/scenario_reader.h"
#include "rotorlab/control/controller_registry.h"
#include "rotorlab/control/sliding_mode_params.h"
#include "rotorlab/fuzzy/fll_export.h"
#include "rotorlab/io/file_writer.h"

namespace rotorlab::cli {
namespace {

struct ExportOptions {
  std::string controller;
  std::string channel;
  std::string scenario;
  std::string out;
};

const SlidingChannelGains& ChannelGains(const SlidingModeParams& p, const std::string& channel) {
  const std::map<std::string, const SlidingChannelGains*> channels = {
      {"x", &p.x},       {"y", &p.y},         {"z", &p.z},
      {"roll", &p.roll}, {"pitch", &p.pitch}, {"yaw", &p.yaw}};
  const auto it = channels.find(channel);
  if (it == channels.end()) {
    throw ConfigError(
        ConfigError::Location{"--channel", 0, "channel"},
        fmt::format("unknown channel '{}' (valid: x, y, z, roll, pitch, yaw)", channel));
  }
  return *it->second;
}

}  // namespace

void RegisterExportFll(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<ExportOptions>();
  auto* cmd = app.add_subcommand("export-fll", "Write a fuzzy reaching law as fuzzylite FLL text");
  cmd->add_option("--controller", opt->controller,
                  "fsmc (7x7 rule table) or dlsdf (signed distance)")
      ->required()
      ->check(CLI::IsMember({"fsmc", "dlsdf"}));
  cmd->add_option("--channel", opt->channel, "x, y, z, roll, pitch or yaw: add its input scaling");
  cmd->add_option("--scenario", opt->scenario, "take the channel gains from this scenario");
  cmd->add_option("--out", opt->out, "write to this file instead of stdout");
  cmd->callback([opt, &exit_code] {
    try {
      SlidingModeParams params = ControllerConfig(opt->controller).Get<SlidingModeParams>();
      if (!opt->scenario.empty()) {
        const ScenarioParams s = LoadScenarioWithController(opt->scenario, opt->controller, {});
        params = s.controller.Get<SlidingModeParams>();
      }
      std::optional<fuzzy::FllChannelInfo> channel;
      if (!opt->channel.empty()) {
        const SlidingChannelGains& g = ChannelGains(params, opt->channel);
        channel = fuzzy::FllChannelInfo{opt->channel, g.lambda, g.phi_s, g.beta_r};
      }
      const auto kind =
          opt->controller == "fsmc" ? fuzzy::FllEngineKind::kFsmc : fuzzy::FllEngineKind::kDlsdf;
      const std::string fll = fuzzy::ExportFll(kind, params.t_norm, channel);
      if (opt->out.empty()) {
        fmt::print("{}", fll);
      } else {
        io::WriteFileAtomic(opt->out, fll);
      }
      exit_code = kExitOk;
    } catch (const ConfigError& e) {
      fmt::print(stderr, "{}\n", e.what());
      exit_code = kExitBadInput;
    }
  });
}

}  // namespace rotorlab::cli
