#pragma once
// D2 wind (spec §13): a linear drag on the air-relative velocity,
//   F_w,W = C_w (v_w(t) - v),   C_w = diag(drag_coeff_Nspm),   v = the vehicle's velocity at t_n,
//   v_w(t) = H(t - start_s) (v_mean + R_wind v_turb(t)) + v_gust(t),
//   v_gust(t) = (A/2)(1 - cos(2 pi (t - t_g)/T_g)) g_hat  for t in [t_g, t_g + T_g), else 0,
// with g_hat = gust_direction / |gust_direction|. The gust has its own window, independent of
// start_s; the drag force is applied on every step where the mean wind is on (t >= start_s) or the
// gust is active, and is zero otherwise (without the plant's aerodynamics the plant has no drag of
// its own, so a run without wind stays the no-disturbance run). The wind v_w is also added to
// ExternalEffects::wind_W, the air the plant's aerodynamics see (scenario `aero`, issue 19): there
// the linear drag is one simple way of letting the wind act, and drag_coeff = 0 leaves it to the
// aerodynamics alone. All values are evaluated at t_n and held over the step (spec §2.5).
//
// Optional Dryden turbulence (dryden_turbulence.h), from start_s: components (u, v, w) in the
// mean-wind frame, u along the horizontal direction of v_mean (x_W if that is below 1e-6 m/s),
// v = z_W x u (horizontal, to the left), w = z_W (up). Airspeed V = max(|v_mean - v|, 1 m/s): the
// mean relative wind, floored so that hover in still air keeps a finite correlation time T = L/V
// (Dryden's frozen-turbulence assumption is poor at low airspeed; the floor is a modelling choice,
// not part of MIL-F-8785C). Altitude = p_W,z. The driving noise comes from the stream
// DeriveStreamSeed(scenario_seed, "disturbance/<index>/wind"); it draws the same number of
// Gaussians every step, so the noise sequence never depends on the state (the filters' time
// constants do, through V and the altitude).

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "rotorlab/core/rng.h"
#include "rotorlab/core/types.h"
#include "rotorlab/disturbance/disturbance.h"
#include "rotorlab/disturbance/dryden_turbulence.h"

namespace rotorlab {

class WindDisturbance final : public Disturbance {
 public:
  WindDisturbance(const WindParams& params, int index);

  const WindParams& params() const { return params_; }
  // The wind velocity v_w [m/s, world] used on the last Apply, turbulence included (for logging).
  const Vec3& last_wind_W() const { return last_wind_W_; }
  // Columns: the turbulence frame's u, v, w axes in world coordinates.
  const Mat3& turbulence_frame_W() const { return turbulence_frame_W_; }

 private:
  void DoApply(double t, double dt, const StateVector& x, ExternalEffects& effects) override;
  void DoReset(std::uint64_t scenario_seed) override;
  std::string_view DoName() const override { return "wind"; }
  std::unique_ptr<Disturbance> DoClone() const override;

  WindParams params_;
  Vec3 gust_direction_W_ = Vec3::Zero();
  Mat3 turbulence_frame_W_ = Mat3::Identity();
  std::string stream_name_;
  Rng rng_;
  DrydenTurbulence dryden_;
  Vec3 last_wind_W_ = Vec3::Zero();
};

}  // namespace rotorlab
