// libFuzzer target: the experiment reader (docs/fuzzing.md). Any input must end in an
// ExperimentPlan or a ConfigError. `file:` entries are read relative to a folder that does not
// exist, so the target reads no files but the ones an input names by absolute path.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "rotorlab/config/config_error.h"
#include "rotorlab/config/experiment_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    rotorlab::ParseExperiment(text, "fuzz.yaml", "/nonexistent/rotorlab-fuzz");
  } catch (const rotorlab::ConfigError&) {
  }
  return 0;
}
