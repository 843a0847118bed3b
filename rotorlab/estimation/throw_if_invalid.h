#pragma once
// Internal to the estimation module: the construction-time guard. An estimator or observer object
// never holds invalid parameters, so its per-step methods need no checks. Allocates (only when it
// throws); never called per step.

#include <stdexcept>
#include <string_view>

#include "rotorlab/core/validation.h"

namespace rotorlab::estimation_internal {

// Throws std::invalid_argument("<what>: key = value: reason; ...") if `issues` is not empty.
void ThrowIfInvalid(std::string_view what, const ValidationIssues& issues);

}  // namespace rotorlab::estimation_internal
