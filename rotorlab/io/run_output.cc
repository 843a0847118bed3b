#include "rotorlab/io/run_output.h"

#include "rotorlab/config/scenario_reader.h"
#include "rotorlab/experiment/run_scoring.h"
#include "rotorlab/io/csv_writer.h"
#include "rotorlab/io/file_writer.h"
#include "rotorlab/trajectory/trajectory.h"
#include "rotorlab/version.h"

namespace rotorlab::io {

nlohmann::json RunSummaryJson(const ScenarioParams& s, const SimResult& r, const SimLog& log,
                              const RunOutputInfo& info) {
  nlohmann::json j;
  j["rotorlab_version"] = VersionString();
  j["git"] = info.git;
  if (info.replay) j["mode"] = "replay";
  j["scenario"] = s.name;
  j["scenario_file"] = info.scenario_file;
  if (info.replay) {
    j["commands_file"] = info.replay->commands_file;
    j["command_rows"] = info.replay->command_rows;
  } else {
    j["controller"] = s.controller.name();
  }
  j["seed"] = s.seed;
  j["horizon_s"] = s.horizon_s;
  j["exit_status"] = SimExitName(r.status.exit);
  j["diverged"] = r.status.exit == SimExit::kDiverged;
  j["divergence_reason"] = DivergenceReasonName(r.status.reason);
  j["end_time_s"] = r.status.end_time_s;
  j["physics_steps"] = r.status.steps;
  j["wall_time_s"] = r.wall_time_s;
  j["real_time_factor"] = r.real_time_factor;
  j["inner_ticks"] = r.inner_ticks;
  j["saturated_ticks"] = r.saturated_ticks;
  j["saturation_fraction"] = r.inner_ticks > 0 ? static_cast<double>(r.saturated_ticks) /
                                                     static_cast<double>(r.inner_ticks)
                                               : 0.0;
  j["plant"] = {{"aero", s.aero.enabled},
                {"ground_effect", s.ground_effect.enabled},
                {"battery", s.battery.enabled}};
  if (info.replay) return j;  // no controller: no compute cost, nothing to score

  j["controller_compute_time"] = {{"calls", r.controller_timing.calls},
                                  {"mean_us", r.controller_timing.mean_us},
                                  {"p99_us", r.controller_timing.p99_us},
                                  {"warmup_calls_excluded", ControllerTiming::kWarmupCalls}};
  const ResolvedEstimation est = ResolveEstimation(s);
  j["estimation"] = {{"state_source", std::string(StateSourceName(est.state_source))},
                     {"observer", std::string(ObserverKindName(est.observer.kind))},
                     {"plant_motor_lag", est.plant_motor_lag},
                     {"motor_model", est.motor_model},
                     {"paper_mode", s.paper_mode},
                     {"paper_mode_applied", est.paper_mode_applied},
                     {"noise_free_sensors", s.sensors.noise_free}};
  j["feasibility_warnings"] =
      CheckFeasibility(*MakeTrajectory(s.trajectory), s.airframe, s.horizon_s).warnings;
  nlohmann::json metrics = nlohmann::json::object();
  for (const NamedMetric& m : ScoreRun(s, log)) {
    metrics[std::string(m.name)] = m.value ? nlohmann::json(*m.value) : nlohmann::json(nullptr);
  }
  j["metrics"] = metrics;
  return j;
}

std::unique_ptr<OutputFolder> OpenRunFolder(const std::filesystem::path& dir,
                                            const std::vector<std::filesystem::path>& inputs,
                                            const std::string& out_flag) {
  FolderRequest request;
  request.kind = "simulate";
  request.replace_same_kind = true;
  request.overwrite_flag.clear();  // none: a run's folder is replaced by the next run
  request.out_flag = out_flag;
  for (const std::filesystem::path& p : inputs) {
    std::error_code ec;
    if (!p.empty() && std::filesystem::exists(p, ec)) request.inputs.push_back(p);
  }
  return OutputFolder::Open(dir, request);
}

void WriteRunOutputs(const std::filesystem::path& dir, const ScenarioParams& scenario,
                     const SimResult& result, const SimLog& log, const RunOutputInfo& info) {
  std::filesystem::create_directories(dir);
  WriteLogCsv(log, dir / "log.csv");
  WriteFileAtomic(dir / "scenario.yaml", DumpScenarioYaml(scenario));
  WriteJsonAtomic(dir / "summary.json", RunSummaryJson(scenario, result, log, info));
}

}  // namespace rotorlab::io
