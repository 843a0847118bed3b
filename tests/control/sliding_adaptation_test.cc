// Observer-based adaptation of the sliding-mode gains (spec §11.3): the guards, the k clip, the λ
// target and rate limit, the loop rates of the outer and inner channels, Reset/Clone, validation.
// The controller is driven directly: hover reference, state at the reference (‖e_p‖ = 0).

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>

#include "rotorlab/control/laws/sliding_law.h"
#include "rotorlab/control/sliding_mode_controller.h"
#include "rotorlab/dynamics/quadrotor_params.h"

namespace rotorlab {
namespace {

constexpr double kInnerDt = 0.002;
constexpr double kOuterDt = 0.01;
constexpr int kInnerPerOuter = 5;

constexpr std::array<SlidingChannel, kSlidingChannelCount> kAllChannels{
    SlidingChannel::kX,    SlidingChannel::kY,     SlidingChannel::kZ,
    SlidingChannel::kRoll, SlidingChannel::kPitch, SlidingChannel::kYaw};

bool IsOuter(SlidingChannel c) {
  return c == SlidingChannel::kX || c == SlidingChannel::kY || c == SlidingChannel::kZ;
}

std::string ChannelLabel(SlidingChannel c) {
  return "channel " + std::to_string(static_cast<int>(c));
}

ControllerContext Context() {
  ControllerContext c;
  c.model = PaperAirframe();
  c.inner_dt_s = kInnerDt;
  c.outer_dt_s = kOuterDt;
  return c;
}

SlidingModeParams Adaptive() {
  SlidingModeParams p = DlsdfDefaults();
  p.adaptation.enabled = true;
  return p;
}

// The same value in every channel of d̂ and δ̂.
ChannelDisturbance Uniform(double v) {
  ChannelDisturbance d;
  d.translational = Vec3::Constant(v);
  d.rotational = Vec3::Constant(v);
  return d;
}

// Calls Compute() with a hover reference and the state at the reference, advancing t by the inner
// period and flagging every 5th call (the first included) as an outer tick.
class Driver {
 public:
  explicit Driver(SlidingModeController& c, double t0 = 20.0) : c_(c), t0_(t0) {}

  ControlInput Input() const {
    ControlInput in;
    in.t = t0_ + static_cast<double>(calls_) * kInnerDt;
    in.outer_tick = calls_ % kInnerPerOuter == 0;
    in.ref.p_W = Vec3(0.5, -1.0, 2.0);
    in.state.p_W = in.ref.p_W + offset_;
    in.dhat = dhat_;
    in.dhat_error_bound = bound_;
    return in;
  }
  bool next_is_outer() const { return calls_ % kInnerPerOuter == 0; }
  void Step() {
    c_.Compute(Input());
    ++calls_;
  }
  void Steps(int n) {
    for (int i = 0; i < n; ++i) Step();
  }

  ChannelDisturbance dhat_;
  ChannelDisturbance bound_;
  Vec3 offset_ = Vec3::Zero();  // p̂ − p_d

 private:
  SlidingModeController& c_;
  double t0_;
  int calls_ = 0;
};

void ExpectBaseGains(const SlidingModeController& c) {
  for (SlidingChannel ch : kAllChannels) {
    SCOPED_TRACE(ChannelLabel(ch));
    EXPECT_EQ(c.gains(ch).k, c.base_gains(ch).k);
    EXPECT_EQ(c.gains(ch).lambda, c.base_gains(ch).lambda);
    EXPECT_EQ(c.gains(ch).rho, c.base_gains(ch).rho);
    EXPECT_EQ(c.gains(ch).phi_s, c.base_gains(ch).phi_s);
    EXPECT_EQ(c.gains(ch).beta_r, c.base_gains(ch).beta_r);
  }
}

TEST(SlidingAdaptation, BaseGainsAreTheParams) {
  const SlidingModeParams p = Adaptive();
  const DlsdfSlidingModeController c(p, Context());
  const std::array<SlidingChannelGains, kSlidingChannelCount> want{p.x,    p.y,     p.z,
                                                                   p.roll, p.pitch, p.yaw};
  for (SlidingChannel ch : kAllChannels) {
    SCOPED_TRACE(ChannelLabel(ch));
    EXPECT_EQ(c.base_gains(ch).k, want[static_cast<int>(ch)].k);
    EXPECT_EQ(c.base_gains(ch).lambda, want[static_cast<int>(ch)].lambda);
  }
  ExpectBaseGains(c);
}

TEST(SlidingAdaptation, DisabledKeepsTheBaseGains) {
  const SlidingModeParams p = DlsdfDefaults();
  ASSERT_FALSE(p.adaptation.enabled);
  DlsdfSlidingModeController c(p, Context());
  Driver d(c);
  for (double v : {0.0, 0.3, 5.0, -50.0}) {
    d.dhat_ = Uniform(v);
    d.bound_ = Uniform(std::abs(v));
    d.Steps(2 * kInnerPerOuter + 1);
    ExpectBaseGains(c);
  }
}

TEST(SlidingAdaptation, FrozenBeforeTheSettleTime) {
  SlidingModeParams p = Adaptive();
  p.adaptation.freeze_before_s = 10.0;
  DlsdfSlidingModeController c(p, Context());
  Driver d(c, /*t0=*/9.9);
  d.dhat_ = Uniform(0.5);  // would move λ and, with δ̂ = 0, drop k to k_min
  int frozen_calls = 0;
  while (d.Input().t < 10.0) {
    d.Step();
    ++frozen_calls;
  }
  ASSERT_GE(frozen_calls, 45);
  ExpectBaseGains(c);
  // The first call at t ≥ 10 s adapts: the inner channels at once, the outer ones on the next
  // outer tick.
  d.Step();
  EXPECT_EQ(c.gains(SlidingChannel::kRoll).k, p.adaptation.k_min_attitude);
  while (!d.next_is_outer()) d.Step();
  d.Step();
  EXPECT_EQ(c.gains(SlidingChannel::kX).k, p.adaptation.k_min_position);
}

TEST(SlidingAdaptation, FrozenWhileThePositionErrorIsLarge) {
  SlidingModeParams p = Adaptive();
  p.adaptation.freeze_error_m = 0.5;
  DlsdfSlidingModeController c(p, Context());
  Driver d(c);
  d.dhat_ = Uniform(0.5);
  d.offset_ = Vec3(0.3, 0.0, 0.45);  // ‖e_p‖ = 0.541 > 0.5 (each component below it)
  d.Steps(3 * kInnerPerOuter);
  ExpectBaseGains(c);
  d.offset_ = Vec3(0.25, 0.0, 0.25);  // ‖e_p‖ = 0.354 < 0.5
  ASSERT_TRUE(d.next_is_outer());
  d.Step();
  EXPECT_EQ(c.gains(SlidingChannel::kX).k, p.adaptation.k_min_position);
  EXPECT_EQ(c.gains(SlidingChannel::kYaw).k, p.adaptation.k_min_attitude);
}

TEST(SlidingAdaptation, ZeroErrorBoundGivesKMin) {
  const SlidingModeParams p = Adaptive();
  ASSERT_EQ(p.adaptation.k_min_position, 0.1);
  ASSERT_EQ(p.adaptation.k_min_attitude, 0.5);
  DlsdfSlidingModeController c(p, Context());
  Driver d(c);
  d.Steps(kInnerPerOuter);
  for (SlidingChannel ch : kAllChannels) {
    SCOPED_TRACE(ChannelLabel(ch));
    EXPECT_EQ(c.gains(ch).k, IsOuter(ch) ? 0.1 : 0.5);
  }
}

TEST(SlidingAdaptation, SwitchingGainFollowsTheErrorBoundWithinTheClip) {
  SlidingModeParams p = Adaptive();
  p.adaptation.kappa = 2.0;
  p.roll.k = 4.0;
  p.yaw.k = 2.5;
  DlsdfSlidingModeController c(p, Context());
  Driver d(c);
  // Inside the clip: x, y, z: 0.1 + 2·0.15 = 0.4 < 0.5; roll: 0.5 + 2·1.2 = 2.9 < 4, etc.
  d.bound_.translational = Vec3(0.15, 0.05, 0.1);
  d.bound_.rotational = Vec3(1.2, 0.25, 0.75);
  d.Step();
  EXPECT_DOUBLE_EQ(c.gains(SlidingChannel::kX).k, 0.1 + 2.0 * 0.15);
  EXPECT_DOUBLE_EQ(c.gains(SlidingChannel::kY).k, 0.1 + 2.0 * 0.05);
  EXPECT_DOUBLE_EQ(c.gains(SlidingChannel::kZ).k, 0.1 + 2.0 * 0.1);
  EXPECT_DOUBLE_EQ(c.gains(SlidingChannel::kRoll).k, 0.5 + 2.0 * 1.2);
  EXPECT_DOUBLE_EQ(c.gains(SlidingChannel::kPitch).k, 0.5 + 2.0 * 0.25);
  EXPECT_DOUBLE_EQ(c.gains(SlidingChannel::kYaw).k, 0.5 + 2.0 * 0.75);
  for (SlidingChannel ch : kAllChannels) EXPECT_LT(c.gains(ch).k, c.base_gains(ch).k);

  // Above the clip: k_max, the channel's own k.
  d.bound_.translational = Vec3(0.21, 1.0, 100.0);
  d.bound_.rotational = Vec3(1.76, 10.0, 1.01);
  d.Steps(kInnerPerOuter);
  for (SlidingChannel ch : kAllChannels) {
    SCOPED_TRACE(ChannelLabel(ch));
    EXPECT_EQ(c.gains(ch).k, c.base_gains(ch).k);
  }
  EXPECT_EQ(c.gains(SlidingChannel::kRoll).k, 4.0);
  EXPECT_EQ(c.gains(SlidingChannel::kYaw).k, 2.5);
}

// λ target λ₀(1 + γ_λ·0.5) with |d̂| = 0.5 d_ref, reached at the rate limit.
TEST(SlidingAdaptation, SlopeConvergesAtTheRateLimit) {
  SlidingModeParams p = Adaptive();
  p.adaptation.gamma_lambda = 0.5;
  p.adaptation.lambda_rate_limit = 1.0;
  p.adaptation.d_ref_position_mps2 = 1.0;
  p.adaptation.d_ref_attitude_radps2 = 5.0;
  DlsdfSlidingModeController c(p, Context());
  Driver d(c);
  // |d̂| = 0.5 d_ref in every channel, of either sign.
  d.dhat_.translational = Vec3(0.5, -0.5, 0.5);
  d.dhat_.rotational = Vec3(-2.5, 2.5, 2.5);

  std::array<double, kSlidingChannelCount> lambda0{};
  std::array<double, kSlidingChannelCount> target{};
  std::array<double, kSlidingChannelCount> max_step{};
  for (SlidingChannel ch : kAllChannels) {
    const int i = static_cast<int>(ch);
    lambda0[i] = c.base_gains(ch).lambda;
    target[i] = lambda0[i] * (1.0 + 0.5 * 0.5);
    max_step[i] = 1.0 * lambda0[i] * (IsOuter(ch) ? kOuterDt : kInnerDt);
  }

  // First evaluation (an outer tick): every channel moves by exactly its largest step.
  d.Step();
  for (SlidingChannel ch : kAllChannels) {
    SCOPED_TRACE(ChannelLabel(ch));
    const int i = static_cast<int>(ch);
    EXPECT_NEAR(c.gains(ch).lambda - lambda0[i], max_step[i], 1e-12 * lambda0[i]);
  }

  // Evaluations until each channel is at its target: 0.25 λ₀ / (λ₀ dt) = 25 outer ticks for x, y,
  // z and 125 inner ticks for roll, pitch, yaw, give or take one for rounding.
  std::array<int, kSlidingChannelCount> evaluations{};
  std::array<int, kSlidingChannelCount> reached_at{};
  evaluations.fill(1);
  reached_at.fill(-1);
  std::array<double, kSlidingChannelCount> previous{};
  for (SlidingChannel ch : kAllChannels) previous[static_cast<int>(ch)] = c.gains(ch).lambda;
  for (int call = 1; call < 400; ++call) {
    const bool outer = d.next_is_outer();
    d.Step();
    for (SlidingChannel ch : kAllChannels) {
      const int i = static_cast<int>(ch);
      const double lambda = c.gains(ch).lambda;
      if (IsOuter(ch) && !outer) {
        EXPECT_EQ(lambda, previous[i]) << "outer channel moved off an outer tick";
        continue;
      }
      ++evaluations[i];
      EXPECT_LE(std::abs(lambda - previous[i]), max_step[i] * (1.0 + 1e-9)) << ChannelLabel(ch);
      EXPECT_LE(lambda, target[i] * (1.0 + 1e-12)) << "overshoot, " << ChannelLabel(ch);
      if (reached_at[i] < 0 && std::abs(lambda - target[i]) <= 1e-12 * target[i]) {
        reached_at[i] = evaluations[i];
      }
      previous[i] = lambda;
    }
  }
  for (SlidingChannel ch : kAllChannels) {
    SCOPED_TRACE(ChannelLabel(ch));
    const int i = static_cast<int>(ch);
    const int expected = IsOuter(ch) ? 25 : 125;
    EXPECT_GE(reached_at[i], expected - 1);
    EXPECT_LE(reached_at[i], expected + 1);
    EXPECT_NEAR(c.gains(ch).lambda, target[i], 1e-12 * target[i]);
  }
  EXPECT_NEAR(c.gains(SlidingChannel::kX).lambda, 0.8 * 1.25, 1e-12);
  EXPECT_NEAR(c.gains(SlidingChannel::kRoll).lambda, 10.0 * 1.25, 1e-11);
}

// The controller keeps its precomputed reaching scales in step with the adapted gains: every
// channel's Ψ is the reaching term of its current gains, computed from scratch.
TEST(SlidingAdaptation, ReachingTermFollowsTheAdaptedGains) {
  for (ReachingLaw law : {ReachingLaw::kSignedDistance, ReachingLaw::kFuzzy2D}) {
    SlidingModeParams p = Adaptive();
    p.reaching = law;
    p.alpha = 0.7;
    const auto c = MakeSlidingModeController(p, Context());
    Driver d(*c);
    d.offset_ = Vec3(0.01, -0.02, 0.015);
    d.dhat_ = Uniform(0.4);
    d.bound_ = Uniform(0.2);
    const laws::ReachingOptions options{p.reaching, p.t_norm, p.alpha};
    for (int call = 0; call < 60; ++call) {
      d.Step();
      for (SlidingChannel ch : kAllChannels) {
        const laws::ChannelResult& r = c->channel(ch);
        ASSERT_EQ(r.psi, laws::ReachingTerm(options, r.e, r.e_dot, c->gains(ch)))
            << ChannelLabel(ch) << " call " << call;
      }
    }
    EXPECT_NE(c->gains(SlidingChannel::kRoll).lambda, c->base_gains(SlidingChannel::kRoll).lambda);
  }
}

TEST(SlidingAdaptation, SlopeSaturatesAtTheReferenceDisturbance) {
  SlidingModeParams p = Adaptive();
  p.adaptation.gamma_lambda = 0.8;
  p.adaptation.lambda_rate_limit = 50.0;  // reaches the target within a few evaluations
  DlsdfSlidingModeController c(p, Context());
  Driver d(c);
  // |d̂| = d_ref (1, 5) in some channels, far above it in others.
  d.dhat_.translational = Vec3(1.0, -3.0, 100.0);
  d.dhat_.rotational = Vec3(5.0, -5.0, 1e6);
  d.Steps(20 * kInnerPerOuter);
  for (SlidingChannel ch : kAllChannels) {
    SCOPED_TRACE(ChannelLabel(ch));
    EXPECT_NEAR(c.gains(ch).lambda, c.base_gains(ch).lambda * 1.8, 1e-12 * c.base_gains(ch).lambda);
  }
  // Back to d̂ = 0: λ returns to λ₀.
  d.dhat_ = Uniform(0.0);
  d.Steps(20 * kInnerPerOuter);
  for (SlidingChannel ch : kAllChannels) {
    SCOPED_TRACE(ChannelLabel(ch));
    EXPECT_NEAR(c.gains(ch).lambda, c.base_gains(ch).lambda, 1e-12 * c.base_gains(ch).lambda);
  }
}

// The λ₀ of the adaptation is the LQR slope when surface_from_lqr.
TEST(SlidingAdaptation, SlopeTargetUsesTheLqrSlope) {
  SlidingModeParams p = Adaptive();
  p.surface_from_lqr = true;
  p.lqr_q_position = Vec3(4.0 * std::pow(1.5, 4), 1.6384, 4.0);  // λ_x = 1.5
  p.adaptation.lambda_rate_limit = 100.0;
  DlsdfSlidingModeController c(p, Context());
  ASSERT_NEAR(c.base_gains(SlidingChannel::kX).lambda, 1.5, 1e-12);
  Driver d(c);
  d.dhat_.translational = Vec3(0.5, 0.0, 0.0);
  d.Steps(5 * kInnerPerOuter);
  EXPECT_NEAR(c.gains(SlidingChannel::kX).lambda, 1.5 * 1.25, 1e-12);
  EXPECT_NEAR(c.gains(SlidingChannel::kY).lambda, 0.8, 1e-12);  // d̂_y = 0: λ₀
}

TEST(SlidingAdaptation, OuterChannelsAdaptOnOuterTicksInnerOnEveryCall) {
  SlidingModeParams p = Adaptive();
  p.adaptation.lambda_rate_limit = 1.0;
  DlsdfSlidingModeController c(p, Context());
  Driver d(c);
  d.dhat_ = Uniform(100.0);  // target λ₀(1 + γ_λ), far away
  d.bound_ = Uniform(0.1);

  d.Step();  // outer tick
  const double x_after_outer = c.gains(SlidingChannel::kX).lambda;
  EXPECT_DOUBLE_EQ(x_after_outer, 0.8 + 0.8 * kOuterDt);
  EXPECT_DOUBLE_EQ(c.gains(SlidingChannel::kX).k, 0.1 + 0.1);
  // A new δ̂ off the outer tick moves the inner k at once, the outer k only on the next outer tick.
  d.bound_ = Uniform(0.2);
  d.Steps(kInnerPerOuter - 1);
  EXPECT_EQ(c.gains(SlidingChannel::kX).lambda, x_after_outer);
  EXPECT_DOUBLE_EQ(c.gains(SlidingChannel::kX).k, 0.1 + 0.1);  // not yet 0.1 + 0.2
  EXPECT_DOUBLE_EQ(c.gains(SlidingChannel::kRoll).k, 0.5 + 0.2);
  // 5 inner evaluations of roll (λ₀ = 10) and yaw (λ₀ = 4), one step λ₀ h each.
  EXPECT_NEAR(c.gains(SlidingChannel::kRoll).lambda, 10.0 + 5 * 10.0 * kInnerDt, 1e-12);
  EXPECT_NEAR(c.gains(SlidingChannel::kYaw).lambda, 4.0 + 5 * 4.0 * kInnerDt, 1e-12);

  ASSERT_TRUE(d.next_is_outer());
  d.Step();
  EXPECT_NEAR(c.gains(SlidingChannel::kX).lambda, 0.8 + 2 * 0.8 * kOuterDt, 1e-12);
  EXPECT_NEAR(c.gains(SlidingChannel::kZ).lambda, 1.0 + 2 * 1.0 * kOuterDt, 1e-12);
  EXPECT_DOUBLE_EQ(c.gains(SlidingChannel::kX).k, 0.1 + 0.2);
  EXPECT_NEAR(c.gains(SlidingChannel::kPitch).lambda, 10.0 + 6 * 10.0 * kInnerDt, 1e-12);
}

TEST(SlidingAdaptation, ResetRestoresAndCloneCarriesTheGains) {
  DlsdfSlidingModeController c(Adaptive(), Context());
  Driver d(c);
  d.dhat_ = Uniform(0.7);
  d.bound_ = Uniform(0.15);
  d.Steps(7 * kInnerPerOuter);
  ASSERT_NE(c.gains(SlidingChannel::kX).lambda, c.base_gains(SlidingChannel::kX).lambda);
  ASSERT_NE(c.gains(SlidingChannel::kRoll).k, c.base_gains(SlidingChannel::kRoll).k);

  const std::unique_ptr<Controller> clone = c.Clone();
  const auto* copy = dynamic_cast<const SlidingModeController*>(clone.get());
  ASSERT_NE(copy, nullptr);
  for (SlidingChannel ch : kAllChannels) {
    SCOPED_TRACE(ChannelLabel(ch));
    EXPECT_EQ(copy->gains(ch).k, c.gains(ch).k);
    EXPECT_EQ(copy->gains(ch).lambda, c.gains(ch).lambda);
    EXPECT_EQ(copy->base_gains(ch).lambda, c.base_gains(ch).lambda);
  }

  c.Reset();
  ExpectBaseGains(c);
  // The clone is independent of the original.
  EXPECT_NE(copy->gains(SlidingChannel::kX).lambda, c.gains(SlidingChannel::kX).lambda);
}

// ---------------------------------------------------------------- validation

bool HasKey(const ValidationIssues& issues, const std::string& key) {
  return std::any_of(issues.begin(), issues.end(),
                     [&](const ValidationIssue& i) { return i.key == key; });
}

TEST(SlidingAdaptationValidate, DefaultsAreValid) {
  EXPECT_TRUE(Adaptive().Validate().empty());
  EXPECT_TRUE(SlidingAdaptationParams{}.Validate().empty());
}

TEST(SlidingAdaptationValidate, ChannelKBelowKMin) {
  SlidingModeParams p = Adaptive();
  p.x.k = 0.05;     // < k_min_position 0.1
  p.pitch.k = 0.4;  // < k_min_attitude 0.5
  const ValidationIssues issues = p.Validate();
  EXPECT_TRUE(HasKey(issues, "x.k"));
  EXPECT_TRUE(HasKey(issues, "pitch.k"));
  EXPECT_FALSE(HasKey(issues, "y.k"));
  EXPECT_EQ(issues.size(), 2u);
  // Without the adaptation the clip does not exist, so the same gains are fine.
  p.adaptation.enabled = false;
  EXPECT_TRUE(p.Validate().empty());
  // k = k_min is allowed.
  p = Adaptive();
  p.x.k = p.adaptation.k_min_position;
  p.yaw.k = p.adaptation.k_min_attitude;
  EXPECT_TRUE(p.Validate().empty());
}

TEST(SlidingAdaptationValidate, FieldsKeyedUnderAdaptation) {
  struct Case {
    const char* key;
    void (*set)(SlidingAdaptationParams&);
  };
  const Case cases[] = {
      {"adaptation.kappa", [](SlidingAdaptationParams& a) { a.kappa = -1.0; }},
      {"adaptation.kappa", [](SlidingAdaptationParams& a) { a.kappa = std::nan(""); }},
      {"adaptation.k_min_position", [](SlidingAdaptationParams& a) { a.k_min_position = -0.1; }},
      {"adaptation.k_min_attitude", [](SlidingAdaptationParams& a) { a.k_min_attitude = -1.0; }},
      {"adaptation.gamma_lambda", [](SlidingAdaptationParams& a) { a.gamma_lambda = 11.0; }},
      {"adaptation.d_ref_position_mps2",
       [](SlidingAdaptationParams& a) { a.d_ref_position_mps2 = 0.0; }},
      {"adaptation.d_ref_attitude_radps2",
       [](SlidingAdaptationParams& a) { a.d_ref_attitude_radps2 = 0.0; }},
      {"adaptation.freeze_error_m", [](SlidingAdaptationParams& a) { a.freeze_error_m = 0.0; }},
      {"adaptation.freeze_before_s", [](SlidingAdaptationParams& a) { a.freeze_before_s = -1.0; }},
      {"adaptation.lambda_rate_limit",
       [](SlidingAdaptationParams& a) { a.lambda_rate_limit = 0.0; }},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.key);
    // Checked whether or not the adaptation is on.
    for (bool enabled : {false, true}) {
      SlidingModeParams p = DlsdfDefaults();
      p.adaptation.enabled = enabled;
      c.set(p.adaptation);
      const ValidationIssues issues = p.Validate();
      EXPECT_TRUE(HasKey(issues, c.key)) << "enabled = " << enabled;
      ASSERT_FALSE(issues.empty());
      EXPECT_EQ(issues.front().key, c.key);
    }
  }
}

}  // namespace
}  // namespace rotorlab
