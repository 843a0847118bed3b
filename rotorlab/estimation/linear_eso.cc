#include "rotorlab/estimation/linear_eso.h"

#include <fmt/format.h>

#include <cmath>

#include "rotorlab/core/rotation.h"
#include "rotorlab/estimation/throw_if_invalid.h"

namespace rotorlab {
namespace {

using Mat5 = Eigen::Matrix<double, 5, 5>;

// e^M for a small fixed-size matrix: scaling and squaring with a Taylor series. After scaling,
// ‖M‖₁ ≤ 1/2, so 18 terms leave a truncation error below 0.5^19/19! ≈ 2e-23 relative.
Mat5 Expm(const Mat5& M) {
  const double norm = M.cwiseAbs().colwise().sum().maxCoeff();
  int squarings = 0;
  if (norm > 0.5) squarings = static_cast<int>(std::ceil(std::log2(norm / 0.5)));
  const Mat5 A = M / std::ldexp(1.0, squarings);
  Mat5 result = Mat5::Identity();
  Mat5 term = Mat5::Identity();
  for (int k = 1; k <= 18; ++k) {
    term = term * A / static_cast<double>(k);
    result += term;
  }
  for (int i = 0; i < squarings; ++i) result = result * result;
  return result;
}

}  // namespace

ValidationIssues LinearEsoParams::Validate() const {
  ValidationIssues out;
  const bool omega_ok = CheckPositive(out, "bandwidth_radps", bandwidth_radps);
  const bool dt_ok = CheckPositive(out, "dt_s", dt_s);
  bool known = false;
  for (const auto& entry : kEsoDiscretisationNames) known = known || entry.second == discretisation;
  if (!known) {
    out.push_back({"discretisation", fmt::format("{}", static_cast<int>(discretisation)),
                   "must be one of euler, zoh"});
  }
  if (omega_ok && dt_ok && discretisation == EsoDiscretisation::kEuler &&
      !(bandwidth_radps * dt_s <= kMaxEulerBandwidthStep)) {
    out.push_back(
        {"bandwidth_radps", FormatNumber(bandwidth_radps),
         fmt::format("forward-Euler ESO needs bandwidth_radps*dt_s <= {} but it is {} "
                     "(lower the bandwidth or use discretisation: zoh)",
                     FormatNumber(kMaxEulerBandwidthStep), FormatNumber(bandwidth_radps * dt_s))});
  }
  return out;
}

Eigen::Vector3d LinearEso::Gains(double w) {
  return {3.0 * w, 3.0 * w * w, w * w * w};
}

Eigen::Matrix3d LinearEso::ErrorMatrix(double w) {
  const Eigen::Vector3d b = Gains(w);
  Eigen::Matrix3d H;
  // clang-format off
  H << -b(0), 1.0, 0.0,
       -b(1), 0.0, 1.0,
       -b(2), 0.0, 0.0;
  // clang-format on
  return H;
}

LinearEso::LinearEso(const LinearEsoParams& params) : params_(params) {
  estimation_internal::ThrowIfInvalid("linear ESO", params_.Validate());
  beta_ = Gains(params_.bandwidth_radps);
  if (params_.discretisation == EsoDiscretisation::kZoh) UpdateZohMatrices(params_.dt_s);
}

void LinearEso::Reset(double y0) {
  z_ = Eigen::Vector3d(y0, 0.0, 0.0);
  d_hat_rate_ = 0.0;
}

void LinearEso::SetState(const Eigen::Vector3d& z) {
  z_ = z;
  d_hat_rate_ = 0.0;
}

void LinearEso::UpdateZohMatrices(double h) {
  // exp([[H, B], [0, 0]] h) = [[Φ, Γ], [0, I]] with B = [L, e2] acting on (y, f + u). H's entries
  // span ω⁰..ω³, so the exponential is taken in the scaled state z̃ = D⁻¹ z, D = diag(1, ω, ω²),
  // where H̃ = D⁻¹ H D = ω [[−3, 1, 0], [−3, 0, 1], [−1, 0, 0]] is balanced; then Φ = D Φ̃ D⁻¹ and
  // Γ = D Γ̃.
  const double w = params_.bandwidth_radps;
  const Eigen::Vector3d D(1.0, w, w * w);
  Mat5 M = Mat5::Zero();
  // clang-format off
  M.topLeftCorner<3, 3>() << -3.0 * w, w,   0.0,
                             -3.0 * w, 0.0, w,
                             -w,       0.0, 0.0;
  // clang-format on
  M.block<3, 1>(0, 3) = beta_.cwiseQuotient(D);
  M(1, 4) = 1.0 / w;
  const Mat5 E = Expm(M * h);
  phi_ = D.asDiagonal() * E.topLeftCorner<3, 3>() * D.cwiseInverse().asDiagonal();
  gamma_ = D.asDiagonal() * E.block<3, 2>(0, 3);
  zoh_h_ = h;
}

void LinearEso::Update(double y, double f, double u_mod, double h) {
  double e_o = y - z_(0);
  if (params_.wrap_angle) e_o = WrapAngle(e_o);
  d_hat_rate_ = beta_(2) * e_o;
  if (params_.discretisation == EsoDiscretisation::kEuler) {
    const Eigen::Vector3d z_dot(z_(1) + beta_(0) * e_o, z_(2) + f + u_mod + beta_(1) * e_o,
                                beta_(2) * e_o);
    z_ += h * z_dot;
    return;
  }
  if (h != zoh_h_) UpdateZohMatrices(h);
  // When wrapping, the measurement is the copy of y on z1's branch of the angle.
  const double y_used = params_.wrap_angle ? z_(0) + e_o : y;
  z_ = phi_ * z_ + gamma_ * Eigen::Vector2d(y_used, f + u_mod);
}

}  // namespace rotorlab
