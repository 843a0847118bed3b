#include "rotorlab/core/sim_log.h"

#include <set>
#include <string>
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace rotorlab
