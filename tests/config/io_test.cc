// io: atomic file writes, the log CSV and the JSON helpers.

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "rotorlab/core/sim_log.h"
#include "rotorlab/io/csv_writer.h"
#include "rotorlab/io/file_writer.h"

namespace rotorlab::io {
namespace {

namespace fs = std::filesystem;

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A fresh directory per test, removed afterwards.
class IoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           fmt::format("rotorlab_io_test_{}_{}", static_cast<long>(::getpid()), info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Names in the directory, to check that no temporary file is left behind.
  std::vector<std::string> Entries() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir_)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }

  fs::path dir_;
};

// ---------------------------------------------------------------- atomic writes

TEST_F(IoTest, WriteFileAtomicCreatesAndReplaces) {
  const fs::path target = dir_ / "out.txt";
  WriteFileAtomic(target, "first\n");
  EXPECT_EQ(ReadFile(target), "first\n");
  WriteFileAtomic(target, std::string("second\0binary", 13));
  EXPECT_EQ(ReadFile(target), std::string("second\0binary", 13));
  WriteFileAtomic(target, "");
  EXPECT_EQ(ReadFile(target), "");
  EXPECT_EQ(Entries(), std::vector<std::string>{"out.txt"});
}

TEST_F(IoTest, UncommittedWriterLeavesTargetAndNoTemp) {
  const fs::path target = dir_ / "keep.txt";
  WriteFileAtomic(target, "old");
  {
    AtomicFileWriter writer(target);
    writer.stream() << "new content that must not appear";
    EXPECT_EQ(writer.temp_path().parent_path(), target.parent_path());
    EXPECT_TRUE(fs::exists(writer.temp_path()));
    EXPECT_EQ(ReadFile(target), "old");  // nothing visible before Commit()
  }
  EXPECT_EQ(ReadFile(target), "old");
  EXPECT_EQ(Entries(), std::vector<std::string>{"keep.txt"});
}

TEST_F(IoTest, WriterCommitsStreamedContent) {
  const fs::path target = dir_ / "big.txt";
  AtomicFileWriter writer(target);
  std::string expected;
  for (int i = 0; i < 10000; ++i) {
    writer.stream() << i << '\n';
    expected += fmt::format("{}\n", i);
  }
  EXPECT_FALSE(fs::exists(target));
  writer.Commit();
  EXPECT_EQ(ReadFile(target), expected);
  EXPECT_EQ(Entries(), std::vector<std::string>{"big.txt"});
  EXPECT_THROW(writer.Commit(), std::logic_error);
}

TEST_F(IoTest, FailedStreamDoesNotReplaceTarget) {
  const fs::path target = dir_ / "keep.txt";
  WriteFileAtomic(target, "old");
  AtomicFileWriter writer(target);
  writer.stream() << "partial";
  writer.stream().setstate(std::ios::badbit);  // as a failed write() would
  try {
    writer.Commit();
    FAIL() << "Commit() accepted a failed stream";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(ReadFile(target), "old");
  EXPECT_EQ(Entries(), std::vector<std::string>{"keep.txt"});
}

TEST_F(IoTest, FailedRenameRemovesTempAndNamesPath) {
  // A non-empty directory cannot be replaced by a file: the rename fails.
  const fs::path target = dir_ / "occupied";
  fs::create_directories(target / "inside");
  try {
    WriteFileAtomic(target, "data");
    FAIL() << "rename over a directory succeeded";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(target.string()), std::string::npos) << what;
    EXPECT_NE(what.find("Is a directory"), std::string::npos) << what;
  }
  EXPECT_TRUE(fs::is_directory(target / "inside"));
  EXPECT_EQ(Entries(), std::vector<std::string>{"occupied"});
}

TEST_F(IoTest, MissingDirectoryThrowsAndCreatesNothing) {
  const fs::path target = dir_ / "no_such_dir" / "out.txt";
  try {
    WriteFileAtomic(target, "data");
    FAIL();
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(target.string()), std::string::npos) << what;
    EXPECT_NE(what.find("No such file or directory"), std::string::npos) << what;
  }
  EXPECT_TRUE(Entries().empty());
}

// ---------------------------------------------------------------- log CSV

const std::string kHeader =
    "t,x,y,z,vx,vy,vz,phi,theta,psi,p,q,r,x_ref,y_ref,z_ref,vx_ref,vy_ref,vz_ref,"
    "ax_ref,ay_ref,az_ref,psi_ref,U1,U2,U3,U4,Omega1,Omega2,Omega3,Omega4,"
    "d_x,d_y,d_z,d_phi,d_theta,d_psi,dhat_x,dhat_y,dhat_z,dhat_phi,dhat_theta,dhat_psi,"
    "x_hat,y_hat,z_hat,vx_hat,vy_hat,vz_hat,gps_x,gps_y,gps_z,saturated,"
    "aero_fx,aero_fy,aero_fz,aero_mx,aero_my,aero_mz,ground_effect,battery_voltage,battery_soc\n";

// Splits one CSV line into fields.
std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

SimLog TinyLog() {
  SimLog log(4);
  EXPECT_TRUE(log.BeginRow());
  for (std::size_t c = 0; c < kLogColumnCount; ++c) {
    log.Set(static_cast<LogColumn>(c), 0.25 * static_cast<double>(c));
  }
  EXPECT_TRUE(log.BeginRow());
  for (std::size_t c = 0; c < kLogColumnCount; ++c) log.Set(static_cast<LogColumn>(c), 0.0);
  log.Set(LogColumn::kT, 0.001);
  log.Set(LogColumn::kX, 0.1);
  log.Set(LogColumn::kY, -0.0);
  log.Set(LogColumn::kZ, 1.0 / 3.0);
  log.Set(LogColumn::kVx, 1e-300);
  log.Set(LogColumn::kVy, 2.5e10);
  log.Set(LogColumn::kVz, -123.456);
  log.Set(LogColumn::kPhi, std::numeric_limits<double>::quiet_NaN());
  log.Set(LogColumn::kTheta, 5e-324);
  log.Set(LogColumn::kSaturated, 1.0);
  return log;
}

TEST(LogCsv, HeaderAndRowsExact) {
  const SimLog log = TinyLog();
  std::ostringstream out;
  WriteLogCsv(log, out);
  const std::string expected =
      kHeader +
      "0,0.25,0.5,0.75,1,1.25,1.5,1.75,2,2.25,2.5,2.75,3,3.25,3.5,3.75,4,4.25,4.5,4.75,5,5.25,"
      "5.5,5.75,6,6.25,6.5,6.75,7,7.25,7.5,7.75,8,8.25,8.5,8.75,9,9.25,9.5,9.75,10,10.25,10.5,"
      "10.75,11,11.25,11.5,11.75,12,12.25,12.5,12.75,13,13.25,13.5,13.75,14,14.25,14.5,14.75,"
      "15,15.25\n"
      "0.001,0.1,-0,0.3333333333333333,1e-300,25000000000,-123.456,nan,5e-324,"
      "0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,1,"
      "0,0,0,0,0,0,0,0,0\n";
  EXPECT_EQ(out.str(), expected);
}

TEST(LogCsv, HeaderFollowsTheColumnTable) {
  std::string header;
  for (const auto& column : LogColumnTable()) {
    if (!header.empty()) header += ',';
    header += column.name;
  }
  header += '\n';
  EXPECT_EQ(header, kHeader);
}

TEST(LogCsv, EmptyLogIsHeaderOnly) {
  std::ostringstream out;
  WriteLogCsv(SimLog(10), out);
  EXPECT_EQ(out.str(), kHeader);
}

// Every number reads back to the identical double.
TEST(LogCsv, NumbersRoundTripExactly) {
  SimLog log(200);
  std::vector<double> values;
  double v = 0.1;
  for (int row = 0; row < 200; ++row) {
    ASSERT_TRUE(log.BeginRow());
    for (std::size_t c = 0; c < kLogColumnCount; ++c) {
      v = v * 1.7320508075688772 + 1e-3 * static_cast<double>(c);
      if (v > 1e6) v = v * 1e-9 - 0.5;
      log.Set(static_cast<LogColumn>(c), v);
      values.push_back(v);
    }
  }
  std::ostringstream out;
  WriteLogCsv(log, out);
  std::istringstream in(out.str());
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  std::size_t i = 0;
  while (std::getline(in, line)) {
    ASSERT_EQ(line.find(' '), std::string::npos);
    const auto fields = Fields(line);
    ASSERT_EQ(fields.size(), kLogColumnCount);
    for (const auto& f : fields) {
      ASSERT_LT(i, values.size());
      EXPECT_EQ(std::strtod(f.c_str(), nullptr), values[i]) << f;
      ++i;
    }
  }
  EXPECT_EQ(i, values.size());
}

TEST_F(IoTest, LogCsvFileMatchesStreamAndIsReproducible) {
  const SimLog log = TinyLog();
  std::ostringstream out;
  WriteLogCsv(log, out);
  WriteLogCsv(log, dir_ / "log.csv");
  EXPECT_EQ(ReadFile(dir_ / "log.csv"), out.str());
  WriteLogCsv(log, dir_ / "log.csv");
  EXPECT_EQ(ReadFile(dir_ / "log.csv"), out.str());
  EXPECT_EQ(Entries(), std::vector<std::string>{"log.csv"});
}

// ---------------------------------------------------------------- JSON

TEST_F(IoTest, JsonIsIndentedWithTrailingNewlineAndReadsBack) {
  nlohmann::json j;
  j["b"] = 0.1;
  j["a"] = {1, 2};
  j["name"] = "s1";
  EXPECT_EQ(FormatJson(j),
            "{\n  \"a\": [\n    1,\n    2\n  ],\n  \"b\": 0.1,\n  \"name\": \"s1\"\n}\n");
  WriteJsonAtomic(dir_ / "summary.json", j);
  EXPECT_EQ(ReadFile(dir_ / "summary.json"), FormatJson(j));
  EXPECT_EQ(ReadJsonFile(dir_ / "summary.json"), j);
  EXPECT_EQ(Entries(), std::vector<std::string>{"summary.json"});
}

TEST_F(IoTest, ReadJsonFileErrorsNameThePath) {
  try {
    ReadJsonFile(dir_ / "missing.json");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.json: cannot read: No such file"),
              std::string::npos)
        << e.what();
  }
  WriteFileAtomic(dir_ / "bad.json", "{\"a\": ");
  try {
    ReadJsonFile(dir_ / "bad.json");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json: invalid JSON"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rotorlab::io
