// Plugins through the CLI (issue 14): a plugin's controller, trajectory and disturbance work in
// every command like built-ins (list, describe, validate, simulate, analyze, run, sweep with
// threads, shards and MPI, merge, tune, report), the manifest records the plugin and --resume and
// merge refuse one that changed, and every kind of bad plugin is one line, exit 2, nothing written.
// The plugins are tests/plugins/ (test_plugin.cc and its variants).
#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.h"

namespace {

using rotorlab::cli_test::CliTest;
using rotorlab::cli_test::CountFiles;
using rotorlab::cli_test::Lines;
using rotorlab::cli_test::ReadFile;
using rotorlab::cli_test::Result;
namespace fs = std::filesystem;
using path = fs::path;

const std::string kPlugin = ROTORLAB_TEST_PLUGINS "/librotorlab_test_plugin.so";

class PluginCli : public CliTest {
 protected:
  // A scenario that uses all three plugin kinds.
  path PluginScenario() {
    return Write("line.yaml",
                 "name: line\n"
                 "horizon_s: 4\n"
                 "rates: {log_hz: 100}\n"
                 "initial: {start_on_path: true}\n"
                 "trajectory: {type: test_line, velocity_mps: [0.3, 0, 0]}\n"
                 "disturbances: [{type: test_push, start_s: 1, force_N: [0, 0.5, 0]}]\n"
                 "controller: {name: test_scaled_pd, gain_scale: 1.5}\n");
  }
  path PluginExperiment() {
    return Write("exp.yaml",
                 "name: plugin-exp\n"
                 "seeds: [1, 2]\n"
                 "set: [horizon_s=4, rates.log_hz=100]\n"
                 "scenarios: [{file: line.yaml}]\n"
                 "controllers: [test_scaled_pd, pd]\n");
  }
  Result RunWith(const std::string& args) { return Run("--plugin " + kPlugin + " " + args); }
  // A bad plugin: exit 2, one line on stderr naming `file` (and `reason`), no --out folder.
  void ExpectRefused(const std::string& env, const std::string& file, const std::string& reason) {
    const path out = dir_ / "never";
    const Result r = RunShell(env + " " + ROTORLAB_CLI + " --plugin " + file +
                              " simulate s0-nominal --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(Lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(reason), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
};

TEST_F(PluginCli, BadPluginsAreOneLineExitTwoAndWriteNothing) {
  ExpectRefused("", (dir_ / "missing.so").string(), "no such file");
  ExpectRefused("", Write("text.so", "not an ELF file\n").string(), "not a shared library");
  fs::create_directories(dir_ / "folder.so");
  ExpectRefused("", (dir_ / "folder.so").string(), "is a folder");
  ExpectRefused("", ROTORLAB_TEST_PLUGINS "/librotorlab_no_entry.so", "no entry point");
  ExpectRefused("", ROTORLAB_TEST_PLUGINS "/librotorlab_test_plugin_old_version.so",
                "built against rotorlab 0.0.1");
  ExpectRefused("ROTORLAB_TEST_PLUGIN_MODE=clash", kPlugin, "clashes with the built-in controller");
  ExpectRefused("ROTORLAB_TEST_PLUGIN_MODE=throw_factory", kPlugin,
                "its factory throws on its defaults: no controller today");
  ExpectRefused("ROTORLAB_TEST_PLUGIN_MODE=bad_defaults", kPlugin,
                "its defaults fail its declaration: gain_scale = 50");
  ExpectRefused("ROTORLAB_TEST_PLUGIN_MODE=throw_register", kPlugin, "refuses to register");
  ExpectRefused("ROTORLAB_TEST_PLUGIN_MODE=empty", kPlugin, "registers no controller");
  // The environment variable is checked the same way.
  const Result r = RunShell("ROTORLAB_PLUGIN_PATH=" + (dir_ / "missing.so").string() + " " +
                            ROTORLAB_CLI + " list");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing.so: plugin: no such file"), std::string::npos) << r.err;
}

TEST_F(PluginCli, ListDescribeAndValidateSeePluginKinds) {
  // --plugin after the subcommand too.
  Result r = Run("list --plugin " + kPlugin);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* kind : {"test_scaled_pd", "test_line", "test_push"}) {
    EXPECT_NE(r.out.find(kind), std::string::npos) << kind;
  }
  EXPECT_NE(r.out.find("[plugin: "), std::string::npos);
  // ROTORLAB_PLUGIN_PATH takes folders.
  r = RunShell(std::string("ROTORLAB_PLUGIN_PATH=/nonexistent-but-empty-entry::") +
               ROTORLAB_TEST_PLUGINS "/librotorlab_test_plugin.so " + ROTORLAB_CLI +
               " list controllers");
  EXPECT_EQ(r.exit_code, 2);  // the first entry does not exist
  r = RunShell(std::string("ROTORLAB_PLUGIN_PATH=") +
               ROTORLAB_TEST_PLUGINS "/librotorlab_test_plugin.so " + ROTORLAB_CLI +
               " list controllers");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("test_scaled_pd"), std::string::npos);

  r = RunWith("describe controller test_scaled_pd --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["name"], "test_scaled_pd");
  EXPECT_EQ(j["origin"].get<std::string>().find("librotorlab_test_plugin.so") != std::string::npos,
            true);
  ASSERT_EQ(j["parameters"].size(), 1u);
  EXPECT_EQ(j["parameters"][0]["key"], "gain_scale");
  EXPECT_EQ(j["parameters"][0]["default"], 1.0);
  EXPECT_EQ(j["parameters"][0]["valid"], "[0.1, 10]");
  r = RunWith("describe trajectory test_line");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("velocity_mps"), std::string::npos);

  const path scenario = PluginScenario();
  r = RunWith("validate " + scenario.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // The plugin's declaration checks its keys like a built-in's.
  r = RunWith("simulate " + scenario.string() + " --set controller.gain_scale=20 --out " +
              (dir_ / "bad").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("controller.gain_scale: 20 must be in [0.1, 10]"), std::string::npos)
      << r.err;
  r = RunWith("simulate " + scenario.string() + " --set trajectory.speed=1 --out " +
              (dir_ / "bad").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("valid keys for a test_line trajectory: type, start_m, velocity_mps"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
  // Without the plugin the names are unknown.
  r = Run("validate " + scenario.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown trajectory type 'test_line'"), std::string::npos) << r.err;
}

TEST_F(PluginCli, SimulateAndAnalyzeWithPluginKinds) {
  const path scenario = PluginScenario();
  const path out = dir_ / "sim";
  Result r = RunWith("simulate " + scenario.string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(ReadFile(out / "summary.json"));
  EXPECT_EQ(summary["controller"], "test_scaled_pd");
  EXPECT_EQ(summary["exit_status"], "completed");
  // It tracks the line: a small error under the plugin's push.
  EXPECT_LT(summary["metrics"]["rmse_pos_m"].get<double>(), 0.25);
  const std::string yaml = ReadFile(out / "scenario.yaml");
  EXPECT_NE(yaml.find("  type: test_line\n"), std::string::npos);
  EXPECT_NE(yaml.find("  gain_scale: 1.5\n"), std::string::npos);
  // The resolved scenario reads back (with the plugin) and reruns to the same log.
  r = RunWith("simulate " + (out / "scenario.yaml").string() + " --out " +
              (dir_ / "again").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadFile(out / "log.csv"), ReadFile(dir_ / "again" / "log.csv"));
  r = RunWith("analyze " + scenario.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("test_scaled_pd is nonlinear by design"), std::string::npos) << r.out;
}

TEST_F(PluginCli, RunResumeAndReportWithAPluginController) {
  PluginScenario();
  const path exp = PluginExperiment();
  const path out = dir_ / "run";
  Result r = RunWith("run " + exp.string() + " --jobs 2 --quiet --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(CountFiles(out / "runs", "result.json"), 4);
  const std::string csv = ReadFile(out / "metrics.csv");
  EXPECT_NE(csv.find(",test_scaled_pd,"), std::string::npos);
  const auto manifest = nlohmann::json::parse(ReadFile(out / "manifest.json"));
  ASSERT_EQ(manifest["plugins"].size(), 1u);
  EXPECT_NE(manifest["plugins"][0]["path"].get<std::string>().find("librotorlab_test_plugin.so"),
            std::string::npos);
  EXPECT_EQ(manifest["plugins"][0]["content_hash"].get<std::string>().size(), 16u);
  // The report draws the plugin's runs like any other.
  r = RunWith("report " + out.string() + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "report.html"));

  // --resume with the same plugin: nothing to rerun, the same metrics.
  r = RunWith("run " + exp.string() + " --resume --quiet --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadFile(out / "metrics.csv"), csv);
  // --resume with a changed build of the plugin (here: the same file with a byte more) is refused.
  const path changed = dir_ / "librotorlab_test_plugin.so";
  fs::copy_file(kPlugin, changed);
  std::ofstream(changed, std::ios::app) << '\n';
  const path out2 = dir_ / "run2";
  r = Run("--plugin " + changed.string() + " run " + exp.string() + " --quiet --out " +
          out2.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ofstream(changed, std::ios::app) << '\n';
  r = Run("--plugin " + changed.string() + " run " + exp.string() + " --resume --quiet --out " +
          out2.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("changed since the runs there were made"), std::string::npos) << r.err;
  // Without the plugin the experiment does not even load.
  r = Run("run " + exp.string() + " --resume --quiet --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
}

TEST_F(PluginCli, SweepShardsMergeMpiAndTuneWithAPluginController) {
  PluginScenario();
  const path exp = PluginExperiment();
  const std::string grid = " --seeds 2 --grid controller.gain_scale=0.8,1.2 --quiet ";
  // The plugin kind is the grid's subject: sweep over its own declared key.
  const std::string one = Write("one.yaml",
                                "name: plugin-one\n"
                                "seeds: [1]\n"
                                "set: [horizon_s=3, rates.log_hz=100]\n"
                                "scenarios: [{file: line.yaml}]\n"
                                "controllers: [test_scaled_pd]\n")
                              .string();
  Result r = RunWith("sweep " + one + grid + "--jobs 2 --out " + (dir_ / "whole").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* s : {"1/2", "2/2"}) {
    r = RunWith("sweep " + one + grid + "--shard " + s + " --out " +
                (dir_ / fmt::format("shard{}", s[0])).string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  r = RunWith("merge " + (dir_ / "shard1").string() + " " + (dir_ / "shard2").string() +
              " --quiet --out " + (dir_ / "merged").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadFile(dir_ / "merged" / "metrics.csv"), ReadFile(dir_ / "whole" / "metrics.csv"));
  // Under MPI every rank loads the plugin from its own command line.
  r = RunShell(std::string("timeout 120 ") + ROTORLAB_MPIEXEC +
                   " --allow-run-as-root --oversubscribe -np 2 " + ROTORLAB_CLI + " --plugin " +
                   kPlugin + " sweep " + one + grid + "--mpi --out " + (dir_ / "mpi").string(),
               "mpi");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadFile(dir_ / "mpi" / "metrics.csv"), ReadFile(dir_ / "whole" / "metrics.csv"));
  // Merging shards made with different builds of the plugin is refused.
  const path shard2 = dir_ / "shard2" / "manifest.json";
  auto m = nlohmann::json::parse(ReadFile(shard2));
  m["plugins"][0]["content_hash"] = "0000000000000000";
  std::ofstream(shard2) << m.dump(2);
  r = RunWith("merge " + (dir_ / "shard1").string() + " " + (dir_ / "shard2").string() +
              " --quiet --out " + (dir_ / "merged2").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("a plugin changed between the shards"), std::string::npos) << r.err;

  // tune searches the plugin's own key.
  r = RunWith("tune " + exp.string() +
              " --controller test_scaled_pd --param controller.gain_scale=0.5:3"
              " --objective 'mean(ise_pos)' --budget 10 --holdout 1 --quiet --out " +
              (dir_ / "tune").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "tune" / "tuned.yaml"));
  EXPECT_NE(ReadFile(dir_ / "tune" / "history.csv").find("controller.gain_scale"),
            std::string::npos);
}

}  // namespace
