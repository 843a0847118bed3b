#pragma once
// Helpers shared by the sensor tests: sample moments and a time-varying truth state.

#include <cmath>
#include <vector>

#include "rotorlab/core/state.h"

namespace rotorlab::sensor_test {

inline double Mean(const std::vector<double>& v) {
  double s = 0.0;
  for (const double e : v) s += e;
  return s / static_cast<double>(v.size());
}

// Unbiased sample standard deviation.
inline double StdDev(const std::vector<double>& v) {
  const double m = Mean(v);
  double s = 0.0;
  for (const double e : v) s += (e - m) * (e - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

inline double Correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const double ma = Mean(a), mb = Mean(b);
  double sab = 0.0, saa = 0.0, sbb = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

// A smooth, non-trivial truth state at time t: every reading then has a distinct true value.
inline StateVector MovingState(double t) {
  StateVector x = StateVector::Zero();
  Position(x) = Vec3(2.0 * std::cos(0.25 * t), 2.0 * std::sin(0.25 * t), 1.0 + 0.1 * t);
  Velocity(x) = Vec3(-0.5 * std::sin(0.25 * t), 0.5 * std::cos(0.25 * t), 0.1);
  Euler(x) = Vec3(0.1 * std::sin(t), -0.05 * std::cos(2.0 * t), 0.3 + 0.2 * t);
  BodyRate(x) = Vec3(0.1 * std::cos(t), 0.1 * std::sin(2.0 * t), 0.2);
  RotorSpeed(x) = Vec4::Constant(600.0);
  return x;
}

}  // namespace rotorlab::sensor_test
