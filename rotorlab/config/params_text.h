#pragma once
// Internal to the config module: declared values as YAML text, shared by the resolved-scenario
// writer and `rotorlab describe`.

#include <string>
#include <string_view>

#include "rotorlab/core/params.h"

namespace rotorlab::config_internal {

// Shortest round-trip form; .nan / .inf / -.inf for the non-finite values.
std::string FormatDouble(double value);
// A YAML double-quoted scalar; escapes everything outside printable ASCII except UTF-8 bytes.
std::string Quote(std::string_view text);
// A scalar, vector, matrix or enum field of `object` as a YAML flow value ("2.75", "[0, 0, 1]",
// "full", "null"); empty for sections, presets and kinds.
std::string FormatScalarField(const ParamField& f, const void* object);

}  // namespace rotorlab::config_internal
