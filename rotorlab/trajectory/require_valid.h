#pragma once
// Construction-time guard shared by the trajectory classes: a trajectory object never holds
// invalid parameters, so Sample() needs no checks. Not for the simulation step (it allocates).

#include <string_view>

#include "rotorlab/core/validation.h"

namespace rotorlab {

// Throws std::invalid_argument("<kind> trajectory: key = value: reason; ...") if `issues` is not
// empty; does nothing otherwise.
void RequireValid(std::string_view kind, const ValidationIssues& issues);

}  // namespace rotorlab
