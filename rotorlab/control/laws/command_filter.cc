#include "rotorlab/control/laws/command_filter.h"

namespace rotorlab::laws {

FilteredCommand CommandFilter::Step(double x_d, double dt) {
  const FilteredCommand out{x_, x_dot_,
                            omega_ * omega_ * (x_d - x_) - 2.0 * zeta_ * omega_ * x_dot_};
  x_ += dt * out.x_dot;
  x_dot_ += dt * out.x_ddot;
  return out;
}

}  // namespace rotorlab::laws
