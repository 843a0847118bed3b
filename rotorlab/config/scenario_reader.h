#pragma once
// Scenario files: YAML text <-> ScenarioParams (docs/scenario-format.md; spec §15.1 for the shipped
// scenarios). The reader is strict: every key must be known, every value of the right type and
// finite, and the converted scenario must pass ScenarioParams::Validate(); anything else throws a
// ConfigError naming file, line, key and reason. Absent keys keep the defaults of the params
// structs. This is an edge module: nothing here is called during a simulation.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "rotorlab/config/config_error.h"
#include "rotorlab/sim/scenario.h"

namespace rotorlab {

// Reads and converts a scenario file. `overrides` are "dotted.key=value" strings (the CLI's
// --set), applied in order to the YAML tree before conversion; the value is parsed as a YAML
// node ("3", "[1, 1, 2]", "{type: circle}"). List entries are addressed by index, either as
// "disturbances.0.start_s" or "disturbances[0].start_s". Problems inside an override are reported
// with file "--set".
ScenarioParams LoadScenarioFile(const std::filesystem::path& path,
                                const std::vector<std::string>& overrides = {});

// The same from text; `source_name` is the file name used in error messages.
ScenarioParams ParseScenario(std::string_view yaml_text, std::string_view source_name,
                             const std::vector<std::string>& overrides = {});

// A scenario file, or the name of a shipped scenario (`rotorlab list scenarios`, builtin.h) when
// no file of that name exists; errors name "builtin:NAME" for a shipped one.
ScenarioParams LoadScenarioSource(const std::string& file_or_name,
                                  const std::vector<std::string>& overrides = {});

// The same, switched to `controller` with that controller's own defaults (then the overrides)
// when it names a different controller than the scenario's: `rotorlab simulate --controller` and
// the Python module's simulate(controller="name"). An empty `controller` keeps the scenario's; an
// unknown one is a ConfigError naming "--controller".
ScenarioParams LoadScenarioWithController(const std::string& file_or_name,
                                          const std::string& controller,
                                          const std::vector<std::string>& overrides);

// The fully resolved scenario as YAML: every key of every section with its value (numbers in
// shortest round-trip form), so ParseScenario(DumpScenarioYaml(s)) reproduces s exactly. Written
// next to every run's output.
std::string DumpScenarioYaml(const ScenarioParams& scenario);

}  // namespace rotorlab
