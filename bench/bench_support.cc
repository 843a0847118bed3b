#include "bench_support.h"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>
#include <utility>

#include "rotorlab/config/builtin.h"
#include "rotorlab/config/scenario_reader.h"
#include "rotorlab/core/rotation.h"
#include "rotorlab/core/sim_log.h"
#include "rotorlab/estimation/acceleration.h"

namespace rotorlab::bench {

namespace {
std::filesystem::path& MutableCliPath() {
  static std::filesystem::path path;
  return path;
}
}  // namespace

void SetCliPath(std::filesystem::path path) {
  MutableCliPath() = std::move(path);
}
const std::filesystem::path& CliPath() {
  return MutableCliPath();
}

ScenarioParams S1Scenario(std::string_view controller, const std::vector<std::string>& overrides) {
  const BuiltinText* s1 = FindBuiltinScenario("s1-paper");
  if (s1 == nullptr) throw std::logic_error("the built-in scenario s1-paper is missing");
  // `controller={name: X}` resets X to its defaults, as `rotorlab simulate --controller X` does.
  std::vector<std::string> all = {fmt::format("controller={{name: {}}}", controller)};
  all.insert(all.end(), overrides.begin(), overrides.end());
  return ParseScenario(s1->yaml, "s1-paper", all);
}

namespace {

std::unique_ptr<ClosedLoopRecording> Record(std::string_view controller_name) {
  const ScenarioParams s = S1Scenario(controller_name);
  auto controller = MakeScenarioController(s);
  Simulation sim(s, *controller);
  SimLog log(LogCapacity(s));
  const auto start_steps =
      static_cast<std::int64_t>(std::llround(kRecordStartS * s.rates.physics_hz));
  const auto window_steps =
      static_cast<std::int64_t>(std::llround(kRecordWindowS * s.rates.physics_hz));
  std::int64_t n = 0;
  for (; n < start_steps; ++n) {
    if (!sim.Tick(log)) throw std::runtime_error("S1 ended before the recorded window");
  }

  auto rec = std::make_unique<ClosedLoopRecording>(sim);
  rec->scenario = s;
  rec->physics_dt_s = 1.0 / s.rates.physics_hz;
  rec->inner_dt_s = 1.0 / s.rates.inner_hz;
  rec->outer_dt_s = 1.0 / s.rates.outer_hz;
  const QuadrotorParams& model = sim.controller_model();
  rec->gravity_mps2 = model.gravity_mps2;
  const Vec3& J = model.inertia_kgm2;
  const Vec3 coupling((J.y() - J.z()) / J.x(), (J.z() - J.x()) / J.y(), (J.x() - J.y()) / J.z());
  // The plant sees S1's mean disturbance force; the disturbance's own state is private.
  ExternalEffects effects;
  effects.force_W = s.airframe.mass_kg * Vec3(0.5, -0.4, -0.6);

  const int inner_every = s.rates.inner_every();
  const int outer_every = s.rates.outer_every();
  for (const std::int64_t end = n + window_steps; n < end; ++n) {
    rec->states.push_back(sim.state());
    if (!sim.Tick(log)) throw std::runtime_error("S1 ended inside the recorded window");
    // The next state's rotor speeds stand in for the command the step was held at.
    PlantInput input;
    input.rotor_speed_cmd = RotorSpeed(sim.state());
    input.effects = effects;
    rec->plant_inputs.push_back(input);

    if (n % outer_every == 0) {
      const SensorSuite& sensors = sim.sensors();
      EstimatorTick tick;
      tick.a_W = WorldAccelerationFromImu(sensors.euler(), sensors.accel_B(), rec->gravity_mps2);
      tick.has_fix = sensors.gps_new_fix() && sensors.gps_fix().has_value();
      if (tick.has_fix) {
        tick.fix_p_W = sensors.gps_fix()->p_W;
        tick.fix_age_s = sim.estimator().time() - sensors.gps_fix()->t_meas_s;
      }
      rec->estimator_ticks.push_back(tick);
      PositionObserverInput pos;
      pos.p_hat_W = sim.estimator().p_W();
      pos.euler_hat = sim.last_control_input().state.euler;
      pos.thrust_accel_mps2 = sim.applied_input_estimate().thrust_N / model.mass_kg;
      pos.f_B = sensors.accel_B();
      rec->position_ticks.push_back(pos);
    }
    if (n % inner_every == 0) {
      const ControlInput& in = sim.last_control_input();
      rec->control_inputs.push_back(in);
      rec->applied_commands.push_back(sim.applied_input_estimate());
      // The attitude observer's arguments, computed as Simulation::RunAttitudeObserver does.
      const Vec3 eta_dot = EulerRateMatrix(in.state.euler) * in.state.w_B;
      AttitudeObserverTick att;
      att.euler_hat = in.state.euler;
      att.f_att =
          Vec3(coupling.x() * eta_dot.y() * eta_dot.z(), coupling.y() * eta_dot.x() * eta_dot.z(),
               coupling.z() * eta_dot.x() * eta_dot.y());
      att.u_mod_att = sim.applied_input_estimate().tau_B.cwiseQuotient(J);
      rec->attitude_ticks.push_back(att);
    }
  }
  return rec;
}

}  // namespace

const ClosedLoopRecording& S1Recording(std::string_view controller) {
  // The suite runs its benchmarks one after another on one thread.
  static std::map<std::string, std::unique_ptr<ClosedLoopRecording>, std::less<>> cache;
  auto it = cache.find(controller);
  if (it == cache.end()) it = cache.emplace(std::string(controller), Record(controller)).first;
  return *it->second;
}

}  // namespace rotorlab::bench
