// A plugin for the CLI's plugin tests (tests/cli/plugin_cli_test.cc): one controller, one
// trajectory and one disturbance, so that every command can be tried with plugin kinds, and the
// failures a plugin can have, chosen at load time by ROTORLAB_TEST_PLUGIN_MODE:
//   (unset)         the three kinds, all valid
//   clash           also a controller named `pd`, which the built-ins already have
//   throw_factory   the controller's factory throws
//   bad_defaults    the controller's defaults fail its own declaration
//   throw_register  the registration itself throws
//   empty           registers nothing
// Built a second time against a different version header (fake_version/) for the version check.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

#include "rotorlab/control/pd_controller.h"
#include "rotorlab/disturbance/disturbance.h"
#include "rotorlab/plugin/plugin.h"
#include "rotorlab/trajectory/trajectory.h"

namespace {

// `pd` with its gains scaled: a real controller (the built-in law), one declared key.
struct ScaledPdParams {
  double gain_scale = 1.0;
  static void Declare(rotorlab::ParamDeclaration<ScaledPdParams>& d) {
    d.Field("gain_scale", &ScaledPdParams::gain_scale)
        .Range({0.1, 10.0, false, false})
        .Doc("factor on every gain of the cascaded PD");
  }
};

std::unique_ptr<rotorlab::Controller> MakeScaledPd(const ScaledPdParams& p,
                                                   const rotorlab::ControllerContext& context) {
  rotorlab::PdParams pd;
  pd.position_kp *= p.gain_scale;
  pd.position_kd *= std::sqrt(p.gain_scale);
  return std::make_unique<rotorlab::CascadedPdController>(pd, context);
}

// A straight line at constant speed from `start_m`.
struct LineParams {
  rotorlab::Vec3 start_m{0.0, 0.0, 1.0};
  rotorlab::Vec3 velocity_mps{0.2, 0.0, 0.0};
  static void Declare(rotorlab::ParamDeclaration<LineParams>& d) {
    d.Field("start_m", &LineParams::start_m).Unit("m").Doc("position at t = 0");
    d.Field("velocity_mps", &LineParams::velocity_mps)
        .Unit("m/s")
        .Closed(-5.0, 5.0)
        .Doc("constant velocity");
  }
};

class LineTrajectory : public rotorlab::Trajectory {
 public:
  explicit LineTrajectory(const LineParams& p) : p_(p) {}

 private:
  rotorlab::Reference DoSample(double t) const override {
    rotorlab::Reference r;
    r.p_W = p_.start_m + t * p_.velocity_mps;
    r.v_W = p_.velocity_mps;
    return r;
  }
  std::string_view DoName() const override { return "test_line"; }
  double DoReferenceLength() const override { return 1.0; }
  std::unique_ptr<rotorlab::Trajectory> DoClone() const override {
    return std::make_unique<LineTrajectory>(*this);
  }
  LineParams p_;
};

// A constant world force from start_s.
struct PushParams {
  double start_s = 2.0;
  rotorlab::Vec3 force_N{0.5, 0.0, 0.0};
  static void Declare(rotorlab::ParamDeclaration<PushParams>& d) {
    d.Field("start_s", &PushParams::start_s).Unit("s").NonNegative().Doc("onset");
    d.Field("force_N", &PushParams::force_N).Unit("N").Doc("world-frame force");
  }
};

class PushDisturbance : public rotorlab::Disturbance {
 public:
  explicit PushDisturbance(const PushParams& p) : p_(p) {}

 private:
  void DoApply(double t, double, const rotorlab::StateVector&,
               rotorlab::ExternalEffects& effects) override {
    if (t >= p_.start_s) effects.force_W += p_.force_N;
  }
  void DoReset(std::uint64_t) override {}
  std::string_view DoName() const override { return "test_push"; }
  std::unique_ptr<rotorlab::Disturbance> DoClone() const override {
    return std::make_unique<PushDisturbance>(*this);
  }
  PushParams p_;
};

std::string Mode() {
  const char* mode = std::getenv("ROTORLAB_TEST_PLUGIN_MODE");
  return mode != nullptr ? mode : "";
}

}  // namespace

ROTORLAB_PLUGIN(registrar) {
  const std::string mode = Mode();
  if (mode == "empty") return;
  if (mode == "throw_register") throw std::runtime_error("the test plugin refuses to register");
  ScaledPdParams defaults;
  if (mode == "bad_defaults") defaults.gain_scale = 50.0;
  rotorlab::RegisterController<ScaledPdParams>(
      registrar.controllers(),
      {.name = "test_scaled_pd",
       .description = "the cascaded PD with scaled gains (test plugin)",
       .defaults = defaults,
       .make = mode == "throw_factory"
       ? [](const ScaledPdParams&,
            const rotorlab::ControllerContext&) -> std::unique_ptr<rotorlab::Controller> {
         throw std::runtime_error("no controller today");
       }
       : std::function<std::unique_ptr<rotorlab::Controller>(
             const ScaledPdParams&, const rotorlab::ControllerContext&)>(MakeScaledPd)});
  rotorlab::RegisterTrajectory<LineParams>(
      registrar.trajectories(),
      {.name = "test_line",
       .description = "a straight line at constant speed (test plugin)",
       .make = [](const LineParams& p) -> std::unique_ptr<rotorlab::Trajectory> {
         return std::make_unique<LineTrajectory>(p);
       }});
  rotorlab::RegisterDisturbance<PushParams>(
      registrar.disturbances(), {.name = "test_push",
                                 .description = "a constant world force from start_s (test plugin)",
                                 .make = [](const PushParams& p, const rotorlab::QuadrotorParams&,
                                            int) -> std::unique_ptr<rotorlab::Disturbance> {
                                   return std::make_unique<PushDisturbance>(p);
                                 }});
  if (mode == "clash") {
    rotorlab::RegisterController<ScaledPdParams>(
        registrar.controllers(),
        {.name = "pd", .description = "a second pd", .make = MakeScaledPd});
  }
}
