#include "rotorlab/disturbance/dryden_turbulence.h"

#include <algorithm>
#include <cmath>

namespace rotorlab {
namespace {

constexpr double kFeetToMetres = 0.3048;
constexpr double kMinAltitudeFt = 10.0;
constexpr double kMaxAltitudeFt = 1000.0;
const double kSqrt2 = std::sqrt(2.0);
const double kSqrt3 = std::sqrt(3.0);

// 1 - exp(-y) sum_{k=0}^{n} y^k / k!, the probability that a Poisson(y) count exceeds n. For small
// y the difference cancels, so it is summed as the (all-positive) tail exp(-y) sum_{k>n} y^k / k!.
double PoissonTail(int n, double y) {
  if (y > 1.0) {
    double term = 1.0;
    double sum = 1.0;
    for (int k = 1; k <= n; ++k) {
      term *= y / k;
      sum += term;
    }
    return 1.0 - std::exp(-y) * sum;
  }
  double term = 1.0;
  for (int k = 1; k <= n; ++k) term *= y / k;
  double sum = 0.0;
  for (int k = n + 1; k <= n + 25; ++k) {  // y <= 1: 25 terms reach 1e-25 of the first
    term *= y / k;
    sum += term;
  }
  return std::exp(-y) * sum;
}

// One exact step of the normalised second-order Dryden filter (see the header). With p = 1/T and
// the cascade x1' = -p x1 + eta, x2' = -p x2 + x1 scaled to unit stationary variance
// (xi1 = x1 / sqrt(pi T / 2), xi2 = x2 / sqrt(pi T^3 / 4)), a = dt / T:
//   xi1 <- e^-a xi1 + w1,   xi2 <- e^-a (sqrt(2) a xi1 + xi2) + w2,
//   Cov(w) = [[P0(2a), P1(2a) / sqrt 2], [P1(2a) / sqrt 2, P2(2a)]],  Pn = PoissonTail(n, .),
// and the stationary covariance is [[1, 1/sqrt 2], [1/sqrt 2, 1]].
void StepSecondOrder(double a, Eigen::Vector2d& xi, Rng& rng) {
  const double decay = std::exp(-a);
  const double q11 = PoissonTail(0, 2.0 * a);
  const double q12 = PoissonTail(1, 2.0 * a) / kSqrt2;
  const double q22 = PoissonTail(2, 2.0 * a);
  const double l11 = std::sqrt(q11);
  const double l21 = l11 > 0.0 ? q12 / l11 : 0.0;
  const double l22 = std::sqrt(std::max(q22 - l21 * l21, 0.0));
  const double n1 = rng.Gaussian();
  const double n2 = rng.Gaussian();
  const double xi1 = decay * xi[0] + l11 * n1;
  const double xi2 = decay * (kSqrt2 * a * xi[0] + xi[1]) + l21 * n1 + l22 * n2;
  xi = Eigen::Vector2d(xi1, xi2);
}

// Output of the normalised second-order filter per unit sigma:
// sigma sqrt(T/pi) (1 + sqrt(3) T s) / (1 + T s)^2 applied to eta becomes this combination.
double SecondOrderOutput(const Eigen::Vector2d& xi) {
  return std::sqrt(1.5) * xi[0] + 0.5 * (1.0 - kSqrt3) * xi[1];
}

}  // namespace

DrydenTurbulence::Scales DrydenTurbulence::LowAltitudeScales(double w20_mps, double altitude_m) {
  const double h_ft = std::clamp(altitude_m / kFeetToMetres, kMinAltitudeFt, kMaxAltitudeFt);
  const double base = 0.177 + 0.000823 * h_ft;
  Scales s;
  const double sigma_w = 0.1 * w20_mps;
  const double sigma_uv = sigma_w / std::pow(base, 0.4);
  const double length_uv_m = h_ft / std::pow(base, 1.2) * kFeetToMetres;
  s.sigma_mps = Vec3(sigma_uv, sigma_uv, sigma_w);
  s.length_m = Vec3(length_uv_m, length_uv_m, h_ft * kFeetToMetres);
  return s;
}

Vec3 DrydenTurbulence::Step(double dt, double airspeed_mps, double altitude_m, Rng& rng) {
  if (!started_) {
    // Stationary initial state: xi_u ~ N(0, 1); (xi1, xi2) ~ N(0, [[1, r], [r, 1]]), r = 1/sqrt 2.
    xi_u_ = rng.Gaussian();
    for (Eigen::Vector2d* xi : {&xi_v_, &xi_w_}) {
      const double n1 = rng.Gaussian();
      const double n2 = rng.Gaussian();
      *xi = Eigen::Vector2d(n1, (n1 + n2) / kSqrt2);
    }
    started_ = true;
  }
  const Scales s = LowAltitudeScales(w20_mps_, altitude_m);
  const Vec3 out(s.sigma_mps[0] * xi_u_, s.sigma_mps[1] * SecondOrderOutput(xi_v_),
                 s.sigma_mps[2] * SecondOrderOutput(xi_w_));

  const Vec3 a = dt * airspeed_mps * s.length_m.cwiseInverse();  // dt / T per component
  xi_u_ = std::exp(-a[0]) * xi_u_ + std::sqrt(PoissonTail(0, 2.0 * a[0])) * rng.Gaussian();
  StepSecondOrder(a[1], xi_v_, rng);
  StepSecondOrder(a[2], xi_w_, rng);
  return out;
}

}  // namespace rotorlab
