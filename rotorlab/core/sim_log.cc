#include "rotorlab/core/sim_log.h"

#include <algorithm>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace rotorlab {

const std::array<LogColumnInfo, kLogColumnCount>& LogColumnTable() {
  static const std::array<LogColumnInfo, kLogColumnCount> kTable = {{
      {"t", "s", "simulation time"},
      {"x", "m", "true position, world x"},
      {"y", "m", "true position, world y"},
      {"z", "m", "true position, world z (up)"},
      {"vx", "m/s", "true velocity, world x"},
      {"vy", "m/s", "true velocity, world y"},
      {"vz", "m/s", "true velocity, world z"},
      {"phi", "rad", "roll (ZYX Euler)"},
      {"theta", "rad", "pitch (ZYX Euler)"},
      {"psi", "rad", "yaw (ZYX Euler), wrapped to (-pi, pi]"},
      {"p", "rad/s", "body rate about x_B"},
      {"q", "rad/s", "body rate about y_B"},
      {"r", "rad/s", "body rate about z_B"},
      {"x_ref", "m", "reference position, world x"},
      {"y_ref", "m", "reference position, world y"},
      {"z_ref", "m", "reference position, world z"},
      {"vx_ref", "m/s", "reference velocity, world x"},
      {"vy_ref", "m/s", "reference velocity, world y"},
      {"vz_ref", "m/s", "reference velocity, world z"},
      {"ax_ref", "m/s^2", "reference acceleration, world x"},
      {"ay_ref", "m/s^2", "reference acceleration, world y"},
      {"az_ref", "m/s^2", "reference acceleration, world z"},
      {"psi_ref", "rad", "reference yaw"},
      {"U1", "N", "collective thrust achieved by the mixer (after saturation)"},
      {"U2", "N", "roll input tau_x / l achieved (F4 - F2 in the + layout)"},
      {"U3", "N", "pitch input tau_y / l achieved (F3 - F1 in the + layout)"},
      {"U4", "N*m", "yaw torque achieved"},
      {"Omega1", "rad/s", "actual speed of rotor 1 (+x_B, CCW in the + layout)"},
      {"Omega2", "rad/s", "actual speed of rotor 2 (-y_B, CW in the + layout)"},
      {"Omega3", "rad/s", "actual speed of rotor 3 (-x_B, CCW in the + layout)"},
      {"Omega4", "rad/s", "actual speed of rotor 4 (+y_B, CW in the + layout)"},
      {"d_x", "m/s^2", "true lumped disturbance, x channel"},
      {"d_y", "m/s^2", "true lumped disturbance, y channel"},
      {"d_z", "m/s^2", "true lumped disturbance, z channel"},
      {"d_phi", "rad/s^2", "true lumped disturbance, roll channel"},
      {"d_theta", "rad/s^2", "true lumped disturbance, pitch channel"},
      {"d_psi", "rad/s^2", "true lumped disturbance, yaw channel"},
      {"dhat_x", "m/s^2", "observer estimate of d_x (0 without an observer)"},
      {"dhat_y", "m/s^2", "observer estimate of d_y"},
      {"dhat_z", "m/s^2", "observer estimate of d_z"},
      {"dhat_phi", "rad/s^2", "observer estimate of d_phi"},
      {"dhat_theta", "rad/s^2", "observer estimate of d_theta"},
      {"dhat_psi", "rad/s^2", "observer estimate of d_psi"},
      {"x_hat", "m", "position estimator output, world x (nan before the first GPS fix)"},
      {"y_hat", "m", "position estimator output, world y"},
      {"z_hat", "m", "position estimator output, world z"},
      {"vx_hat", "m/s", "position estimator velocity, world x"},
      {"vy_hat", "m/s", "position estimator velocity, world y"},
      {"vz_hat", "m/s", "position estimator velocity, world z"},
      {"gps_x", "m", "last delivered GPS fix, world x (nan before the first fix)"},
      {"gps_y", "m", "last delivered GPS fix, world y"},
      {"gps_z", "m", "last delivered GPS fix, world z"},
      {"saturated", "1", "1 when the mixer clipped a rotor on the last inner tick, else 0"},
      {"aero_fx", "N", "aerodynamic force (drag, rotor drag, translational lift), body x"},
      {"aero_fy", "N", "aerodynamic force, body y"},
      {"aero_fz", "N", "aerodynamic force, body z"},
      {"aero_mx", "N*m", "aerodynamic moment about the centre of mass, body x"},
      {"aero_my", "N*m", "aerodynamic moment, body y"},
      {"aero_mz", "N*m", "aerodynamic moment, body z"},
      {"ground_effect", "1", "mean ground-effect thrust factor of the four rotors (1 = none)"},
      {"battery_voltage", "V", "battery terminal voltage (nan without a battery)"},
      {"battery_soc", "1", "battery state of charge in [0, 1] (nan without a battery)"},
  }};
  return kTable;
}

void SimLog::Reserve(std::size_t capacity_rows) {
  capacity_ = capacity_rows;
  stride_ = (capacity_rows + kBlockRows - 1) / kBlockRows * kBlockRows;
  // Reuses the storage as it is when the size is unchanged (an experiment worker's next run):
  // faulting in fresh pages, or even refilling them (50 MB for a 100-s run at 1 kHz), costs more
  // than the scoring of the run. Rows past rows() are never read, and the simulator sets every
  // column of every row it begins.
  const std::size_t size = stride_ * kLogColumnCount;
  if (data_.size() != size) data_.assign(size, 0.0);
  rows_ = 0;
  current_ = 0;
}

std::size_t SimLog::AppendRows(std::span<const LogRowValues> rows) {
  const std::size_t n = std::min(rows.size(), capacity_ - rows_);
  if (n == 0) return 0;
#if defined(__SSE2__)
  if (n == kBlockRows && rows_ % kBlockRows == 0) {
    // One whole line per column: stream it out instead of reading it into the cache first. (No
    // fence per block: waiting for the lines to drain cost more than the streaming saved.)
    static_assert(kBlockRows == 8);
    for (std::size_t c = 0; c < kLogColumnCount; ++c) {
      double* line = data_.data() + c * stride_ + rows_;
      for (std::size_t r = 0; r < kBlockRows; r += 2) {
        _mm_stream_pd(line + r, _mm_set_pd(rows[r + 1].values[c], rows[r].values[c]));
      }
    }
    rows_ += n;
    current_ = rows_ - 1;
    return n;
  }
#endif
  for (std::size_t c = 0; c < kLogColumnCount; ++c) {
    double* out = data_.data() + c * stride_ + rows_;
    for (std::size_t r = 0; r < n; ++r) out[r] = rows[r].values[c];
  }
  rows_ += n;
  current_ = rows_ - 1;
  return n;
}

void SimLog::FenceStreamedRows() const {
#if defined(__SSE2__)
  _mm_sfence();
#endif
}

}  // namespace rotorlab
