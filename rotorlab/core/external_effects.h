#pragma once
// Everything the environment does to the vehicle over one physics step, held constant (ZOH) over
// [t_n, t_n+1) (spec §2.5). Disturbance models add into it; the plant and the sensors read it.

#include "rotorlab/core/types.h"

namespace rotorlab {

struct SensorFaults {
  bool gps_outage = false;           // no GPS fix is delivered while true (D6)
  Vec3 accel_bias_B = Vec3::Zero();  // added to the accelerometer's specific force [m/s^2] (D6)
};

struct ExternalEffects {
  Vec3 force_W = Vec3::Zero();   // external force on the centre of mass [N], world frame
  Vec3 torque_B = Vec3::Zero();  // external torque [N*m], body frame
  double added_mass_kg = 0.0;    // payload carried on top of the nominal mass (D3)
  // eta_i in (0, 1]: thrust and drag scale of rotor i (D4)
  Vec4 rotor_effectiveness = Vec4::Ones();
  // Velocity of the air at the vehicle [m/s], world frame: the wind field of the wind
  // disturbances (mean, gust, turbulence). The plant's aerodynamics (aero.enabled) act on the
  // airspeed v - wind_W; without them only the wind disturbance's own linear drag uses it.
  Vec3 wind_W = Vec3::Zero();
  SensorFaults sensor_faults;

  // Back to the defaults, copied from a constant: assigning a fresh temporary made GCC copy it with
  // loads that straddle the temporary's stores, a store-forwarding stall on every physics step.
  void Clear() {
    static const ExternalEffects kDefaults{};
    *this = kDefaults;
  }
};

}  // namespace rotorlab
