#include "rotorlab/control/laws/lqr_design.h"

#include <cmath>

namespace rotorlab::laws {

DoubleIntegratorLqr DoubleIntegratorLqrClosedForm(double b, double q, double q_rate, double r) {
  DoubleIntegratorLqr out;
  out.p12 = std::sqrt(q * r) / b;
  out.p22 = std::sqrt(r * (2.0 * out.p12 + q_rate)) / b;
  out.p11 = b * b * out.p12 * out.p22 / r;
  out.k1 = b * out.p12 / r;
  out.k2 = b * out.p22 / r;
  return out;
}

double SlidingSlopeFromLqrWeight(double b, double q) {
  return std::sqrt(std::sqrt(b * b * q / 4.0));
}

double LqrWeightFromSlidingSlope(double b, double lambda) {
  const double l2 = lambda * lambda;
  return 4.0 * l2 * l2 / (b * b);
}

AttitudeStateMatrix AttitudeDesignA() {
  AttitudeStateMatrix A = AttitudeStateMatrix::Zero();
  for (int c = 0; c < 3; ++c) A(2 * c, 2 * c + 1) = 1.0;
  return A;
}

AttitudeInputMatrix AttitudeDesignB(const QuadrotorParams& model) {
  const Vec3 b = AttitudeInputGains(model);
  AttitudeInputMatrix B = AttitudeInputMatrix::Zero();
  for (int c = 0; c < 3; ++c) B(2 * c + 1, c) = b[c];
  return B;
}

AttitudeStateMatrix AttitudeStateWeight(const Vec3& q, const Vec3& q_rate) {
  AttitudeStateMatrix Q = AttitudeStateMatrix::Zero();
  for (int c = 0; c < 3; ++c) {
    Q(2 * c, 2 * c) = q[c];
    Q(2 * c + 1, 2 * c + 1) = q_rate[c];
  }
  return Q;
}

Vec3 AttitudeWeightsForSlopes(const QuadrotorParams& model, const Vec3& lambda) {
  const Vec3 b = AttitudeInputGains(model);
  Vec3 q;
  for (int c = 0; c < 3; ++c) q[c] = LqrWeightFromSlidingSlope(b[c], lambda[c]);
  return q;
}

AttitudeLqrDesign DesignAttitudeLqr(const QuadrotorParams& model, const Vec3& q, const Vec3& q_rate,
                                    const Vec3& r) {
  AttitudeLqrDesign d;
  d.A = AttitudeDesignA();
  d.B = AttitudeDesignB(model);
  d.Q = AttitudeStateWeight(q, q_rate);
  d.R = r.asDiagonal();
  d.solution = SolveContinuousRiccati(d.A, d.B, d.Q, d.R);
  d.K = d.solution.K;
  for (int c = 0; c < 3; ++c) d.slopes[c] = d.K(c, 2 * c) / d.K(c, 2 * c + 1);
  return d;
}

}  // namespace rotorlab::laws
