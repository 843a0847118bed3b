// libFuzzer target: the scenario reader (docs/fuzzing.md). Any input must end in a ScenarioParams
// or a ConfigError; anything else (a crash, another exception, a leak, a sanitizer report) is a
// finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "rotorlab/config/config_error.h"
#include "rotorlab/config/scenario_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    rotorlab::ParseScenario(text, "fuzz.yaml");
  } catch (const rotorlab::ConfigError&) {
  }
  return 0;
}
