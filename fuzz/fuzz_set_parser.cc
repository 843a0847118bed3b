// libFuzzer target: the --set parser (docs/fuzzing.md). Each line of the input is one
// "dotted.key=value" override, applied in order to the built-in scenario s1-paper as
// `rotorlab simulate s1-paper --set LINE ...` would. Any input must end in a ScenarioParams or a
// ConfigError.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "rotorlab/config/builtin.h"
#include "rotorlab/config/config_error.h"
#include "rotorlab/config/scenario_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    overrides.emplace_back(text.substr(0, nl));
    text.remove_prefix(nl == std::string_view::npos ? text.size() : nl + 1);
  }
  static const std::string_view scenario = rotorlab::FindBuiltinScenario("s1-paper")->yaml;
  try {
    rotorlab::ParseScenario(scenario, "builtin:s1-paper", overrides);
  } catch (const rotorlab::ConfigError&) {
  }
  return 0;
}
