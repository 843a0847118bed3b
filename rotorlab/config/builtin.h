#pragma once
// The shipped scenarios (scenarios/*.yaml) and experiments (experiments/*.yaml), compiled into
// the library so the CLI can run them from any working directory (`rotorlab list scenarios`,
// `rotorlab experiment reproduce`). The text is the files' text byte for byte, embedded when CMake
// configures (rotorlab/config/CMakeLists.txt lists the files; builtin.cc.in is the template).

#include <span>
#include <string_view>

namespace rotorlab {

struct BuiltinText {
  std::string_view name;  // the file's stem: "s1-paper", "reproduce"
  std::string_view yaml;  // the file's text
};

// Sorted by name.
std::span<const BuiltinText> BuiltinScenarios();
std::span<const BuiltinText> BuiltinExperiments();

// nullptr when there is none of that name.
const BuiltinText* FindBuiltinScenario(std::string_view name);
const BuiltinText* FindBuiltinExperiment(std::string_view name);

}  // namespace rotorlab
