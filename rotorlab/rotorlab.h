#pragma once
// rotorlab's public C++ API in one include: <rotorlab/rotorlab.h>. Link rotorlab::rotorlab
// (find_package(rotorlab CONFIG REQUIRED)) or `pkg-config --cflags --libs rotorlab`.
//
//   scenarios      rotorlab/config/scenario_reader.h   LoadScenarioFile, ParseScenario, --set
//                  rotorlab/config/builtin.h           the shipped scenarios and experiments
//   declarations   rotorlab/core/params.h, kinds.h     ParamDeclaration, KindValue, registries
//   kinds          rotorlab/control/controller_registry.h, trajectory/trajectory_registry.h,
//                  disturbance/disturbance_registry.h  Register{Controller,Trajectory,Disturbance}
//   simulation     rotorlab/sim/simulator.h            Simulate, and the step API (Simulation)
//   metrics        rotorlab/experiment/run_scoring.h   ScoreRun: every metric of a run
//   outputs        rotorlab/io/run_output.h            log.csv, summary.json, scenario.yaml
//   plugins        rotorlab/plugin/plugin.h, plugin_loader.h
//   version        rotorlab/version.h                  VersionString(), ROTORLAB_VERSION_STRING
//
// Public interface: a change that breaks it says so in its commit and in the docs.

#include "rotorlab/config/builtin.h"
#include "rotorlab/config/config_error.h"
#include "rotorlab/config/experiment_reader.h"
#include "rotorlab/config/param_docs.h"
#include "rotorlab/config/scenario_reader.h"
#include "rotorlab/control/controller.h"
#include "rotorlab/control/controller_registry.h"
#include "rotorlab/core/kinds.h"
#include "rotorlab/core/params.h"
#include "rotorlab/core/sim_log.h"
#include "rotorlab/core/types.h"
#include "rotorlab/disturbance/disturbance.h"
#include "rotorlab/disturbance/disturbance_registry.h"
#include "rotorlab/experiment/run_scoring.h"
#include "rotorlab/io/run_output.h"
#include "rotorlab/plugin/plugin.h"
#include "rotorlab/plugin/plugin_loader.h"
#include "rotorlab/sim/scenario.h"
#include "rotorlab/sim/simulator.h"
#include "rotorlab/trajectory/trajectory.h"
#include "rotorlab/trajectory/trajectory_registry.h"
#include "rotorlab/version.h"
