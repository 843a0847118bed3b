// io/output_folder.h: the lock, the mark and its journal, foreign folders, --overwrite removing
// only the journal's files, the inputs, the stale temporaries; and the checked result.json of
// io/run_record_reader.h.
#include "rotorlab/io/output_folder.h"

#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "rotorlab/io/experiment_writer.h"
#include "rotorlab/io/file_writer.h"
#include "rotorlab/io/run_record_reader.h"
#include "rotorlab/metrics/run_metrics.h"

namespace rotorlab::io {
namespace {

namespace fs = std::filesystem;

class OutputFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("rotorlab-folder-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static FolderRequest Experiment(bool overwrite = false, bool resume = false) {
    FolderRequest r;
    r.kind = "experiment";
    r.config_hash = "abc";
    r.overwrite = overwrite;
    r.resume = resume;
    r.resumable = true;
    return r;
  }
  static std::string Refusal(const fs::path& dir, const FolderRequest& request) {
    try {
      OutputFolder::Open(dir, request);
    } catch (const FolderRefused& e) {
      return e.what();
    }
    return "(not refused)";
  }
  static void Touch(const fs::path& p, const std::string& text = "x") {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
  }

  fs::path dir_;
};

TEST_F(OutputFolderTest, JournalListsTheAtomicWritesAndOverwriteRemovesOnlyThose) {
  const fs::path out = dir_ / "out";
  {
    const auto folder = OutputFolder::Open(out, Experiment());
    WriteFileAtomic(out / "manifest.json", "{}\n");
    fs::create_directories(out / "runs" / "a");
    WriteFileAtomic(out / "runs" / "a" / "result.json", "{}\n");
  }
  WriteFileAtomic(out / "stray.txt", "not recorded: no folder open\n");
  {
    const auto folder = OutputFolder::Open(out, Experiment(false, true));
    WriteFileAtomic(out / "runs" / "a" / "result.json", "{}\n");
    folder->NoteWritten(out / "figures" / "plot.png");  // made by another program
    Touch(out / "figures" / "plot.png");
  }
  EXPECT_EQ(OutputFolder::ReadJournal(out),
            (std::vector<std::string>{"manifest.json", "runs/a/result.json", "figures/plot.png"}));
  // A file the user put into the folder afterwards is not rotorlab's: --overwrite keeps it (and
  // the folder holding it), removes the rest and the folders that leaves empty.
  Touch(out / "runs" / "notes.txt");
  {
    const auto folder = OutputFolder::Open(out, Experiment(true));
    EXPECT_TRUE(OutputFolder::ReadJournal(out).empty());
  }
  EXPECT_TRUE(fs::exists(out / "runs" / "notes.txt"));
  EXPECT_TRUE(fs::exists(out / "stray.txt"));
  EXPECT_FALSE(fs::exists(out / "runs" / "a"));
  EXPECT_FALSE(fs::exists(out / "figures"));
  EXPECT_FALSE(fs::exists(out / "manifest.json"));
}

TEST_F(OutputFolderTest, ForeignOrLegacyFoldersAreRefusedWithOrWithoutOverwrite) {
  const fs::path user = dir_ / "user";
  Touch(user / "report.html");
  Touch(user / "runs" / "2024" / "flight1.csv");
  for (const bool overwrite : {false, true}) {
    const std::string why = Refusal(user, Experiment(overwrite));
    EXPECT_NE(why.find("'report.html' and 1 more"), std::string::npos) << why;
    EXPECT_FALSE(fs::exists(user / ".rotorlab")) << "nothing created in a refused folder";
  }
  Touch(user / "manifest.json", "{\"name\": \"My PWA\"}");
  const std::string legacy = Refusal(user, Experiment(true));
  EXPECT_NE(legacy.find("manifest.json but no rotorlab mark"), std::string::npos) << legacy;
  EXPECT_TRUE(fs::exists(user / "runs" / "2024" / "flight1.csv"));
  EXPECT_TRUE(fs::exists(user / "report.html"));
}

TEST_F(OutputFolderTest, KindsResumeAndOverwriteRules) {
  const fs::path out = dir_ / "out";
  OutputFolder::Open(out, Experiment());
  EXPECT_NE(Refusal(out, Experiment()).find("--resume to complete it"), std::string::npos);
  EXPECT_NE(Refusal(out, Experiment(true, true)).find("exclude each other"), std::string::npos);
  FolderRequest other = Experiment(false, true);
  other.config_hash = "def";
  EXPECT_NE(Refusal(out, other).find("config hash abc, this one is def"), std::string::npos);
  FolderRequest simulate;
  simulate.kind = "simulate";
  simulate.replace_same_kind = true;
  simulate.overwrite_flag.clear();
  EXPECT_NE(Refusal(out, simulate).find("holds an experiment"), std::string::npos);
  FolderRequest report;
  report.kind = "report";
  report.add_to = {"experiment", "merge"};
  EXPECT_NO_THROW(OutputFolder::Open(out, report));
  EXPECT_NE(Refusal(dir_ / "nowhere", report).find("not a folder"), std::string::npos);
  const fs::path run = dir_ / "run";
  OutputFolder::Open(run, simulate);
  EXPECT_NO_THROW(OutputFolder::Open(run, simulate));  // a run replaces the run before it
  EXPECT_NE(Refusal(run, report).find("report writes only into the folder of an experiment"),
            std::string::npos);
}

TEST_F(OutputFolderTest, ASecondWriterIsRefusedNamingThePid) {
  const fs::path out = dir_ / "out";
  const auto held = OutputFolder::Open(out, Experiment());
  // Another process: the lock is per open file, so a child opening it is refused at once.
  const pid_t child = fork();
  if (child == 0) {
    try {
      OutputFolder::Open(out, Experiment(false, true));
      _exit(3);
    } catch (const FolderRefused& e) {
      const std::string why = e.what();
      _exit(why.find("pid " + std::to_string(::getppid())) != std::string::npos ? 0 : 4);
    } catch (...) {
      _exit(5);
    }
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "3: not refused, 4: no pid in the message";
  // In this process too (another open of the lock file).
  EXPECT_NE(Refusal(out, Experiment(false, true)).find("in use by another rotorlab command"),
            std::string::npos);
}

TEST_F(OutputFolderTest, StaleTemporariesGoWhenTheLockIsTaken) {
  const fs::path out = dir_ / "out";
  OutputFolder::Open(out, Experiment());
  Touch(out / "runs" / "a" / "log.csv.tmp-4242-0");
  Touch(out / ".figures.tmp-4242" / "f.png");
  Touch(out / "runs" / "a" / "log.csv.tmp-notmine");  // not a rotorlab temporary's name
  const auto folder = OutputFolder::Open(out, Experiment(false, true));
  EXPECT_FALSE(fs::exists(out / "runs" / "a" / "log.csv.tmp-4242-0"));
  EXPECT_FALSE(fs::exists(out / ".figures.tmp-4242"));
  EXPECT_TRUE(fs::exists(out / "runs" / "a" / "log.csv.tmp-notmine"));
  EXPECT_EQ(folder->removed_temporaries().size(), 2u);
}

TEST_F(OutputFolderTest, NeverAnInputsFolder) {
  const fs::path out = dir_ / "out";
  OutputFolder::Open(out, Experiment());
  Touch(out / "experiment.yaml");
  FolderRequest r = Experiment(true);
  r.inputs = {out / "experiment.yaml"};
  EXPECT_NE(Refusal(out, r).find("is one of this command's inputs"), std::string::npos);
  r.inputs = {out};
  EXPECT_NE(Refusal(out / "runs" / "q", r).find("lies inside"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "experiment.yaml"));
}

RunRecord Record() {
  RunRecord r;
  r.index = 3;
  r.scenario = "S1";
  r.controller = "smc";
  r.seed = 7;
  r.end_time_s = 10.0;
  for (const MetricInfo& m : MetricTable()) r.metrics.push_back({m.name, 0.25});
  return r;
}

TEST(RunResultCheck, MissingTruncatedEditedOrForeignResultsAreNamed) {
  const fs::path dir = fs::temp_directory_path() / ("rotorlab-result-" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "result.json";
  const std::string good = FormatJson(RunResultJson(Record(), "abc"));
  WriteFileAtomic(file, good);
  CheckedRunResult ok = ReadRunResult(file, "abc");
  ASSERT_TRUE(ok.record) << ok.problem;
  EXPECT_EQ(ok.record->seed, 7u);
  EXPECT_NE(ReadRunResult(file, "def").problem.find("from another configuration"),
            std::string::npos);
  WriteFileAtomic(file, good.substr(0, good.size() / 2));
  EXPECT_NE(ReadRunResult(file, "abc").problem.find("truncated"), std::string::npos);
  std::string edited = good;
  edited.replace(edited.find("\"seed\": 7"), 9, "\"seed\": 8");
  WriteFileAtomic(file, edited);
  EXPECT_NE(ReadRunResult(file, "abc").problem.find("edited"), std::string::npos);
  WriteFileAtomic(file, FormatJson(RunRecordToJson(Record())));  // no checksum: an older rotorlab
  EXPECT_NE(ReadRunResult(file, "abc").problem.find("no checksum"), std::string::npos);
  fs::remove(file);
  EXPECT_FALSE(ReadRunResult(file, "abc").record);
  fs::remove_all(dir);
}

TEST(RecordedFileCheck, RowsAndChecksum) {
  const std::string csv = "index,a\n0,1\n1,2\n";
  const nlohmann::json manifest = {{"files", ResultFilesJson(csv, "{}\n", "# md\n")}};
  EXPECT_EQ(manifest["files"]["metrics.csv"]["rows"], 2);
  EXPECT_EQ(CheckRecordedFile(manifest, "metrics.csv", csv), "");
  EXPECT_NE(CheckRecordedFile(manifest, "metrics.csv", "index,a\n0,1\n").find("1 data rows"),
            std::string::npos);
  EXPECT_NE(CheckRecordedFile(manifest, "summary.md", "# m\n").find("edited"), std::string::npos);
  EXPECT_NE(CheckRecordedFile(nlohmann::json::object(), "summary.md", "").find("no checksum"),
            std::string::npos);
  EXPECT_EQ(CsvDataRows("h\n1\n2"), 2u);
}

}  // namespace
}  // namespace rotorlab::io
