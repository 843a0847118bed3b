// D5 parametric mismatch (spec §13): the controller's model of the airframe. For every
// ParameterMismatchParams entry, in list order, m, J (all three moments by one factor), K_t and K_d
// are multiplied by (1 + delta). With random_range r > 0 the four deltas are drawn instead, uniform
// on [-r, r), in the order mass, inertia, thrust, drag, from the stream
// DeriveStreamSeed(scenario_seed, "mismatch/<index>"), index = the entry's position in the whole
// disturbance list. max_rotor_thrust_N (and the other limits) are left alone: they are physical
// limits the controller is assumed to know.

#include <fmt/format.h>

#include <string>

#include "rotorlab/core/rng.h"
#include "rotorlab/disturbance/disturbance.h"

namespace rotorlab {

QuadrotorParams ApplyParameterMismatch(const std::vector<DisturbanceConfig>& params,
                                       const QuadrotorParams& nominal,
                                       std::uint64_t scenario_seed) {
  QuadrotorParams model = nominal;
  bool any = false;
  for (size_t index = 0; index < params.size(); ++index) {
    const auto* mismatch = params[index].As<ParameterMismatchParams>();
    if (mismatch == nullptr) continue;
    any = true;
    double mass_rel = mismatch->mass_rel;
    double inertia_rel = mismatch->inertia_rel;
    double thrust_rel = mismatch->thrust_coeff_rel;
    double drag_rel = mismatch->drag_coeff_rel;
    if (mismatch->random_range > 0.0) {
      const double r = mismatch->random_range;
      Rng rng(DeriveStreamSeed(scenario_seed, fmt::format("mismatch/{}", index)));
      mass_rel = rng.Uniform(-r, r);
      inertia_rel = rng.Uniform(-r, r);
      thrust_rel = rng.Uniform(-r, r);
      drag_rel = rng.Uniform(-r, r);
    }
    model.mass_kg *= 1.0 + mass_rel;
    model.inertia_kgm2 *= 1.0 + inertia_rel;
    model.thrust_coeff *= 1.0 + thrust_rel;
    model.drag_coeff *= 1.0 + drag_rel;
  }
  if (any) model.name = nominal.name + "+mismatch";
  return model;
}

}  // namespace rotorlab
