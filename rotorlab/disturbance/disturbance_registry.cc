// The built-in disturbance kinds (spec §13), registered like any other (RegisterDisturbance), and
// MakeDisturbance, which builds whatever kind a scenario lists.

#include "rotorlab/disturbance/disturbance_registry.h"

#include <memory>

#include "rotorlab/disturbance/disturbance.h"
#include "rotorlab/disturbance/paper_random_disturbance.h"
#include "rotorlab/disturbance/payload_disturbance.h"
#include "rotorlab/disturbance/rotor_loss_disturbance.h"
#include "rotorlab/disturbance/sensor_fault_disturbances.h"
#include "rotorlab/disturbance/step_force_disturbance.h"
#include "rotorlab/disturbance/wind_disturbance.h"

namespace rotorlab {
namespace {

// The factory of a source whose constructor takes only its params.
template <class D, class P>
auto Builds() {
  return [](const P& p, const QuadrotorParams&, int) -> std::unique_ptr<Disturbance> {
    return std::make_unique<D>(p);
  };
}

std::unique_ptr<Disturbance> MakePaperRandom(const PaperRandomParams& p,
                                             const QuadrotorParams& plant, int index) {
  return std::make_unique<PaperRandomDisturbance>(p, plant, index);
}

}  // namespace

void RegisterBuiltinDisturbances(KindRegistry<DisturbanceKind>& registry) {
  RegisterDisturbance<PaperRandomParams>(
      registry,
      {.name = "paper_random",
       .description = "D1: mean + held, low-passed Gaussian acceleration on x, y, z from start_s",
       .make = MakePaperRandom});
  RegisterDisturbance<PaperRandomParams>(
      registry, {.name = "paper_random_strong",
                 .description = "D1-strong: paper_random with mu = (1.5, -1.5, -2), sigma = 1",
                 .defaults = PaperRandomStrong(),
                 .make = MakePaperRandom,
                 .written_name = "paper_random"});
  RegisterDisturbance<PaperRandomParams>(
      registry, {.name = "paper_random_yaw",
                 .description = "D1-yaw: paper_random plus a yaw torque, mu_psi = 0.2 rad/s^2",
                 .defaults = PaperRandomYaw(),
                 .make = MakePaperRandom,
                 .written_name = "paper_random"});
  RegisterDisturbance<WindParams>(
      registry,
      {.name = "wind",
       .description =
           "D2: drag force from mean wind, a 1-cosine gust and optional Dryden turbulence",
       .make = [](const WindParams& p, const QuadrotorParams&,
                  int index) -> std::unique_ptr<Disturbance> {
         return std::make_unique<WindDisturbance>(p, index);
       }});
  RegisterDisturbance<StepForceParams>(
      registry,
      {.name = "step_force",
       .description = "deterministic world force / body torque step over [start_s, end_s)",
       .make = Builds<StepForceDisturbance, StepForceParams>()});
  RegisterDisturbance<PayloadParams>(
      registry, {.name = "payload",
                 .description = "D3: added mass from start_s, optional release",
                 .make = Builds<PayloadDisturbance, PayloadParams>()});
  RegisterDisturbance<RotorLossParams>(
      registry, {.name = "rotor_loss",
                 .description = "D4: effectiveness eta of one rotor (1..4) from start_s",
                 .make = Builds<RotorLossDisturbance, RotorLossParams>()});
  // Not time-varying: ApplyParameterMismatch turns it into the controller's airframe model.
  RegisterDisturbance<ParameterMismatchParams>(
      registry, {.name = "parameter_mismatch",
                 .description = "D5: the controller's model = nominal x (1 + delta)",
                 .make = [](const ParameterMismatchParams&, const QuadrotorParams&,
                            int) -> std::unique_ptr<Disturbance> { return nullptr; }});
  RegisterDisturbance<GpsOutageParams>(
      registry, {.name = "gps_outage",
                 .description = "D6: no GPS fixes during [start_s, start_s + duration_s)",
                 .make = Builds<GpsOutageDisturbance, GpsOutageParams>()});
  RegisterDisturbance<AccelBiasStepParams>(
      registry, {.name = "accel_bias_step",
                 .description = "D6: accelerometer bias step (body frame) from start_s",
                 .make = Builds<AccelBiasStepDisturbance, AccelBiasStepParams>()});
}

KindRegistry<DisturbanceKind>& DisturbanceKind::Registry() {
  static KindRegistry<DisturbanceKind>* registry = [] {
    auto* r = new KindRegistry<DisturbanceKind>("disturbance");
    RegisterBuiltinDisturbances(*r);
    return r;
  }();
  return *registry;
}

std::unique_ptr<Disturbance> MakeDisturbance(const DisturbanceConfig& config,
                                             const QuadrotorParams& plant, int index) {
  return config.kind().make(config.data(), plant, index);
}

}  // namespace rotorlab
