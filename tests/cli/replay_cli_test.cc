// `rotorlab replay` (issue 19): the RotorPy flight-for-flight agreement, the zero-order hold of the
// command rows, and bad command files (one line, exit 2, nothing written).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace fs = std::filesystem;

namespace {

using rotorlab::cli_test::Lines;
using rotorlab::cli_test::ReadFile;
using rotorlab::cli_test::Result;

class Replay : public rotorlab::cli_test::CliTest {};

// A numeric CSV as columns by header name.
struct Table {
  std::map<std::string, std::vector<double>> columns;
  std::size_t rows = 0;
  const std::vector<double>& operator[](const std::string& name) const {
    const auto it = columns.find(name);
    if (it == columns.end()) throw std::runtime_error("no column " + name);
    return it->second;
  }
};

Table ReadCsv(const fs::path& path) {
  std::istringstream in(ReadFile(path));
  std::string line;
  std::vector<std::string> names;
  Table t;
  std::getline(in, line);
  for (std::istringstream h(line); std::getline(h, line, ',');) names.push_back(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::istringstream fields(line);
    std::string field;
    for (const auto& name : names) {
      std::getline(fields, field, ',');
      t.columns[name].push_back(std::strtod(field.c_str(), nullptr));
    }
    ++t.rows;
  }
  return t;
}

// The reference flight: the workspace's when the repository sits next to it (the command),
// else the copy under tests/data (a clone elsewhere); the two must be the same file.
fs::path ReferenceFlight() {
  const fs::path shared = "../shared/reference/rotorpy/hummingbird-wind-a.csv";
  const fs::path copy = "tests/data/rotorpy/hummingbird-wind-a.csv";
  if (fs::exists(shared)) {
    EXPECT_EQ(ReadFile(shared), ReadFile(copy)) << "tests/data/rotorpy is not the shared file";
    return shared;
  }
  return copy;
}

double WrapPi(double a) {
  return std::remainder(a, 2.0 * M_PI);
}

TEST_F(Replay, MatchesRotorPyFlightForFlight) {
  const fs::path reference = ReferenceFlight();
  const fs::path out = dir_ / "xcheck";
  const Result r = Run("replay scenarios/xcheck-hummingbird-wind.yaml --commands " +
                       reference.string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(ReadFile(out / "summary.json"));
  EXPECT_EQ(summary["exit_status"], "completed");
  EXPECT_EQ(summary["mode"], "replay");
  ASSERT_TRUE(fs::exists(out / "scenario.yaml"));

  const Table ref = ReadCsv(reference);
  const Table log = ReadCsv(out / "log.csv");
  ASSERT_EQ(ref.rows, 4001u);
  ASSERT_EQ(log.rows, ref.rows);

  // Largest difference per state over the whole flight, every sample.
  std::map<std::string, double> worst;
  auto note = [&](const std::string& name, double d) {
    worst[name] = std::max(worst[name], std::abs(d));
  };
  for (std::size_t k = 0; k < ref.rows; ++k) {
    ASSERT_NEAR(log["t"][k], ref["t"][k], 1e-12);
    const std::array<std::pair<const char*, const char*>, 13> same = {{{"x", "x"},
                                                                       {"y", "y"},
                                                                       {"z", "z"},
                                                                       {"vx", "vx"},
                                                                       {"vy", "vy"},
                                                                       {"vz", "vz"},
                                                                       {"p", "wx"},
                                                                       {"q", "wy"},
                                                                       {"r", "wz"},
                                                                       {"Omega1", "Omega1"},
                                                                       {"Omega2", "Omega2"},
                                                                       {"Omega3", "Omega3"},
                                                                       {"Omega4", "Omega4"}}};
    for (const auto& [ours, theirs] : same) note(ours, log[ours][k] - ref[theirs][k]);
    // The reference's body-to-world quaternion (x, y, z, w) as ZYX Euler angles.
    const double qx = ref["qx"][k], qy = ref["qy"][k], qz = ref["qz"][k], qw = ref["qw"][k];
    const double r11 = 1 - 2 * (qy * qy + qz * qz), r21 = 2 * (qx * qy + qw * qz);
    const double r31 = 2 * (qx * qz - qw * qy), r32 = 2 * (qy * qz + qw * qx);
    const double r33 = 1 - 2 * (qx * qx + qy * qy);
    note("phi", WrapPi(log["phi"][k] - std::atan2(r32, r33)));
    note("theta", WrapPi(log["theta"][k] - std::asin(std::clamp(-r31, -1.0, 1.0))));
    note("psi", WrapPi(log["psi"][k] - std::atan2(r21, r11)));
  }
  std::string report;
  char buffer[64];
  for (const auto& [name, d] : worst) {
    std::snprintf(buffer, sizeof buffer, " %s %.2e", name.c_str(), d);
    report += buffer;
  }
  RecordProperty("largest_differences", report);
  std::printf("largest differences to RotorPy:%s\n", report.c_str());

  // The bounds: position within 1e-3 m and attitude within 1e-3 rad at every sample.
  for (const char* c : {"x", "y", "z"}) EXPECT_LT(worst[c], 1e-3) << c << report;
  for (const char* c : {"phi", "theta", "psi"}) EXPECT_LT(worst[c], 1e-3) << c << report;
  // Every state at a bound a little above what the model reaches (docs/replay.md: position
  // 5e-8 m, velocity 2.4e-8 m/s, attitude 2e-9 rad, rates 7e-8 rad/s, rotor speeds 5e-5 rad/s, all
  // RK4's error at 1 ms), so that a change in any term of the model shows here.
  for (const char* c : {"x", "y", "z"}) EXPECT_LT(worst[c], 1e-6) << c << report;
  for (const char* c : {"vx", "vy", "vz"}) EXPECT_LT(worst[c], 1e-6) << c << report;
  for (const char* c : {"phi", "theta", "psi"}) EXPECT_LT(worst[c], 1e-7) << c << report;
  for (const char* c : {"p", "q", "r"}) EXPECT_LT(worst[c], 1e-6) << c << report;
  for (const char* c : {"Omega1", "Omega2", "Omega3", "Omega4"}) {
    EXPECT_LT(worst[c], 2e-4) << c << report;
  }
  // The flight goes somewhere: the check is not one of a vehicle at rest.
  EXPECT_GT(std::abs(ref["x"].back()) + std::abs(ref["y"].back()), 1.0);
}

TEST_F(Replay, TheWindIsTheScenarioDisturbanceAndActsThroughTheAerodynamics) {
  const fs::path reference = ReferenceFlight();
  const std::string base =
      "replay scenarios/xcheck-hummingbird-wind.yaml --set horizon_s=1 --commands " +
      reference.string();
  ASSERT_EQ(Run(base + " --out " + (dir_ / "wind").string()).exit_code, 0);
  ASSERT_EQ(
      Run(base + " --set disturbances.0.mean_wind_mps=[0,0,0] --out " + (dir_ / "calm").string())
          .exit_code,
      0);
  ASSERT_EQ(Run(base + " --set aero.enabled=false --out " + (dir_ / "noaero").string()).exit_code,
            0);
  const Table wind = ReadCsv(dir_ / "wind/log.csv"), calm = ReadCsv(dir_ / "calm/log.csv"),
              noaero = ReadCsv(dir_ / "noaero/log.csv");
  // The wind pushes the vehicle along itself (+x, -y) compared with still air; without the
  // aerodynamics the wind does nothing (its own linear drag is off in this scenario).
  EXPECT_GT(wind["x"].back() - calm["x"].back(), 0.05);
  EXPECT_LT(wind["y"].back() - calm["y"].back(), -0.01);
  EXPECT_GT(std::abs(wind["aero_fx"][500]), 0.0);
  EXPECT_EQ(noaero["aero_fx"][500], 0.0);
  EXPECT_EQ(noaero["ground_effect"][500], 1.0);
  EXPECT_TRUE(std::isnan(noaero["battery_voltage"][500]));
}

TEST_F(Replay, EachRowIsHeldUntilTheNextRowsTime) {
  // Without motor lag the rotors follow the command at once, so Omega_i at t_n is the command of
  // the last row at or before t_n. Columns in any order, other columns ignored.
  const fs::path commands = Write("hold.csv",
                                  "note,cmd2,t,cmd1,cmd4,cmd3\n"
                                  "a,401,0,400,403,402\n"
                                  "b,501,0.010,500,503,502\n"
                                  "c,601,0.0125,600,603,602\n"
                                  "d,0,0.02,0,0,0\n");
  const fs::path out = dir_ / "hold";
  const Result r =
      Run("replay scenarios/xcheck-hummingbird-wind.yaml --set plant.motor_lag=false "
          "--set horizon_s=0.02 --commands " +
          commands.string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Table log = ReadCsv(out / "log.csv");
  ASSERT_EQ(log.rows, 21u);
  for (std::size_t k = 0; k + 1 < log.rows; ++k) {
    const double expected = k < 10 ? 400.0 : (k < 13 ? 500.0 : 600.0);
    EXPECT_EQ(log["Omega1"][k], expected) << "t = " << log["t"][k];
    EXPECT_EQ(log["Omega3"][k], expected + 2.0) << "t = " << log["t"][k];
  }
}

TEST_F(Replay, BadCommandFileIsOneLineExitTwoAndNothingWritten) {
  struct Case {
    std::string name;
    std::string text;
    std::string fragment;
  };
  const std::vector<Case> cases = {
      {"no_cmd3.csv", "t,cmd1,cmd2,cmd4\n0,1,1,1\n4,1,1,1\n", "cmd3"},
      {"twice.csv", "t,cmd1,cmd2,cmd3,cmd4,cmd1\n0,1,1,1,1,1\n4,1,1,1,1,1\n", "twice"},
      {"decreasing.csv", "t,cmd1,cmd2,cmd3,cmd4\n0,1,1,1,1\n2,1,1,1,1\n1,1,1,1,1\n4,1,1,1,1\n",
       ":4: t:"},
      {"repeated.csv", "t,cmd1,cmd2,cmd3,cmd4\n0,1,1,1,1\n0,1,1,1,1\n4,1,1,1,1\n", ":3: t:"},
      {"nan_time.csv", "t,cmd1,cmd2,cmd3,cmd4\n0,1,1,1,1\nnan,1,1,1,1\n4,1,1,1,1\n", ":3: t:"},
      {"inf_cmd.csv", "t,cmd1,cmd2,cmd3,cmd4\n0,1,1,1,1\n1,1,inf,1,1\n4,1,1,1,1\n", ":3: cmd2:"},
      {"text_cmd.csv", "t,cmd1,cmd2,cmd3,cmd4\n0,1,1,1,1\n1,1,1,fast,1\n4,1,1,1,1\n", ":3: cmd3:"},
      {"short_row.csv", "t,cmd1,cmd2,cmd3,cmd4\n0,1,1,1,1\n1,1,1\n4,1,1,1,1\n", ":3:"},
      {"late_start.csv", "t,cmd1,cmd2,cmd3,cmd4\n0.5,1,1,1,1\n4,1,1,1,1\n", "start"},
      {"short.csv", "t,cmd1,cmd2,cmd3,cmd4\n0,1,1,1,1\n3.5,1,1,1,1\n", "horizon"},
      {"empty.csv", "", "empty"},
      {"header_only.csv", "t,cmd1,cmd2,cmd3,cmd4\n", "no command rows"},
  };
  for (const auto& c : cases) {
    const fs::path file = Write(c.name, c.text);
    const fs::path out = dir_ / "out";
    const Result r = Run("replay scenarios/xcheck-hummingbird-wind.yaml --commands " +
                         file.string() + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << c.name << "\n" << r.err;
    EXPECT_EQ(Lines(r.err), 1) << c.name << "\n" << r.err;
    EXPECT_NE(r.err.find(c.name), std::string::npos) << c.name << "\n" << r.err;
    EXPECT_NE(r.err.find(c.fragment), std::string::npos) << c.name << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.name;
  }
  // A missing file, a bad scenario override.
  const fs::path out = dir_ / "out";
  Result r = Run("replay scenarios/xcheck-hummingbird-wind.yaml --commands " +
                 (dir_ / "missing.csv").string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("missing.csv: cannot read"), std::string::npos) << r.err;
  const fs::path good = Write("good.csv", "t,cmd1,cmd2,cmd3,cmd4\n0,1,1,1,1\n4,1,1,1,1\n");
  r = Run("replay scenarios/xcheck-hummingbird-wind.yaml --set aero.no_such_key=1 --commands " +
          good.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no_such_key"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
