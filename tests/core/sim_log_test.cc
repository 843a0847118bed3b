#include "rotorlab/core/sim_log.h"

#include <gtest/gtest.h>

#include <set>
#include <span>
#include <string>
#include <vector>

namespace rotorlab {
namespace {

TEST(SimLog, ColumnNamesAreUniqueAndNonEmpty) {
  std::set<std::string> names;
  for (const auto& c : LogColumnTable()) {
    EXPECT_FALSE(c.name.empty());
    EXPECT_FALSE(c.unit.empty());
    EXPECT_TRUE(names.insert(std::string(c.name)).second) << c.name;
  }
  EXPECT_EQ(ColumnName(LogColumn::kT), "t");
  EXPECT_EQ(ColumnName(LogColumn::kDPsi), "d_psi");
}

TEST(SimLog, FixedCapacity) {
  SimLog log(2);
  ASSERT_TRUE(log.BeginRow());
  log.Set(LogColumn::kX, 1.5);
  ASSERT_TRUE(log.BeginRow());
  log.Set(LogColumn::kX, 2.5);
  EXPECT_FALSE(log.BeginRow());
  EXPECT_EQ(log.rows(), 2u);
  EXPECT_EQ(log.at(1, LogColumn::kX), 2.5);
  const auto col = log.column(LogColumn::kX);
  ASSERT_EQ(col.size(), 2u);
  EXPECT_EQ(col[0], 1.5);
}

// AppendRows (whole blocks streamed, partial ones stored) holds exactly what BeginRow and Set would
// write, up to the capacity, which needs not be a whole number of blocks.
TEST(SimLog, AppendRowsEqualsRowByRow) {
  constexpr std::size_t kCapacity = 3 * SimLog::kBlockRows + 5;
  const auto value = [](std::size_t row, std::size_t c) { return 1000.0 * row + c + 0.25; };
  SimLog by_row(kCapacity), by_block(kCapacity);
  std::vector<LogRowValues> rows(kCapacity + 4);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < kLogColumnCount; ++c) rows[r].values[c] = value(r, c);
  }
  for (std::size_t r = 0; r < kCapacity; ++r) {
    ASSERT_TRUE(by_row.BeginRow());
    for (std::size_t c = 0; c < kLogColumnCount; ++c) {
      by_row.Set(static_cast<LogColumn>(c), value(r, c));
    }
  }
  // 3 rows, then whole blocks from an unaligned start, then a block-aligned run, then past the end.
  const std::span<const LogRowValues> all(rows);
  EXPECT_EQ(by_block.AppendRows(all.subspan(0, 3)), 3u);
  EXPECT_EQ(by_block.AppendRows(all.subspan(3, SimLog::kBlockRows)), SimLog::kBlockRows);
  EXPECT_EQ(by_block.AppendRows(all.subspan(3 + SimLog::kBlockRows, 5)), 5u);
  EXPECT_EQ(by_block.AppendRows(all.subspan(16, SimLog::kBlockRows)), SimLog::kBlockRows);
  EXPECT_EQ(by_block.AppendRows(all.subspan(24, 9)), 5u);  // only 5 fit
  EXPECT_EQ(by_block.AppendRows(all.subspan(29, 1)), 0u);
  by_block.FenceStreamedRows();
  ASSERT_EQ(by_block.rows(), kCapacity);
  for (std::size_t c = 0; c < kLogColumnCount; ++c) {
    const auto a = by_row.column(static_cast<LogColumn>(c));
    const auto b = by_block.column(static_cast<LogColumn>(c));
    ASSERT_EQ(std::vector<double>(a.begin(), a.end()), std::vector<double>(b.begin(), b.end()));
  }
  EXPECT_FALSE(by_block.BeginRow());
}

}  // namespace
}  // namespace rotorlab
