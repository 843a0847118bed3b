#include "rotorlab/disturbance/wind_disturbance.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "rotorlab/disturbance/event_time.h"

namespace rotorlab {
namespace {

constexpr double kMinAirspeed_mps = 1.0;
constexpr double kMinMeanWindForFrame_mps = 1e-6;

Mat3 TurbulenceFrame(const Vec3& mean_wind_W) {
  const Vec3 horizontal(mean_wind_W.x(), mean_wind_W.y(), 0.0);
  const double speed = horizontal.norm();
  const Vec3 u = speed > kMinMeanWindForFrame_mps ? Vec3(horizontal / speed) : Vec3::UnitX();
  const Vec3 w = Vec3::UnitZ();
  Mat3 frame;
  frame.col(0) = u;
  frame.col(1) = w.cross(u);
  frame.col(2) = w;
  return frame;
}

}  // namespace

WindDisturbance::WindDisturbance(const WindParams& params, int index)
    : params_(params),
      turbulence_frame_W_(TurbulenceFrame(params.mean_wind_mps)),
      stream_name_(fmt::format("disturbance/{}/wind", index)),
      dryden_(params.turbulence_w20_mps) {
  const double norm = params.gust_direction.norm();
  if (norm > 0.0) gust_direction_W_ = params.gust_direction / norm;
}

void WindDisturbance::DoReset(std::uint64_t scenario_seed) {
  rng_.Seed(DeriveStreamSeed(scenario_seed, stream_name_));
  dryden_.Reset();
  last_wind_W_.setZero();
}

void WindDisturbance::DoApply(double t, double dt, const StateVector& x, ExternalEffects& effects) {
  const bool mean_on = AtOrAfter(t, params_.start_s);
  const bool gust_on =
      InWindow(t, params_.gust_start_s, params_.gust_start_s + params_.gust_duration_s);
  last_wind_W_.setZero();
  if (!mean_on && !gust_on) return;

  const Vec3 v_W = Velocity(x);
  Vec3 wind_W = Vec3::Zero();
  if (mean_on) {
    wind_W = params_.mean_wind_mps;
    if (params_.turbulence == TurbulenceModel::kDryden) {
      const double airspeed = std::max((params_.mean_wind_mps - v_W).norm(), kMinAirspeed_mps);
      const double altitude_m = Position(x).z();
      wind_W += turbulence_frame_W_ * dryden_.Step(dt, airspeed, altitude_m, rng_);
    }
  }
  if (gust_on) {
    const double phase = 2.0 * kPi * (t - params_.gust_start_s) / params_.gust_duration_s;
    wind_W += 0.5 * params_.gust_amplitude_mps * (1.0 - std::cos(phase)) * gust_direction_W_;
  }
  last_wind_W_ = wind_W;
  effects.wind_W += wind_W;
  effects.force_W += params_.drag_coeff_Nspm.cwiseProduct(wind_W - v_W);
}

std::unique_ptr<Disturbance> WindDisturbance::DoClone() const {
  return std::make_unique<WindDisturbance>(*this);
}

}  // namespace rotorlab
