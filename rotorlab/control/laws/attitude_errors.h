#pragma once
// The inner loop shared by the cascades that follow the paper's §5–§7 structure (the sliding-mode
// family and the super-twisting baseline), and the attitude channels' known model that the
// simulator's attitude observer uses too.
//
// Channel model (spec §2.4, §7.1): ÿ = f_c(η̇) + b u + d per Euler channel, with
//   b   = (l/J_φ, l/J_θ, 1/J_ψ)                                   (input gains)
//   f_c = (a1 θ̇ψ̇, a2 φ̇ψ̇, a3 φ̇θ̇),  a1 = (J_θ − J_ψ)/J_φ, a2 = (J_ψ − J_φ)/J_θ, a3 = (J_φ − J_θ)/J_ψ
// (the Euler-rate coupling), and the body torques τ_B = (l u_φ, l u_θ, u_ψ) of the channel inputs.
// Inner-loop references and errors: the filtered roll/pitch commands (§6) and the trajectory's yaw
// as r, Euler rates from body rates (η̇ = W(η) ω), and e = r − y with the yaw error wrapped to
// (−π, π].
// Nothing here allocates, reads a clock or draws a random number; AttitudeInnerLoop's only state is
// its two command filters (and their last outputs).

#include "rotorlab/control/laws/command_filter.h"
#include "rotorlab/core/types.h"
#include "rotorlab/dynamics/quadrotor_params.h"

namespace rotorlab::laws {

// (a1, a2, a3) from the principal inertias J = (J_φ, J_θ, J_ψ) [kg m²].
inline Vec3 CalcEulerCouplingCoefficients(const Vec3& J) {
  return Vec3((J.y() - J.z()) / J.x(), (J.z() - J.x()) / J.y(), (J.x() - J.y()) / J.z());
}

// f_c = (a1 θ̇ψ̇, a2 φ̇ψ̇, a3 φ̇θ̇) [rad/s²] for coupling = (a1, a2, a3), η̇ [rad/s].
inline Vec3 CalcEulerCoupling(const Vec3& coupling, const Vec3& eta_dot) {
  return Vec3(coupling.x() * eta_dot.y() * eta_dot.z(), coupling.y() * eta_dot.x() * eta_dot.z(),
              coupling.z() * eta_dot.x() * eta_dot.y());
}

// (l/J_φ, l/J_θ, 1/J_ψ): the input gains b_c of the attitude channels (spec §2.1).
Vec3 AttitudeInputGains(const QuadrotorParams& model);

// The known part of the three attitude channels for an airframe model.
struct AttitudeChannelModel {
  Vec3 b = Vec3::Ones();         // input gains (l/J_φ, l/J_θ, 1/J_ψ)
  Vec3 coupling = Vec3::Zero();  // (a1, a2, a3)
  double arm_length_m = 1.0;     // l

  // τ_B = (l u_φ, l u_θ, u_ψ) [N m] for the channel inputs u (U2, U3, U4).
  Vec3 BodyTorque(const Vec3& u) const {
    return Vec3(arm_length_m * u.x(), arm_length_m * u.y(), u.z());
  }
};
// b = AttitudeInputGains(model), a from model.inertia_kgm2, l = model.arm_length_m.
AttitudeChannelModel CalcAttitudeChannelModel(const QuadrotorParams& model);

struct AttitudeChannelErrors {
  Vec3 e = Vec3::Zero();       // (phi, theta, psi) reference - measured [rad]
  Vec3 e_dot = Vec3::Zero();   // [rad/s]
  Vec3 r_ddot = Vec3::Zero();  // reference accelerations [rad/s^2]
  Vec3 f = Vec3::Zero();       // known coupling f_c [rad/s^2]
};

// cos and sin of the measured roll, cos and tan of the measured pitch: what W(eta) needs, shared
// with the tilt-compensated thrust of the same tick (trigonometry is most of an inner tick's cost).
// (Field order as in core/rotation.h's EulerTrig, for the same reason.)
struct AttitudeTrig {
  double cf, ct;  // cos of phi, theta
  double sf, tt;  // sin of phi, tan of theta
};
AttitudeTrig CalcAttitudeTrig(const Vec3& euler);

// coupling = (a1, a2, a3) as above.
AttitudeChannelErrors CalcAttitudeChannelErrors(const Vec3& euler, const Vec3& w_B,
                                                const FilteredCommand& roll,
                                                const FilteredCommand& pitch, const Reference& ref,
                                                const Vec3& coupling);
// The same with trig = CalcAttitudeTrig(euler).
AttitudeChannelErrors CalcAttitudeChannelErrors(const Vec3& euler, const AttitudeTrig& trig,
                                                const Vec3& w_B, const FilteredCommand& roll,
                                                const FilteredCommand& pitch, const Reference& ref,
                                                const Vec3& coupling);

// The cascades' inner-loop prelude on one inner tick: φ_d and θ_d of the outer loop through the
// two §6 command filters, then the channel errors of the model's attitude channels. The caller
// owns the channel laws (sliding-mode, super-twisting) and the thrust.
class AttitudeInnerLoop {
 public:
  AttitudeInnerLoop(double filter_omega_radps, double filter_zeta,
                    const AttitudeChannelModel& model)
      : model_(model),
        roll_filter_(filter_omega_radps, filter_zeta),
        pitch_filter_(filter_omega_radps, filter_zeta) {}

  // Back to the state after construction (filters at (0, 0), last commands zero).
  void Reset();

  // Filters the setpoint over one inner period h, then the errors of the measured attitude η̂
  // (trig = CalcAttitudeTrig(η̂)) and body rates ω̃ against the filtered commands and ref's yaw.
  // Inline: a call layer of its own cost the cascades 3 % of an update (28 instructions).
  AttitudeChannelErrors Step(double phi_d, double theta_d, const Vec3& euler,
                             const AttitudeTrig& trig, const Vec3& w_B, const Reference& ref,
                             double h) {
    roll_cmd_ = roll_filter_.Step(phi_d, h);
    pitch_cmd_ = pitch_filter_.Step(theta_d, h);
    return CalcAttitudeChannelErrors(euler, trig, w_B, roll_cmd_, pitch_cmd_, ref, model_.coupling);
  }

  const AttitudeChannelModel& model() const { return model_; }
  // The filtered roll and pitch references of the last Step().
  const FilteredCommand& roll_command() const { return roll_cmd_; }
  const FilteredCommand& pitch_command() const { return pitch_cmd_; }

 private:
  AttitudeChannelModel model_;
  CommandFilter roll_filter_, pitch_filter_;
  FilteredCommand roll_cmd_, pitch_cmd_;
};

}  // namespace rotorlab::laws
