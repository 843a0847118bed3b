// `rotorlab analyze SCENARIO [--controller NAME]`: the paper's stability argument as numbers a
// user can check (spec §7.5, §8, §12). Prints JSON on stdout: the design model's input gains, per
// channel the surface and reaching gains, the linearised K_p, K_d inside the boundary layer, the
// closed-loop characteristic polynomial and its poles, and the attitude LQR problem (A, B, Q, R, P,
// K) whose Riccati solution defines the sliding slopes.
#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_support.h"
#include "commands.h"
#include "rotorlab/config/scenario_reader.h"
#include "rotorlab/control/controller_registry.h"
#include "rotorlab/control/laws/linear_analysis.h"
#include "rotorlab/control/laws/lqr_design.h"
#include "rotorlab/control/lqr_params.h"
#include "rotorlab/control/pd_params.h"
#include "rotorlab/control/sliding_mode_params.h"
#include "rotorlab/sim/gain_check.h"
#include "rotorlab/sim/simulator.h"

namespace rotorlab::cli {
namespace {

using nlohmann::json;

json MatrixJson(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

json VectorJson(const Eigen::VectorXd& v) {
  json out = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v[i]);
  return out;
}

// Complex numbers as [re, im] pairs, sorted by real part then imaginary part for stable output.
json ComplexJson(const Eigen::VectorXcd& v) {
  std::vector<std::complex<double>> z(v.data(), v.data() + v.size());
  std::sort(z.begin(), z.end(), [](auto a, auto b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  json out = json::array();
  for (const auto& c : z) out.push_back({c.real(), c.imag()});
  return out;
}

// One second-order error channel e'' + kd e' + kp e = 0.
json SecondOrderChannel(const std::string& name, double b, double kp, double kd) {
  json j;
  j["channel"] = name;
  j["input_gain_b"] = b;
  j["linearised_kp"] = kp;
  j["linearised_kd"] = kd;
  const Eigen::Vector3d poly = laws::SecondOrderPolynomial(kd, kp);
  j["characteristic_polynomial"] = VectorJson(poly);
  j["poles"] = ComplexJson(laws::PolynomialRoots(poly));
  return j;
}

const char* kChannelNames[6] = {"x", "y", "z", "phi", "theta", "psi"};

json AttitudeLqrJson(const QuadrotorParams& model, const Vec3& q, const Vec3& q_rate,
                     const Vec3& r) {
  const laws::AttitudeLqrDesign d = laws::DesignAttitudeLqr(model, q, q_rate, r);
  json j;
  j["state"] = {"phi", "phi_dot", "theta", "theta_dot", "psi", "psi_dot"};
  j["input"] = {"U2", "U3", "U4"};
  j["A"] = MatrixJson(d.A);
  j["B"] = MatrixJson(d.B);
  j["Q"] = MatrixJson(d.Q);
  j["R"] = MatrixJson(d.R);
  j["P"] = MatrixJson(d.solution.P);
  j["K"] = MatrixJson(d.solution.K);
  j["riccati_relative_residual"] = d.solution.relative_residual;
  j["closed_loop_eigenvalues"] = ComplexJson(d.solution.closed_loop_eigenvalues);
  j["sliding_slopes_lambda"] = VectorJson(d.slopes);
  return j;
}

json Analyze(const ScenarioParams& s) {
  const ControllerContext ctx = MakeControllerContext(s);
  const QuadrotorParams& m = ctx.model;
  const Vec3 b_att = laws::AttitudeInputGains(m);
  const double b[6] = {1.0, 1.0, 1.0, b_att[0], b_att[1], b_att[2]};
  const Vec3& J = m.inertia_kgm2;

  json out;
  out["scenario"] = s.name;
  out["controller"] = std::string(ControllerName(s.controller));
  out["model"] = {{"airframe", m.name},
                  {"b_phi", b[3]},
                  {"b_theta", b[4]},
                  {"b_psi", b[5]},
                  {"a1", (J.y() - J.z()) / J.x()},
                  {"a2", (J.z() - J.x()) / J.y()},
                  {"a3", (J.x() - J.y()) / J.z()}};
  json channels = json::array();
  json notes = json::array();

  // The built-in controllers with fixed linearised gains; any other kind (a plugin's too) is
  // reported as having none.
  [&] {
    if (const auto* sliding = s.controller.As<SlidingModeParams>()) {
      const SlidingModeParams& p = *sliding;
      const SlidingChannelGains* g[6] = {&p.x, &p.y, &p.z, &p.roll, &p.pitch, &p.yaw};
      Vec3 lambda_att;
      for (int c = 0; c < 6; ++c) {
        double lambda = g[c]->lambda;
        if (p.surface_from_lqr) {
          lambda = laws::SlidingSlopeFromLqrWeight(
              b[c], c < 3 ? p.lqr_q_position[c] : p.lqr_q_attitude[c - 3]);
        }
        if (c >= 3) lambda_att[c - 3] = lambda;
        const laws::LinearisedChannelGains lin =
            laws::LinearisedSdfSmcGains(lambda, g[c]->rho, g[c]->k, g[c]->phi_s, g[c]->beta_r);
        json ch = SecondOrderChannel(kChannelNames[c], b[c], lin.kp, lin.kd);
        ch["lambda"] = lambda;
        ch["rho"] = g[c]->rho;
        ch["k"] = g[c]->k;
        ch["phi_s"] = g[c]->phi_s;
        ch["beta_r"] = g[c]->beta_r;
        ch["lqr_weight_q"] = laws::LqrWeightFromSlidingSlope(b[c], lambda);
        channels.push_back(ch);
      }
      out["attitude_lqr_surface"] = AttitudeLqrJson(
          m, laws::AttitudeWeightsForSlopes(m, lambda_att), Vec3::Zero(), Vec3::Ones());
      notes.push_back(
          "linearised gains hold inside the boundary layer (|xi_sn + xi_o| <= 0.2 for the "
          "fuzzy laws, |s| <= phi_s for sat); sign(s) has no linearisation, the table shows "
          "the "
          "boundary-layer equivalent");
    } else if (const auto* lqr = s.controller.As<LqrParams>()) {
      const LqrParams& p = *lqr;
      for (int c = 0; c < 3; ++c) {
        const laws::DoubleIntegratorLqr d = laws::DoubleIntegratorLqrClosedForm(
            1.0, p.position_q[c] / p.position_r[c], p.position_qd[c] / p.position_r[c]);
        channels.push_back(SecondOrderChannel(kChannelNames[c], 1.0, d.k1, d.k2));
      }
      out["attitude_lqr_surface"] = AttitudeLqrJson(m, p.attitude_q, p.attitude_qd, p.attitude_r);
    } else if (const auto* pd = s.controller.As<PdParams>()) {
      const PdParams& p = *pd;
      for (int c = 0; c < 6; ++c) {
        const double kp = c < 3 ? p.position_kp[c] : p.attitude_kp[c - 3];
        const double kd = c < 3 ? p.position_kd[c] : p.attitude_kd[c - 3];
        channels.push_back(SecondOrderChannel(kChannelNames[c], b[c], kp, kd));
      }
    } else {
      notes.push_back(fmt::format(
          "{} is nonlinear by design (no fixed linear gains); the table shows no channels",
          ControllerName(s.controller)));
    }
  }();

  out["channels"] = channels;
  out["outer_inner_bandwidth_ratio"] = nullptr;
  if (channels.size() == 6) {
    const double wn_outer = std::sqrt(channels[0]["linearised_kp"].get<double>());
    const double wn_inner = std::sqrt(channels[3]["linearised_kp"].get<double>());
    out["outer_inner_bandwidth_ratio"] = wn_inner / wn_outer;
  }
  notes.push_back(
      "observer poles and the joint error system of docs/model.md §12 (eq. 42) appear once a "
      "disturbance observer is configured");
  out["notes"] = notes;
  return out;
}

}  // namespace

void RegisterAnalyze(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("analyze", "Linear analysis of a scenario's controller (JSON)");
  auto scenario = std::make_shared<std::string>();
  auto controller = std::make_shared<std::string>();
  cmd->add_option("scenario", *scenario, "scenario YAML file")->required();
  cmd->add_option("--controller", *controller, "controller name (see `rotorlab list controllers`)");
  cmd->callback([scenario, controller, &exit_code] {
    try {
      const ScenarioParams s = LoadScenarioWithController(*scenario, *controller, {});
      PrintGainWarnings(*scenario, s);
      fmt::print("{}\n", Analyze(s).dump(2));
      exit_code = kExitOk;
    } catch (const ConfigError& e) {
      fmt::print(stderr, "{}\n", e.what());
      exit_code = kExitBadInput;
    }
  });
}

}  // namespace rotorlab::cli
