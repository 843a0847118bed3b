#include "rotorlab/control/se3_controller.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "rotorlab/core/rotation.h"

namespace rotorlab {
namespace {

// u = a/|a| and its first two time derivatives, from those of a.
struct UnitVector {
  Vec3 u, u_dot, u_ddot;
};
UnitVector Normalise(const Vec3& a, const Vec3& a_dot, const Vec3& a_ddot) {
  const double n = a.norm();
  UnitVector out;
  out.u = a / n;
  const double n_dot = out.u.dot(a_dot);
  out.u_dot = (a_dot - out.u * n_dot) / n;
  const double n_ddot = out.u_dot.dot(a_dot) + out.u.dot(a_ddot);
  out.u_ddot = (a_ddot - out.u * n_ddot - 2.0 * n_dot * out.u_dot) / n;
  return out;
}

// (S − Sᵀ)^∨ / 2: the vee of the skew part.
Vec3 VeeOfSkewPart(const Mat3& S) {
  return 0.5 * Vec3(S(2, 1) - S(1, 2), S(0, 2) - S(2, 0), S(1, 0) - S(0, 1));
}

}  // namespace

DesiredAttitude DesiredAttitudeFromForce(const Vec3& F, const Vec3& F_dot, const Vec3& F_ddot,
                                         double yaw, double yaw_rate, double yaw_acc) {
  const UnitVector b3 = Normalise(F, F_dot, F_ddot);
  const double c = std::cos(yaw), s = std::sin(yaw);
  const Vec3 y_c(-s, c, 0.0);
  const Vec3 y_c_dot = Vec3(-c, -s, 0.0) * yaw_rate;
  const Vec3 y_c_ddot = Vec3(s, -c, 0.0) * (yaw_rate * yaw_rate) + Vec3(-c, -s, 0.0) * yaw_acc;
  const Vec3 n = y_c.cross(b3.u);
  const Vec3 n_dot = y_c_dot.cross(b3.u) + y_c.cross(b3.u_dot);
  const Vec3 n_ddot = y_c_ddot.cross(b3.u) + 2.0 * y_c_dot.cross(b3.u_dot) + y_c.cross(b3.u_ddot);
  const UnitVector b1 = Normalise(n, n_dot, n_ddot);
  const Vec3 b2 = b3.u.cross(b1.u);
  const Vec3 b2_dot = b3.u_dot.cross(b1.u) + b3.u.cross(b1.u_dot);
  const Vec3 b2_ddot =
      b3.u_ddot.cross(b1.u) + 2.0 * b3.u_dot.cross(b1.u_dot) + b3.u.cross(b1.u_ddot);

  DesiredAttitude out;
  out.R_d << b1.u, b2, b3.u;
  Mat3 R_dot, R_ddot;
  R_dot << b1.u_dot, b2_dot, b3.u_dot;
  R_ddot << b1.u_ddot, b2_ddot, b3.u_ddot;
  out.w_d = VeeOfSkewPart(out.R_d.transpose() * R_dot);
  // d/dt(R_dᵀ Ṙ_d) = Ṙ_dᵀ Ṙ_d + R_dᵀ R̈_d, and the first term is symmetric.
  out.w_dot_d = VeeOfSkewPart(out.R_d.transpose() * R_ddot);
  return out;
}

Vec3 AttitudeError(const Mat3& R, const Mat3& R_d) {
  return VeeOfSkewPart(R_d.transpose() * R);
}

GeometricSe3Controller::GeometricSe3Controller(const Se3Params& params,
                                               const ControllerContext& context)
    : params_(params), context_(context) {
  DoReset();
}

void GeometricSe3Controller::DoReset() {
  force_ = Vec3(0.0, 0.0, context_.model.gravity_mps2);
  desired_ = DesiredAttitude{};
  e_R_.setZero();
  e_W_.setZero();
}

std::unique_ptr<Controller> GeometricSe3Controller::DoClone() const {
  return std::make_unique<GeometricSe3Controller>(*this);
}

Command GeometricSe3Controller::DoCompute(const ControlInput& in) {
  const QuadrotorParams& model = context_.model;
  const double g = model.gravity_mps2;
  const StateEstimate& x = in.state;
  const Reference& ref = in.ref;
  const Vec3& kx = params_.position_gain;
  const Vec3& kv = params_.velocity_gain;
  const Vec3 e3 = Vec3::UnitZ();

  const Mat3 R = RotationZYX(x.euler);
  const Vec3 z_B = R.col(2);

  Vec3 F = ref.a_W + g * e3 - in.dhat.translational + kx.cwiseProduct(ref.p_W - x.p_W) +
           kv.cwiseProduct(ref.v_W - x.v_W);
  const double F_z_min = params_.min_vertical_accel_g * g;
  const bool floor_active = F.z() < F_z_min;
  if (floor_active) F.z() = F_z_min;
  const double thrust_per_mass = F.dot(z_B);

  if (params_.desired_rate_feedforward) {
    // The model's prediction of the vehicle's acceleration and jerk under this thrust.
    const double f = std::max(0.0, thrust_per_mass);
    const Vec3 z_B_dot = R * x.w_B.cross(e3);
    const Vec3 a_hat = f * z_B - g * e3 + in.dhat.translational;
    Vec3 F_dot = ref.j_W + kx.cwiseProduct(ref.v_W - x.v_W) + kv.cwiseProduct(ref.a_W - a_hat);
    if (floor_active) F_dot.z() = 0.0;
    const double f_dot = thrust_per_mass > 0.0 ? F_dot.dot(z_B) + F.dot(z_B_dot) : 0.0;
    const Vec3 j_hat = f_dot * z_B + f * z_B_dot;
    Vec3 F_ddot = ref.s_W + kx.cwiseProduct(ref.a_W - a_hat) + kv.cwiseProduct(ref.j_W - j_hat);
    if (floor_active) F_ddot.z() = 0.0;
    desired_ = DesiredAttitudeFromForce(F, F_dot, F_ddot, ref.yaw, ref.yaw_rate, ref.yaw_acc);
  } else {
    desired_ = DesiredAttitudeFromForce(F, Vec3::Zero(), Vec3::Zero(), ref.yaw, 0.0, 0.0);
  }
  force_ = F;

  const Mat3 Rt_Rd = R.transpose() * desired_.R_d;
  const Vec3 w_d_B = Rt_Rd * desired_.w_d;
  e_R_ = AttitudeError(R, desired_.R_d);
  e_W_ = x.w_B - w_d_B;
  const Vec3& J = model.inertia_kgm2;
  const Vec3 alpha = -params_.attitude_gain.cwiseProduct(e_R_) -
                     params_.rate_gain.cwiseProduct(e_W_) - in.dhat.rotational;

  Command cmd;
  cmd.thrust_N = std::max(0.0, model.mass_kg * thrust_per_mass);
  cmd.tau_B = J.cwiseProduct(alpha) + x.w_B.cross(J.cwiseProduct(x.w_B)) -
              J.cwiseProduct(x.w_B.cross(w_d_B) - Rt_Rd * desired_.w_dot_d);
  return cmd;
}

}  // namespace rotorlab
