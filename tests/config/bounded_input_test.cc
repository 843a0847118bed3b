// Issue 18 §4, bounded inputs: only regular files below the size limit are read (a FIFO, a device
// or a folder is named as what it is, at once), YAML nesting, tags and aliases are limited, a --set
// value is one scalar or flow collection, and echoed values are cut (docs/scenario-format.md
// "Limits").

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "rotorlab/config/command_reader.h"
#include "rotorlab/config/config_error.h"
#include "rotorlab/config/experiment_reader.h"
#include "rotorlab/config/read_text.h"
#include "rotorlab/config/scenario_reader.h"
#include "rotorlab/config/yaml_document.h"
#include "rotorlab/control/controller_registry.h"

namespace rotorlab {
namespace {

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ =
        fs::temp_directory_path() /
        fmt::format("rotorlab_bounded_{}_{}_{}", info->test_suite_name(), info->name(), ::getpid());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }
  fs::path Write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name, std::ios::binary) << text;
    return path_ / name;
  }

 private:
  fs::path path_;
};

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A reader that blocks on a FIFO would hang the test binary; SIGALRM ends it (a failure) instead.
class Deadline {
 public:
  explicit Deadline(unsigned seconds) { ::alarm(seconds); }
  ~Deadline() { ::alarm(0); }
};

constexpr std::string_view kScenario = "name: t\nhorizon_s: 1\n";

// ---------------------------------------------------------------- files that are not files

TEST(BoundedInput, FifoIsNamedAsOneAndNeverWaitedOn) {
  const TempDir dir;
  const fs::path fifo = dir.path() / "pipe.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const Deadline deadline(20);
  EXPECT_EQ(ErrorOf([&] { LoadScenarioFile(fifo); }),
            fifo.string() + ": cannot read: is a FIFO (named pipe), not a regular file");
  EXPECT_EQ(ErrorOf([&] { LoadExperimentFile(fifo); }),
            fifo.string() + ": cannot read: is a FIFO (named pipe), not a regular file");
  EXPECT_EQ(ErrorOf([&] { LoadRotorCommands(fifo, 1.0); }),
            fifo.string() + ": cannot read: is a FIFO (named pipe), not a regular file");
}

TEST(BoundedInput, DeviceIsNamedAsOne) {
  if (!fs::exists("/dev/zero")) GTEST_SKIP() << "no /dev/zero on this machine";
  EXPECT_EQ(ErrorOf([] { LoadScenarioFile("/dev/zero"); }),
            "/dev/zero: cannot read: is a character device, not a regular file");
}

TEST(BoundedInput, DirectoryIsNamedAsOneNotAsAnEmptyFile) {
  const TempDir dir;
  EXPECT_EQ(ErrorOf([&] { LoadScenarioFile(dir.path()); }),
            dir.path().string() + ": cannot read: is a directory, not a file");
  EXPECT_EQ(ErrorOf([&] { LoadExperimentFile(dir.path()); }),
            dir.path().string() + ": cannot read: is a directory, not a file");
}

TEST(BoundedInput, FileAboveTheSizeLimitIsRefusedUnread) {
  const TempDir dir;
  const fs::path big = dir.Write("big.yaml", "name: big\n");
  fs::resize_file(big, (std::uintmax_t{16} << 20) + 1);  // sparse: nothing is written
  EXPECT_EQ(ErrorOf([&] { LoadScenarioFile(big); }),
            big.string() + ": cannot read: is 16777217 bytes; the limit is 16 MiB");
}

// The experiment's entries read their files through the same check: `{file: /dev/zero}` used to
// grow memory until std::bad_alloc, a FIFO blocked for ever.
TEST(BoundedInput, ExperimentEntriesRefuseDevicesAndFifos) {
  const TempDir dir;
  const Deadline deadline(20);
  ASSERT_EQ(::mkfifo((dir.path() / "pipe.yaml").c_str(), 0600), 0);
  const fs::path exp =
      dir.Write("exp.yaml", "name: e\nscenarios:\n  - {file: pipe.yaml}\ncontrollers: [smc]\n");
  const std::string fifo_error = ErrorOf([&] { LoadExperimentFile(exp); });
  EXPECT_TRUE(Contains(fifo_error, "scenarios[0].file: cannot read scenario file '")) << fifo_error;
  EXPECT_TRUE(Contains(fifo_error, "is a FIFO (named pipe), not a regular file")) << fifo_error;

  // A folder used to read as an "empty scenario file".
  fs::create_directories(dir.path() / "folder.yaml");
  const fs::path exp_dir = dir.Write(
      "exp_dir.yaml", "name: e\nscenarios:\n  - {file: folder.yaml}\ncontrollers: [smc]\n");
  const std::string dir_error = ErrorOf([&] { LoadExperimentFile(exp_dir); });
  EXPECT_TRUE(Contains(dir_error, "folder.yaml': is a directory, not a file")) << dir_error;

  if (!fs::exists("/dev/zero")) GTEST_SKIP() << "no /dev/zero on this machine";
  const fs::path exp2 = dir.Write(
      "exp2.yaml", "name: e\nscenarios: [s1-paper]\ncontrollers:\n  - {file: /dev/zero}\n");
  EXPECT_EQ(ErrorOf([&] { LoadExperimentFile(exp2); }),
            exp2.string() +
                ":4: controllers[0].file: cannot read controller file '/dev/zero': is a character "
                "device, not a regular file");
  const fs::path exp3 =
      dir.Write("exp3.yaml", "name: e\nscenarios:\n  - {file: /dev/zero}\ncontrollers: [smc]\n");
  EXPECT_EQ(ErrorOf([&] { LoadExperimentFile(exp3); }),
            exp3.string() +
                ":3: scenarios[0].file: cannot read scenario file '/dev/zero': is a character "
                "device, not a regular file");
}

// ---------------------------------------------------------------- YAML structure

std::string Nested(int depth) {
  return "name: deep\nextra: " + std::string(static_cast<std::size_t>(depth), '[') +
         std::string(static_cast<std::size_t>(depth), ']') + "\n";
}

// yaml-cpp's own guard (500 levels) said only "YAML syntax error: bad file".
TEST(BoundedInput, DeepNestingSaysSoBeforeYamlCppRecurses) {
  for (const int depth : {64, 10000, 1000000}) {
    const std::string error = ErrorOf([&] { ParseScenario(Nested(depth), "deep.yaml"); });
    EXPECT_TRUE(Contains(error, "deep.yaml:2: extra")) << depth << ": " << error.substr(0, 200);
    EXPECT_TRUE(Contains(error, "nested deeper than 64 levels of mappings and lists (the limit)"))
        << depth << ": " << error.substr(0, 200);
  }
  // 63 lists under the top-level mapping are 64 levels: within the limit, so the reader (not the
  // limit) refuses the unknown key.
  const std::string ok = ErrorOf([&] { ParseScenario(Nested(63), "deep.yaml"); });
  EXPECT_TRUE(Contains(ok, "extra: unknown key")) << ok;

  // Block nesting counts the same, in every reader.
  std::string block = "name: e\n";
  for (int i = 0; i < 100; ++i) block += std::string(static_cast<std::size_t>(2 * i), ' ') + "a:\n";
  const std::string error = ErrorOf([&] { ParseExperiment(block, "exp.yaml", "."); });
  // The mapping at depth d starts on line d + 1: the 65th is the first too deep.
  EXPECT_TRUE(Contains(error, "exp.yaml:66: a.a.a.")) << error;
  EXPECT_TRUE(Contains(error, "nested deeper than 64 levels")) << error;
}

TEST(BoundedInput, TagsOutsideTheCoreSchemaAreRefused) {
  EXPECT_EQ(ErrorOf([] { ParseScenario("name: t\nhorizon_s: !foo 10\n", "t.yaml"); }),
            "t.yaml:2: horizon_s: tag '!foo' is not supported (only the YAML core schema's: "
            "!!str, !!int, !!float, !!bool, !!null, !!seq, !!map)");
  EXPECT_TRUE(
      Contains(ErrorOf([] { ParseScenario("name: t\nairframe: !!python/object {}\n", "t.yaml"); }),
               "t.yaml:2: airframe: tag 'tag:yaml.org,2002:python/object' is not supported"));
  // Core tags are fine.
  EXPECT_EQ(ParseScenario("name: !!str t\nhorizon_s: !!float 10\n", "t.yaml").horizon_s, 10.0);
}

TEST(BoundedInput, AliasToAnEnclosingNodeIsACycle) {
  EXPECT_EQ(ErrorOf([] { ParseScenario("name: t\nextra: &x [1, *x]\n", "t.yaml"); }),
            "t.yaml:2: extra[1]: the alias refers to the node that contains it (anchored on line "
            "2): a cycle");
}

// A scenario whose x and y gains are one anchored mapping.
constexpr std::string_view kAliased =
    "name: t\nhorizon_s: 1\ncontroller:\n  name: smc\n  x: &axis {lambda: 1.5, k: 2.5}\n  y: "
    "*axis\n";

int Count(const std::string& text, const std::string& part) {
  int n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST(BoundedInput, AliasesReadAsCopiesButSetCannotWriteThroughThem) {
  // Both places hold the anchored values; an override elsewhere leaves them so.
  const std::string read = DumpScenarioYaml(ParseScenario(kAliased, "t.yaml"));
  EXPECT_EQ(Count(read, "lambda: 1.5"), 2) << read;
  const std::string z = DumpScenarioYaml(ParseScenario(kAliased, "t.yaml", {"controller.z.k=4"}));
  EXPECT_EQ(Count(z, "lambda: 1.5"), 2) << z;
  EXPECT_EQ(Count(z, "k: 4"), 1) << z;
  // --set on either place would change both (yaml-cpp shares the node): refused, with both lines.
  EXPECT_EQ(ErrorOf([] { ParseScenario(kAliased, "t.yaml", {"controller.y.k=9"}); }),
            "--set: controller.y.k: 'controller.y' is shared through a YAML alias (an alias on "
            "line 6 of t.yaml to the anchor on line 5); --set would change every copy: write the "
            "value out in the file instead of the alias");
  EXPECT_EQ(ErrorOf([] { ParseScenario(kAliased, "t.yaml", {"controller.x.k=9"}); }),
            "--set: controller.x.k: 'controller.x' is shared through a YAML alias (anchored on "
            "line 5 of t.yaml); --set would change every copy: write the value out in the file "
            "instead of the alias");
  EXPECT_TRUE(Contains(
      ErrorOf([] { ParseScenario(kAliased, "t.yaml", {"controller.y={lambda: 1, k: 9}"}); }),
      "'controller.y' is shared through a YAML alias"));
  // Replacing the section that holds both places changes no shared node.
  const std::string replaced = DumpScenarioYaml(
      ParseScenario(kAliased, "t.yaml", {"controller={name: smc, x: {lambda: 3.5}}"}));
  EXPECT_EQ(Count(replaced, "lambda: 3.5"), 1) << replaced;
  EXPECT_EQ(Count(replaced, "lambda: 1.5"), 0) << replaced;
}

// ---------------------------------------------------------------- --set values

TEST(BoundedInput, SetValueIsOneScalarOrFlowCollection) {
  const std::string base(kScenario);
  auto error = [&](const std::string& spec) {
    return ErrorOf([&] { ParseScenario(base, "t.yaml", {spec}); });
  };
  EXPECT_EQ(error("horizon_s=3\n---\n7"),
            "--set: horizon_s: the value holds more than one YAML document ('---'); a --set "
            "value is one YAML scalar or flow collection");
  EXPECT_EQ(error("controller=name: pd"),
            "--set: controller: a --set value is one YAML scalar or flow collection; write the "
            "mapping in flow style: {a: 1, b: 2}");
  EXPECT_EQ(error("controller.position_p=- 1\n- 2\n- 3"),
            "--set: controller.position_p: a --set value is one YAML scalar or flow collection; "
            "write the list in flow style: [1, 2]");
  EXPECT_EQ(error("airframe={preset: paper, preset: crazyflie}"),
            "--set: airframe.preset: duplicate key");
  EXPECT_EQ(error("controller={name: &n pd}"),
            "--set: controller.name: a --set value holds no anchors (&name)");
  EXPECT_EQ(error("horizon_s=!foo 3"),
            "--set: horizon_s: tag '!foo' is not supported (only the YAML core schema's: !!str, "
            "!!int, !!float, !!bool, !!null, !!seq, !!map)");
  EXPECT_TRUE(error("horizon_s=[")
                  .starts_with("--set: horizon_s: YAML syntax error in the "
                               "value: "))
      << error("horizon_s=[");
  // Still fine: a scalar, a flow collection, a document marker before one value.
  EXPECT_EQ(ParseScenario(base, "t.yaml", {"horizon_s=--- 3"}).horizon_s, 3.0);
  EXPECT_EQ(ParseScenario(base, "t.yaml", {"controller={name: pd}"}).controller.name(), "pd");
}

// The experiment reader checks its `set:` entries with the same rules, at their own line.
TEST(BoundedInput, ExperimentSetEntriesFollowTheSameRules) {
  const std::string text =
      "name: e\nset: [\"horizon_s=3\\n---\\n7\"]\nscenarios: [s1-paper]\ncontrollers: [smc]\n";
  EXPECT_EQ(ErrorOf([&] { ParseExperiment(text, "exp.yaml", "."); }),
            "exp.yaml:2: set[0]: 'horizon_s=3\\n---\\n7': the value holds more than one YAML "
            "document ('---'); a --set value is one YAML scalar or flow collection");
}

// ---------------------------------------------------------------- echoed values

TEST(BoundedInput, EchoedValuesAreCutTo80Characters) {
  EXPECT_EQ(EchoValue("short"), "short");
  EXPECT_EQ(EchoValue("a\nb\tc"), "a\\nb\\tc");
  EXPECT_EQ(EchoValue(std::string(200, 'x')), std::string(80, 'x') + "... (200 bytes)");
  // A multi-byte character is never cut in half.
  const std::string greek = std::string(79, 'x') + "\xce\xbb\xce\xbb";
  EXPECT_EQ(EchoValue(greek), std::string(79, 'x') + "\xce\xbb... (83 bytes)");

  // A 200-MB value used to be echoed whole into one stderr line.
  const std::string huge(200u << 20, 'z');
  const std::string error =
      ErrorOf([&] { ParseScenario("name: t\ncontroller: " + huge + "\n", "t.yaml"); });
  EXPECT_LT(error.size(), 400u) << error.substr(0, 400);
  EXPECT_TRUE(Contains(error, std::string(80, 'z') + "... (209715200 bytes)")) << error;
}

// `file:` pointing at a text that is not YAML (say /etc/passwd) used to print all of it.
TEST(BoundedInput, ForeignFileIsNotPrinted) {
  const TempDir dir;
  std::string passwd;
  for (int i = 0; i < 50; ++i) {
    passwd += fmt::format("user{}:x:{}:{}:User {}:/home/user{}:/bin/bash\n", i, i, i, i, i);
  }
  dir.Write("passwd", passwd);
  const fs::path exp =
      dir.Write("exp.yaml", "name: e\nscenarios:\n  - {file: passwd}\ncontrollers: [smc]\n");
  const std::string error = ErrorOf([&] {
    ExperimentLoadOptions options;
    LoadExperimentFile(exp, options);
  });
  ASSERT_FALSE(error.empty());
  EXPECT_LT(error.size(), 400u) << error;
  EXPECT_FALSE(Contains(error, "user49")) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
}

// The limits are contracts: docs/scenario-format.md "Limits" states the values the code holds.
TEST(BoundedInput, LimitsAreTheDocumentedOnes) {
  std::ifstream in("docs/scenario-format.md");
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  ASSERT_FALSE(doc.empty());
  EXPECT_TRUE(Contains(
      doc, fmt::format("| file size | {} for YAML files, {} for a",
                       config_internal::FormatByteLimit(config_internal::kMaxYamlFileBytes),
                       config_internal::FormatByteLimit(config_internal::kMaxCommandFileBytes))));
  EXPECT_TRUE(Contains(doc, fmt::format("| nesting | {} levels of mappings and lists",
                                        config_internal::kMaxYamlDepth)));
  EXPECT_TRUE(Contains(doc, fmt::format("| echoed values | {} characters |", kMaxEchoChars)));
}

}  // namespace
}  // namespace rotorlab
