#include "rotorlab/trajectory/diamond_trajectory.h"

#include <cmath>

#include "rotorlab/trajectory/require_valid.h"

namespace rotorlab {
namespace {

// Unit directions of V0..V3; exact zeros keep the vertices exact.
constexpr double kVertexXY[4][2] = {{1.0, 0.0}, {0.0, 1.0}, {-1.0, 0.0}, {0.0, -1.0}};

}  // namespace

SmoothStep SepticSmoothStep(double tau) {
  const double t = tau;
  const double t2 = t * t;
  const double t3 = t2 * t;
  const double t4 = t3 * t;
  // Horner form of each polynomial of spec §4.3.
  SmoothStep out;
  out.s = t4 * (35.0 + t * (-84.0 + t * (70.0 - 20.0 * t)));
  out.ds = t3 * (140.0 + t * (-420.0 + t * (420.0 - 140.0 * t)));
  out.d2s = t2 * (420.0 + t * (-1680.0 + t * (2100.0 - 840.0 * t)));
  out.d3s = t * (840.0 + t * (-5040.0 + t * (8400.0 - 4200.0 * t)));
  out.d4s = 840.0 + t * (-10080.0 + t * (25200.0 - 16800.0 * t));
  return out;
}

DiamondTrajectory::DiamondTrajectory(const DiamondParams& params) : params_(params) {
  RequireValid("diamond", params_.Validate());
  inv_te_[0] = 1.0;
  for (int n = 1; n < 5; ++n) inv_te_[n] = inv_te_[n - 1] / params_.edge_time_s;
}

Vec3 DiamondTrajectory::vertex(int k) const {
  const int i = ((k % 4) + 4) % 4;
  return Vec3(params_.half_diagonal_m * kVertexXY[i][0], params_.half_diagonal_m * kVertexXY[i][1],
              params_.height_m);
}

Reference DiamondTrajectory::DoSample(double t) const {
  const double u = t / params_.edge_time_s;
  const double edge = std::floor(u);
  const double tau = u - edge;
  // fmod on the double keeps the edge index right for any t, negative or beyond the int range.
  double k = std::fmod(edge, 4.0);
  if (k < 0.0) k += 4.0;
  const int i = static_cast<int>(k);
  const Vec3 from = vertex(i);
  const Vec3 delta = vertex(i + 1) - from;
  const SmoothStep s = SepticSmoothStep(tau);
  Reference ref;
  ref.p_W = from + delta * s.s;
  ref.v_W = delta * (s.ds * inv_te_[1]);
  ref.a_W = delta * (s.d2s * inv_te_[2]);
  ref.j_W = delta * (s.d3s * inv_te_[3]);
  ref.s_W = delta * (s.d4s * inv_te_[4]);
  return ref;
}

std::unique_ptr<Trajectory> DiamondTrajectory::DoClone() const {
  return std::make_unique<DiamondTrajectory>(*this);
}

}  // namespace rotorlab
