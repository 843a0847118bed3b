#pragma once
// A cascaded PD controller written outside rotorlab: the position loop turns the position and
// velocity errors into a desired acceleration, the small-angle inverse of the thrust direction into
// a desired roll and pitch and a collective thrust; the attitude loop turns the angle and rate
// errors into body torques. Every rotorlab controller returns the same Command (U1 and the body
// torques), which rotorlab's mixer turns into rotor speeds.

#include <rotorlab/rotorlab.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string_view>

namespace custom {

struct CustomPdParams {
  double position_kp = 2.56;   // 1/s^2
  double position_kd = 3.2;    // 1/s
  double attitude_kp = 196.0;  // 1/s^2
  double attitude_kd = 25.2;   // 1/s
  double max_tilt_rad = 0.5;

  // One declaration per field: key, unit, range, meaning. rotorlab reads scenario files, --set,
  // `describe` and its checks from it.
  static void Declare(rotorlab::ParamDeclaration<CustomPdParams>& d) {
    using P = CustomPdParams;
    d.Field("position_kp", &P::position_kp).Unit("1/s²").Positive().Doc("position stiffness");
    d.Field("position_kd", &P::position_kd).Unit("1/s").Positive().Doc("position damping");
    d.Field("attitude_kp", &P::attitude_kp).Unit("1/s²").Positive().Doc("attitude stiffness");
    d.Field("attitude_kd", &P::attitude_kd).Unit("1/s").Positive().Doc("attitude damping");
    d.Field("max_tilt_rad", &P::max_tilt_rad)
        .Unit("rad")
        .Range({0.0, 1.2, true, false})
        .Doc("cap on the commanded roll and pitch");
  }
};

// The law on its own, so that a program can call it without the Controller wrapper.
inline rotorlab::Command CustomPdLaw(const CustomPdParams& k, const rotorlab::QuadrotorParams& m,
                                     const rotorlab::ControlInput& in) {
  const rotorlab::Vec3 e_p = in.ref.p_W - in.state.p_W;
  const rotorlab::Vec3 e_v = in.ref.v_W - in.state.v_W;
  const rotorlab::Vec3 a = in.ref.a_W + k.position_kp * e_p + k.position_kd * e_v;
  const double g = m.gravity_mps2;
  const double phi = in.state.euler.x(), theta = in.state.euler.y(), psi = in.state.euler.z();
  // Small angles, z up, ZYX Euler: a_x = g (θ cos ψ + φ sin ψ), a_y = g (θ sin ψ − φ cos ψ).
  const double theta_d = std::clamp((a.x() * std::cos(psi) + a.y() * std::sin(psi)) / g,
                                    -k.max_tilt_rad, k.max_tilt_rad);
  const double phi_d = std::clamp((a.x() * std::sin(psi) - a.y() * std::cos(psi)) / g,
                                  -k.max_tilt_rad, k.max_tilt_rad);
  const double tilt = std::max(std::cos(phi) * std::cos(theta), 0.5);
  rotorlab::Command u;
  u.thrust_N = m.mass_kg * std::max(a.z() + g, 0.0) / tilt;
  double e_psi = in.ref.yaw - psi;
  e_psi = std::atan2(std::sin(e_psi), std::cos(e_psi));
  const rotorlab::Vec3 e_eta(phi_d - phi, theta_d - theta, e_psi);
  u.tau_B = m.inertia_kgm2.cwiseProduct(k.attitude_kp * e_eta - k.attitude_kd * in.state.w_B);
  return u;
}

class CustomPdController : public rotorlab::Controller {
 public:
  CustomPdController(const CustomPdParams& params, const rotorlab::ControllerContext& context)
      : params_(params), model_(context.model) {}

 private:
  rotorlab::Command DoCompute(const rotorlab::ControlInput& in) override {
    return CustomPdLaw(params_, model_, in);
  }
  void DoReset() override {}
  std::unique_ptr<rotorlab::Controller> DoClone() const override {
    return std::make_unique<CustomPdController>(*this);
  }
  std::string_view DoName() const override { return "custom_pd"; }

  CustomPdParams params_;
  rotorlab::QuadrotorParams model_;
};

}  // namespace custom
