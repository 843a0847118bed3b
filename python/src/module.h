#pragma once
// Internal to the rotorlab Python extension (_rotorlab): what its three files share. The Python
// package (python/rotorlab/) wraps these in the documented API (docs/python.md).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rotorlab/sim/scenario.h"

namespace rotorlab::python {

namespace py = pybind11;

// A resolved scenario and how it was made (so that a controller switch re-resolves it exactly as
// `rotorlab simulate --controller` does).
struct ScenarioHandle {
  std::string source;                  // what the user named: a path or a shipped name
  std::vector<std::string> overrides;  // "dotted.key=value", in order
  ScenarioParams params;
};

// JSON -> Python objects (dict, list, float, int, bool, str, None).
py::object JsonToPython(const nlohmann::json& value);

// The whole resolved scenario as nested dicts and lists, walked from the declarations: what
// Scenario.get() navigates.
py::dict ScenarioToDict(const ScenarioParams& scenario);

// rotorlab.ConfigError (a ValueError) and rotorlab.ControllerError (a RuntimeError), created by
// the module's init.
py::object& ConfigErrorType();
py::object& ControllerErrorType();

// Raises rotorlab.ConfigError with `message` (the CLI's one line).
[[noreturn]] void RaiseConfigError(const std::string& message);

// The parts of the module each file defines.
void DefineController(py::module_& m);  // controller.cc: the python kind, run_experiment
void DefineEnv(py::module_& m);         // env.cc: the environments' C++ cores

// Registers the `python` controller kind (once; controller.cc).
void RegisterPythonControllerKind();

// Builds the Python-controller scenario for a scenario: its controller replaced by the python kind
// with `python_class` (informative) as its class.
ScenarioParams WithPythonController(const ScenarioParams& scenario,
                                    const std::string& python_class);

}  // namespace rotorlab::python
