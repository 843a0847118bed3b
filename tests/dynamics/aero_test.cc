// Issue 19: rotor layouts and the allocation from geometry, the rotor and frame aerodynamics
// (property tests per term), ground effect and the battery model.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "rotorlab/core/rotation.h"
#include "rotorlab/dynamics/battery.h"
#include "rotorlab/dynamics/mixer.h"
#include "rotorlab/dynamics/plant.h"

namespace rotorlab {
namespace {

bool HasKey(const ValidationIssues& issues, const std::string& key) {
  for (const auto& issue : issues) {
    if (issue.key == key) return true;
  }
  return false;
}

Vec3 Cross(const Vec3& a, const Vec3& b) {
  return {a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(),
          a.x() * b.y() - a.y() * b.x()};
}

// ---------------------------------------------------------------- layouts and allocation

QuadrotorParams Skewed() {
  // An asymmetric explicit layout with the centre of mass inside the footprint.
  QuadrotorParams p = HummingbirdAirframe();
  p.rotor_layout = RotorLayout::kExplicit;
  p.rotor_positions_m << 0.15, 0.10, 0.01,  //
      0.12, -0.14, 0.0,                     //
      -0.10, -0.11, -0.01,                  //
      -0.13, 0.12, 0.02;
  return p;
}

TEST(RotorLayout, XIsPlusTurnedBy45DegreesInRotorPysOrder) {
  const Mat43 x = XRotorPositions(0.17);
  const double a = 0.17 * std::sqrt(0.5);
  EXPECT_NEAR(x(0, 0), a, 1e-15);
  EXPECT_NEAR(x(0, 1), a, 1e-15);  // rotor 1 front left
  EXPECT_NEAR(x(1, 1), -a, 1e-15);
  EXPECT_NEAR(x(2, 0), -a, 1e-15);
  EXPECT_NEAR(x(3, 1), a, 1e-15);
  const Mat43 plus = PlusRotorPositions(0.17);
  for (int i = 0; i < 4; ++i) {
    // r_x = R_z(45°) r_plus.
    const double c = std::sqrt(0.5);
    EXPECT_NEAR(x(i, 0), c * plus(i, 0) - c * plus(i, 1), 1e-15);
    EXPECT_NEAR(x(i, 1), c * plus(i, 0) + c * plus(i, 1), 1e-15);
  }
}

TEST(RotorLayout, PaperAllocationIsSpecEquation15) {
  const QuadrotorParams p = PaperAirframe();
  ASSERT_TRUE(p.IsPaperGeometry());
  const Eigen::Matrix4d A = p.AllocationMatrix();
  const double l = p.arm_length_m, c = p.drag_coeff / p.thrust_coeff;
  Eigen::Matrix4d expected;
  expected << 1, 1, 1, 1,  //
      0, -l, 0, l,         // tau_x = l (F4 - F2)
      -l, 0, l, 0,         // tau_y = l (F3 - F1)
      -c, c, -c, c;        // tau_z = K_d (-w1 + w2 - w3 + w4)
  EXPECT_LT((A - expected).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Mixer, EveryLayoutInvertsItsAllocation) {
  QuadrotorParams plus = PaperAirframe();
  QuadrotorParams mirrored = PaperAirframe();
  mirrored.rotor_directions = Vec4(1, -1, 1, -1);
  for (const QuadrotorParams& p :
       {plus, mirrored, HummingbirdAirframe(), CrazyflieAirframe(), Skewed()}) {
    SCOPED_TRACE(p.name + " " + std::string(RotorLayoutName(p.rotor_layout)));
    ASSERT_TRUE(p.Validate().empty()) << FormatIssue(p.Validate().front());
    const Mixer mixer(p);
    Command cmd;
    cmd.thrust_N = p.hover_thrust_N() * 1.1;
    cmd.tau_B = Vec3(0.01, -0.02, 0.004) * p.hover_thrust_N() * p.arm_length_m;
    cmd.tau_B.z() *= p.drag_coeff / p.thrust_coeff / p.arm_length_m;
    const MixerOutput out = mixer.Mix(cmd);
    ASSERT_FALSE(out.saturated);
    EXPECT_NEAR(out.achieved.thrust_N, cmd.thrust_N, 1e-12 * cmd.thrust_N);
    EXPECT_LT((out.achieved.tau_B - cmd.tau_B).norm(), 1e-12 * cmd.thrust_N);
    // Forward() is the allocation A F.
    const Vec4 f = p.thrust_coeff * out.rotor_speed_cmd.cwiseAbs2();
    const Vec4 u = p.AllocationMatrix() * f;
    EXPECT_NEAR(u[0], out.achieved.thrust_N, 1e-12 * cmd.thrust_N);
    EXPECT_NEAR(u[3], out.achieved.tau_B.z(), 1e-12 * cmd.thrust_N);
  }
}

TEST(Mixer, XLayoutRollsWithTheLeftPairAgainstTheRight) {
  const QuadrotorParams p = HummingbirdAirframe();
  const Mixer mixer(p);
  Command cmd;
  cmd.thrust_N = p.hover_thrust_N();
  cmd.tau_B = Vec3(0.01, 0.0, 0.0);  // roll right: left rotors (1, 4, y > 0) push harder
  const Vec4 w = mixer.SquaredSpeeds(cmd);
  EXPECT_GT(w[0], w[1]);
  EXPECT_GT(w[3], w[2]);
  EXPECT_NEAR(w[0], w[3], 1e-9 * w[0]);
  cmd.tau_B = Vec3(0.0, 0.01, 0.0);  // pitch: the rear rotors (3, 4, x < 0) push harder
  const Vec4 v = mixer.SquaredSpeeds(cmd);
  EXPECT_GT(v[2], v[1]);
  EXPECT_GT(v[3], v[0]);
}

TEST(RotorLayout, DegenerateGeometryIsRefusedNamingTheKeys) {
  QuadrotorParams line = PaperAirframe();
  line.rotor_layout = RotorLayout::kExplicit;
  line.rotor_positions_m << 0.2, 0, 0,  //
      0.1, 0, 0,                        //
      -0.1, 0, 0,                       //
      -0.2, 0, 0;
  ValidationIssues issues = line.Validate();
  ASSERT_TRUE(HasKey(issues, "rotor_positions_m"));
  EXPECT_NE(issues.front().reason.find("is singular"), std::string::npos) << issues.front().reason;
  EXPECT_NE(issues.front().reason.find("rotor_directions"), std::string::npos);

  QuadrotorParams same = PaperAirframe();
  same.rotor_directions = Vec4(1, 1, 1, 1);
  issues = same.Validate();
  ASSERT_TRUE(HasKey(issues, "rotor_directions"));
  EXPECT_NE(issues.front().reason.find("rotor_layout plus"), std::string::npos);

  QuadrotorParams half = PaperAirframe();
  half.rotor_directions[2] = 0.5;
  EXPECT_TRUE(HasKey(half.Validate(), "rotor_directions[2]"));

  // Centre of mass outside the footprint: every rotor on the +x side.
  QuadrotorParams offset = PaperAirframe();
  offset.rotor_layout = RotorLayout::kExplicit;
  offset.rotor_positions_m << 0.5, 0, 0,  //
      0.3, -0.2, 0,                       //
      0.1, 0, 0,                          //
      0.3, 0.2, 0;
  issues = offset.Validate();
  ASSERT_TRUE(HasKey(issues, "rotor_positions_m"));
  EXPECT_NE(issues.front().reason.find("footprint"), std::string::npos) << issues.front().reason;

  QuadrotorParams nan = Skewed();
  nan.rotor_positions_m(1, 2) = std::nan("");
  EXPECT_TRUE(HasKey(nan.Validate(), "rotor_positions_m[1][2]"));
}

TEST(RotorLayout, ExplicitHoverSpeedsTrimTheTorques) {
  const QuadrotorParams p = Skewed();
  const Vec4 w = p.HoverRotorSpeeds();
  const Vec4 u = p.AllocationMatrix() * (p.thrust_coeff * w.cwiseAbs2());
  EXPECT_NEAR(u[0], p.hover_thrust_N(), 1e-12);
  EXPECT_LT(u.tail<3>().cwiseAbs().maxCoeff(), 1e-13);
  const QuadrotorPlant plant(p, {});
  const StateVector xdot =
      plant.CalcDerivatives(plant.HoverState(), {plant.HoverState().tail<4>(), {}});
  EXPECT_LT(Velocity(xdot).norm(), 1e-12);
  EXPECT_LT(BodyRate(xdot).norm(), 1e-9);
}

// The general rotor model with the paper's geometry is the paper's closed form, up to rounding.
TEST(RotorModel, GeneralModelWithThePaperGeometryIsThePapersModel) {
  const QuadrotorParams paper = PaperAirframe();
  QuadrotorParams same = paper;
  same.rotor_layout = RotorLayout::kExplicit;
  same.rotor_positions_m = PlusRotorPositions(paper.arm_length_m);
  same.rotor_inertia_kgm2 = 3e-3;
  QuadrotorParams paper_jr = paper;
  paper_jr.rotor_inertia_kgm2 = 3e-3;
  const QuadrotorPlant a(paper_jr, {});
  const QuadrotorPlant b(same, {});
  ASSERT_EQ(a.rotor_model(), RotorModel::kPaper);
  ASSERT_EQ(b.rotor_model(), RotorModel::kGeometry);
  StateVector x = a.HoverState();
  Euler(x) = Vec3(0.1, -0.2, 0.3);
  BodyRate(x) = Vec3(0.4, -0.5, 0.6);
  Velocity(x) = Vec3(1, 2, 3);
  RotorSpeed(x) = Vec4(16, 18, 17, 19);
  PlantInput u;
  u.rotor_speed_cmd = Vec4(20, 15, 18, 17);
  u.effects.rotor_effectiveness = Vec4(1, 0.8, 1, 1);
  const StateVector da = a.CalcDerivatives(x, u), db = b.CalcDerivatives(x, u);
  EXPECT_LT((da - db).cwiseAbs().maxCoeff(), 1e-12);
  StateVector xa = x, xb = x;
  StepRk4(a, xa, u, 1e-3);
  StepRk4(b, xb, u, 1e-3);
  EXPECT_LT((xa - xb).cwiseAbs().maxCoeff(), 1e-13);
}

// ---------------------------------------------------------------- aerodynamics

struct AeroCase {
  QuadrotorParams airframe = HummingbirdAirframe();
  AeroParams aero{true, true, true, true, true};
};

AeroParams Only(bool frame, bool rotor, bool lift, bool flap) {
  return AeroParams{true, frame, rotor, lift, flap};
}

// The aerodynamic outputs at a level (or given) attitude with velocity v_W, body rate w_B, wind.
PlantAeroOutputs Aero(const QuadrotorParams& p, const AeroParams& a, const Vec3& v_W,
                      const Vec3& w_B = Vec3::Zero(), const Vec3& wind_W = Vec3::Zero(),
                      double rotor_speed = 0.0, const Vec3& euler = Vec3::Zero()) {
  const QuadrotorPlant plant(p, {}, a);
  StateVector x = plant.HoverState();
  if (rotor_speed > 0.0) RotorSpeed(x).setConstant(rotor_speed);
  Velocity(x) = v_W;
  BodyRate(x) = w_B;
  Euler(x) = euler;
  PlantInput u;
  u.rotor_speed_cmd = RotorSpeed(x);
  u.effects.wind_W = wind_W;
  return plant.CalcAeroOutputs(x, u, CalcEulerTrig(euler));
}

QuadrotorParams WithFlapping() {
  QuadrotorParams p = HummingbirdAirframe();
  p.flapping_coeff = 2e-6;
  return p;
}

TEST(Aero, EveryTermIsZeroAtZeroAirspeed) {
  const QuadrotorParams p = WithFlapping();
  const AeroParams all{true, true, true, true, true};
  // Still air at rest, and a vehicle drifting with the wind: no airspeed either way.
  for (const Vec3& v : {Vec3(0, 0, 0), Vec3(3, -1, 0.5)}) {
    const PlantAeroOutputs out = Aero(p, all, v, Vec3::Zero(), v, 0.0, Vec3(0.2, -0.1, 0.7));
    EXPECT_EQ(out.force_B, Vec3::Zero());
    EXPECT_EQ(out.moment_B, Vec3::Zero());
  }
  // Off: nothing, whatever the airspeed.
  const PlantAeroOutputs off = Aero(p, AeroParams{}, Vec3(5, 0, 0));
  EXPECT_EQ(off.force_B, Vec3::Zero());
  EXPECT_EQ(off.ground_effect_factor, 1.0);
}

TEST(Aero, AirspeedIsVelocityMinusWind) {
  const QuadrotorParams p = WithFlapping();
  const AeroParams all{true, true, true, true, true};
  const PlantAeroOutputs moving = Aero(p, all, Vec3(2, -1, 0.3));
  const PlantAeroOutputs windy = Aero(p, all, Vec3::Zero(), Vec3::Zero(), Vec3(-2, 1, -0.3));
  EXPECT_LT((moving.force_B - windy.force_B).norm(), 1e-15);
  EXPECT_LT((moving.moment_B - windy.moment_B).norm(), 1e-15);
}

TEST(Aero, FrameDragOpposesTheAirspeedAndIsQuadratic) {
  const QuadrotorParams p = HummingbirdAirframe();
  const AeroParams frame = Only(true, false, false, false);
  const Vec3 v(2.0, -1.0, 0.5);
  const PlantAeroOutputs a = Aero(p, frame, v), b = Aero(p, frame, 2.0 * v);
  EXPECT_LT(a.force_B.dot(v), 0.0);
  EXPECT_LT((b.force_B - 4.0 * a.force_B).norm(), 1e-14);
  // -|v| diag(c_D) v at the centre of mass: no moment.
  const Vec3 expected = -v.norm() * p.frame_drag_coeff.cwiseProduct(v);
  EXPECT_LT((a.force_B - expected).norm(), 1e-15);
  EXPECT_EQ(a.moment_B, Vec3::Zero());
}

TEST(Aero, RotorDragOpposesTheAirspeedAndIsLinearInSpeedAndAirspeed) {
  const QuadrotorParams p = HummingbirdAirframe();
  const AeroParams rotor = Only(false, true, false, false);
  const double omega = 450.0;
  const Vec3 v(2.0, -1.0, 0.5);
  const PlantAeroOutputs a = Aero(p, rotor, v, Vec3::Zero(), Vec3::Zero(), omega);
  EXPECT_LT(a.force_B.dot(v), 0.0);
  EXPECT_LT(a.force_B.x() * v.x(), 0.0);
  EXPECT_LT(a.force_B.z() * v.z(), 0.0);  // induced inflow along the rotor axis
  const PlantAeroOutputs twice_v = Aero(p, rotor, 2.0 * v, Vec3::Zero(), Vec3::Zero(), omega);
  const PlantAeroOutputs twice_w = Aero(p, rotor, v, Vec3::Zero(), Vec3::Zero(), 2.0 * omega);
  EXPECT_LT((twice_v.force_B - 2.0 * a.force_B).norm(), 1e-14);
  EXPECT_LT((twice_w.force_B - 2.0 * a.force_B).norm(), 1e-14);
  // Four hubs, each -Omega diag(k_d, k_d, k_z) v (no rotation: the same local airspeed).
  const Vec3 per_hub(-omega * p.rotor_drag_coeff * v.x(), -omega * p.rotor_drag_coeff * v.y(),
                     -omega * p.induced_inflow_coeff * v.z());
  EXPECT_LT((a.force_B - 4.0 * per_hub).norm(), 1e-14);
}

TEST(Aero, TranslationalLiftIsQuadraticInTheInPlaneAirspeedOnly) {
  const QuadrotorParams p = HummingbirdAirframe();
  const AeroParams lift = Only(false, false, true, false);
  const PlantAeroOutputs a = Aero(p, lift, Vec3(2.0, -1.0, 0.0));
  EXPECT_GT(a.force_B.z(), 0.0);  // extra thrust
  EXPECT_NEAR(a.force_B.z(), 4.0 * p.translational_lift_coeff * 5.0, 1e-14);
  EXPECT_EQ(a.force_B.x(), 0.0);
  const PlantAeroOutputs b = Aero(p, lift, Vec3(4.0, -2.0, 0.0));
  EXPECT_NEAR(b.force_B.z(), 4.0 * a.force_B.z(), 1e-13);
  const PlantAeroOutputs axial = Aero(p, lift, Vec3(0.0, 0.0, 3.0));
  EXPECT_EQ(axial.force_B.z(), 0.0);
  // The same at any rotor speed.
  const PlantAeroOutputs fast =
      Aero(p, lift, Vec3(2.0, -1.0, 0.0), Vec3::Zero(), Vec3::Zero(), 900);
  EXPECT_EQ(fast.force_B.z(), a.force_B.z());
}

TEST(Aero, FlappingTiltsTheThrustAwayFromTheAirspeedLinearly) {
  const QuadrotorParams p = WithFlapping();
  const AeroParams flap = Only(false, false, false, true);
  const double omega = 450.0;
  const PlantAeroOutputs fwd = Aero(p, flap, Vec3(2.0, 0, 0), Vec3::Zero(), Vec3::Zero(), omega);
  // Moving along +x_B: a nose-up moment (negative about y_B), tipping z_B towards -x.
  EXPECT_LT(fwd.moment_B.y(), 0.0);
  EXPECT_NEAR(fwd.moment_B.y(), -4.0 * p.flapping_coeff * omega * 2.0, 1e-15);
  EXPECT_EQ(fwd.force_B, Vec3::Zero());  // a pure moment
  const PlantAeroOutputs left = Aero(p, flap, Vec3(0, 2.0, 0), Vec3::Zero(), Vec3::Zero(), omega);
  EXPECT_GT(left.moment_B.x(), 0.0);  // moving along +y_B: rolls z_B towards -y
  const PlantAeroOutputs twice =
      Aero(p, flap, Vec3(4.0, 0, 0), Vec3::Zero(), Vec3::Zero(), 2.0 * omega);
  EXPECT_NEAR(twice.moment_B.y(), 4.0 * fwd.moment_B.y(), 1e-15);
}

TEST(Aero, MomentsAreThoseOfTheHubForces) {
  // A skewed layout, spinning and tilted, in wind: with the hub terms only (rotor drag and
  // translational lift), F = sum of the hub forces and M = sum r_i x (hub force i), each hub force
  // from its own local airspeed v_a + w x r_i.
  const QuadrotorParams p = Skewed();
  const AeroParams hub = Only(false, true, true, false);
  const Vec3 v_W(1.5, -0.7, 0.4), w_B(0.8, -1.1, 2.3), wind(0.5, 1.0, -0.2), euler(0.2, -0.15, 0.6);
  const double omega = 480.0;
  const PlantAeroOutputs out = Aero(p, hub, v_W, w_B, wind, omega, euler);
  const Vec3 v_a = RotationZYX(euler).transpose() * (v_W - wind);
  const Mat43 r = p.RotorPositionsB();
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  for (int i = 0; i < 4; ++i) {
    const Vec3 r_i = r.row(i).transpose();
    const Vec3 v_i = v_a + Cross(w_B, r_i);
    const Vec3 h(-omega * p.rotor_drag_coeff * v_i.x(), -omega * p.rotor_drag_coeff * v_i.y(),
                 -omega * p.induced_inflow_coeff * v_i.z() +
                     p.translational_lift_coeff * (v_i.x() * v_i.x() + v_i.y() * v_i.y()));
    force += h;
    moment += Cross(r_i, h);
  }
  EXPECT_LT((out.force_B - force).norm(), 1e-14);
  EXPECT_LT((out.moment_B - moment).norm(), 1e-15);
  EXPECT_GT(out.moment_B.norm(), 1e-4);  // not a vacuous check
  // A pure rotation in still air: the hubs' own motion w x r_i drags against the spin about z.
  const PlantAeroOutputs spin = Aero(HummingbirdAirframe(), Only(false, true, false, false),
                                     Vec3::Zero(), Vec3(0, 0, 3.0), Vec3::Zero(), omega);
  EXPECT_LT(spin.moment_B.z(), 0.0);
  EXPECT_LT(spin.force_B.norm(), 1e-15);
}

TEST(Aero, TheDerivativeCarriesTheAeroForceAndMoment) {
  const QuadrotorParams p = WithFlapping();
  const AeroParams all{true, true, true, true, true};
  const QuadrotorPlant on(p, {}, all), off(p, {}, AeroParams{});
  StateVector x = on.HoverState();
  Velocity(x) = Vec3(2.0, -1.0, 0.5);
  Euler(x) = Vec3(0.1, -0.2, 0.4);
  BodyRate(x) = Vec3(0.3, -0.2, 0.1);
  PlantInput u;
  u.rotor_speed_cmd = RotorSpeed(x);
  u.effects.wind_W = Vec3(1.0, 0.5, 0.0);
  const EulerTrig trig = CalcEulerTrig(Euler(x));
  const PlantAeroOutputs aero = on.CalcAeroOutputs(x, u, trig);
  const StateVector d_on = on.CalcDerivatives(x, u), d_off = off.CalcDerivatives(x, u);
  const Vec3 dv = RotationZYX(trig) * aero.force_B / p.mass_kg;
  EXPECT_LT((Vec3(Velocity(d_on) - Velocity(d_off)) - dv).norm(), 1e-13);
  const Vec3 dw = aero.moment_B.cwiseQuotient(p.inertia_kgm2);
  EXPECT_LT((Vec3(BodyRate(d_on) - BodyRate(d_off)) - dw).norm(), 1e-10);
  EXPECT_EQ(on.rotor_model(), RotorModel::kAero);
}

// ---------------------------------------------------------------- ground effect

TEST(GroundEffect, CheesemanBennettFactorPerRotorAndItsFloor) {
  const QuadrotorParams p = HummingbirdAirframe();
  const double R = p.rotor_radius_m;
  GroundEffectParams ground{true, 0.0};
  const QuadrotorPlant plant(p, {}, AeroParams{}, ground);
  ASSERT_EQ(plant.rotor_model(), RotorModel::kGround);
  auto factor = [&](double z, const Vec3& euler = Vec3::Zero()) {
    StateVector x = plant.HoverState();
    Position(x) = Vec3(0, 0, z);
    Euler(x) = euler;
    PlantInput u;
    u.rotor_speed_cmd = RotorSpeed(x);
    return plant.CalcAeroOutputs(x, u, CalcEulerTrig(euler)).ground_effect_factor;
  };
  const double at_2R = 1.0 / (1.0 - 1.0 / 64.0);
  EXPECT_NEAR(factor(2.0 * R), at_2R, 1e-15);
  EXPECT_NEAR(factor(0.5 * R), 4.0 / 3.0, 1e-15);
  EXPECT_NEAR(factor(0.1 * R), 4.0 / 3.0, 1e-15);  // floored at R/2
  EXPECT_NEAR(factor(-1.0), 4.0 / 3.0, 1e-15);
  EXPECT_NEAR(factor(100.0), 1.0, 1e-6);
  // Tilted: the lower rotors feel more of the ground, the mean exceeds the level one's.
  EXPECT_GT(factor(2.0 * R, Vec3(0.0, 0.4, 0.0)), at_2R);
  // The thrust in the derivative: hovering speeds lift more near the ground.
  StateVector x = plant.HoverState();
  Position(x) = Vec3(0, 0, 2.0 * R);
  PlantInput u;
  u.rotor_speed_cmd = RotorSpeed(x);
  const StateVector xdot = plant.CalcDerivatives(x, u);
  EXPECT_NEAR(Velocity(xdot).z(), p.gravity_mps2 * (at_2R - 1.0), 1e-12);
  // The ground plane's height moves it.
  const QuadrotorPlant raised(p, {}, AeroParams{}, GroundEffectParams{true, 5.0});
  Position(x) = Vec3(0, 0, 5.0 + 2.0 * R);
  EXPECT_NEAR(Velocity(raised.CalcDerivatives(x, u)).z(), Velocity(xdot).z(), 1e-12);
}

// ---------------------------------------------------------------- battery

TEST(Battery, OpenCircuitVoltageSagAndCharge) {
  BatteryParams b;
  b.cell_count = 3;
  b.capacity_mAh = 1000.0;
  b.internal_resistance_ohm = 0.1;
  b.efficiency = 0.5;
  ASSERT_TRUE(b.Validate().empty());
  Battery battery(b);
  EXPECT_NEAR(battery.OpenCircuitVoltage(1.0), 3 * 4.20, 1e-12);
  EXPECT_NEAR(battery.OpenCircuitVoltage(0.0), 3 * 3.27, 1e-12);
  EXPECT_NEAR(battery.OpenCircuitVoltage(0.55), 3 * 0.5 * (3.84 + 3.87), 1e-12);
  EXPECT_NEAR(battery.state().voltage_V, 12.6, 1e-12);  // unloaded at first
  EXPECT_NEAR(battery.SpeedLimitFactor(), 1.0, 1e-15);
  // 50 W of shaft power at efficiency 0.5: 100 W electrical. V = (12.6 + sqrt(12.6^2 - 40)) / 2.
  battery.Load(50.0);
  const double v = 0.5 * (12.6 + std::sqrt(12.6 * 12.6 - 4.0 * 0.1 * 100.0));
  EXPECT_NEAR(battery.state().voltage_V, v, 1e-12);
  EXPECT_NEAR(battery.state().current_A, 100.0 / v, 1e-12);
  EXPECT_NEAR(battery.state().voltage_V, 12.6 - 0.1 * battery.state().current_A, 1e-12);
  EXPECT_NEAR(battery.SpeedLimitFactor(), v / 12.6, 1e-15);
  // One hour at that current empties 1000 mAh at I = 1 A: here I ~ 8.2 A, so 3600/8.2 s.
  const double dt = 1.0;
  int seconds = 0;
  while (battery.Drain(dt)) ++seconds;
  EXPECT_NEAR(seconds, 3600.0 / battery.state().current_A, 1.0);
  // More power than the pack can give: the voltage collapses to half the OCV.
  battery.Reset();
  battery.Load(1e6);
  EXPECT_NEAR(battery.state().voltage_V, 6.3, 1e-12);
  EXPECT_NEAR(battery.state().current_A, 63.0, 1e-12);
}

TEST(Battery, ValidateNamesTheKeys) {
  BatteryParams b;
  b.cell_count = 0;
  b.capacity_mAh = -1.0;
  b.initial_soc = 1.5;
  b.efficiency = 0.0;
  const ValidationIssues issues = b.Validate();
  for (const char* key : {"cell_count", "capacity_mAh", "initial_soc", "efficiency"}) {
    EXPECT_TRUE(HasKey(issues, key)) << key;
  }
  // The curve's shape is checked once every value is in its range.
  BatteryParams falling;
  falling.ocv_per_cell_V[4] = 3.0;  // below [3]
  EXPECT_TRUE(HasKey(falling.Validate(), "ocv_per_cell_V[4]"));
}

}  // namespace
}  // namespace rotorlab
