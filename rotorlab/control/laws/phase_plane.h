#pragma once
// Vectorial distances of the phase-plane point Q = (e, ė) from the sliding line ė + λe = 0
// (spec §7.2, eqs. 24–25 as corrected by E14, E15):
//   L_sn = (ė + λe)/√(1+λ²) = s/√(1+λ²)   signed distance from Q to the line
//   L_o  = (e − λė)/√(1+λ²)               signed position of the foot of the perpendicular along
//                                          the line, positive on the e > 0 half of the line
//   L_sn² + L_o² = e² + ė² = N²           (a rotation of (e, ė), so eq. 25 holds with signs)
// On the sliding line L_o = e√(1+λ²): its sign is the sign of the remaining error.
// Units: those of e and ė mixed, as in the paper (the normalisation of §7.2 makes them unitless).

namespace rotorlab::laws {

struct VectorialDistances {
  double l_sn = 0.0;  // L_sn
  double l_o = 0.0;   // L_o
};

// λ > 0.
VectorialDistances CalcVectorialDistances(double e, double e_dot, double lambda);

}  // namespace rotorlab::laws
