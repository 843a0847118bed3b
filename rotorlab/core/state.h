#pragma once
// The truth-model state (spec §2.3): X = (p_W, v_W, euler, w_B, Omega), 16 numbers laid out in one
// fixed-size vector so that the integrator works on contiguous memory with no allocation.

#include "rotorlab/core/types.h"

namespace rotorlab {

inline constexpr int kStateSize = 16;
using StateVector = Eigen::Matrix<double, kStateSize, 1>;

namespace state_index {
inline constexpr int kPosition = 0;     // p_W [m]
inline constexpr int kVelocity = 3;     // v_W [m/s]
inline constexpr int kEuler = 6;        // (phi, theta, psi) ZYX [rad]
inline constexpr int kBodyRate = 9;     // w_B = (p, q, r) [rad/s]
inline constexpr int kRotorSpeed = 12;  // Omega_1..4 [rad/s, Table 3 units]
}  // namespace state_index

inline auto Position(StateVector& x) { return x.segment<3>(state_index::kPosition); }
inline auto Position(const StateVector& x) { return x.segment<3>(state_index::kPosition); }
inline auto Velocity(StateVector& x) { return x.segment<3>(state_index::kVelocity); }
inline auto Velocity(const StateVector& x) { return x.segment<3>(state_index::kVelocity); }
inline auto Euler(StateVector& x) { return x.segment<3>(state_index::kEuler); }
inline auto Euler(const StateVector& x) { return x.segment<3>(state_index::kEuler); }
inline auto BodyRate(StateVector& x) { return x.segment<3>(state_index::kBodyRate); }
inline auto BodyRate(const StateVector& x) { return x.segment<3>(state_index::kBodyRate); }
inline auto RotorSpeed(StateVector& x) { return x.segment<4>(state_index::kRotorSpeed); }
inline auto RotorSpeed(const StateVector& x) { return x.segment<4>(state_index::kRotorSpeed); }

}  // namespace rotorlab
