#include "rotorlab/fuzzy/input_scaling.h"

#include <cmath>
#include <stdexcept>

#include "rotorlab/fuzzy/fuzzy_sliding_surface.h"

namespace rotorlab::fuzzy {

ScalingGains CalcScalingGains(double lambda, double phi_s, double beta_r) {
  if (!(std::isfinite(lambda) && lambda > 0.0)) {
    throw std::invalid_argument("fuzzy scaling: lambda must be finite and > 0");
  }
  if (!(std::isfinite(phi_s) && phi_s > 0.0)) {
    throw std::invalid_argument("fuzzy scaling: phi_s must be finite and > 0");
  }
  if (!(std::isfinite(beta_r) && beta_r >= 0.0)) {
    throw std::invalid_argument("fuzzy scaling: beta_r must be finite and >= 0");
  }
  const double g_sn = kUniverse * std::sqrt(1.0 + lambda * lambda) / phi_s;
  return {g_sn, (beta_r / lambda) * g_sn};
}

}  // namespace rotorlab::fuzzy
