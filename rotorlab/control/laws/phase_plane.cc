#include "rotorlab/control/laws/phase_plane.h"

#include <cmath>

namespace rotorlab::laws {

VectorialDistances CalcVectorialDistances(double e, double e_dot, double lambda) {
  const double inv_norm = 1.0 / std::sqrt(1.0 + lambda * lambda);
  return {(e_dot + lambda * e) * inv_norm, (e - lambda * e_dot) * inv_norm};
}

}  // namespace rotorlab::laws
