// docs/scenario-format.md is kept in step with the parameter declarations: its parameter tables
// are generated from them (param_docs.h) and must equal their rendering, and every declared key,
// kind name and preset appears in the file. A new field or kind fails here until
// scripts/update-docs has rewritten the tables (and the prose around them says what it is for).
//
// With ROTORLAB_UPDATE_DOCS=1 in the environment the test rewrites the file instead of failing
// (that is what scripts/update-docs does).

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "rotorlab/config/param_docs.h"
#include "rotorlab/control/controller_registry.h"
#include "rotorlab/disturbance/disturbance_registry.h"
#include "rotorlab/dynamics/quadrotor_params.h"
#include "rotorlab/sim/scenario.h"
#include "rotorlab/trajectory/trajectory_registry.h"

namespace rotorlab {
namespace {

constexpr const char* kDoc = "docs/scenario-format.md";  // tests run from the repository root

std::string ReadDoc() {
  std::ifstream in(kDoc);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// fmt rather than "`" + name + "`": GCC 12 -O3 raises a false -Wrestrict on the latter.
std::string Ticked(std::string_view name) {
  return fmt::format("`{}`", name);
}

// Every key of the struct, nested sections' keys included (flattened, last part of the key).
void ExpectKeysDocumented(const std::string& doc, const ParamSchema& schema, const void* defaults,
                          const std::string& where) {
  for (const ParamRow& row : DescribeParams(schema, defaults, true)) {
    const std::string key = row.key.substr(row.key.find_last_of('.') + 1);
    EXPECT_NE(doc.find(Ticked(key)), std::string::npos)
        << where << " key `" << row.key << "` is not in " << kDoc;
  }
}

TEST(ScenarioFormatDoc, TablesAreTheRenderingOfTheDeclarations) {
  const std::string doc = ReadDoc();
  ASSERT_FALSE(doc.empty()) << kDoc << " not found";
  const std::string rendered = RenderDocTables(doc);
  if (const char* update = std::getenv("ROTORLAB_UPDATE_DOCS");
      update && std::string(update) == "1") {
    std::ofstream(kDoc) << rendered;
    GTEST_SKIP() << "rewrote " << kDoc;
  }
  EXPECT_EQ(doc, rendered) << kDoc
                           << " is out of step with the declarations: run scripts/update-docs";
}

TEST(ScenarioFormatDoc, MentionsEveryKeyAndName) {
  const std::string doc = ReadDoc();
  ASSERT_FALSE(doc.empty()) << kDoc << " not found";
  const ScenarioParams scenario;
  ExpectKeysDocumented(doc, SchemaOf<ScenarioParams>(), &scenario, "scenario");
  for (const KindRegistryBase* registry :
       {static_cast<const KindRegistryBase*>(&ControllerKind::Registry()),
        static_cast<const KindRegistryBase*>(&TrajectoryKind::Registry()),
        static_cast<const KindRegistryBase*>(&DisturbanceKind::Registry())}) {
    for (const KindInfo* kind : registry->All()) {
      EXPECT_NE(doc.find(Ticked(kind->name)), std::string::npos) << kind->name;
      ExpectKeysDocumented(doc, *kind->schema, kind->defaults, kind->name);
    }
  }
  for (const auto& preset : AirframePresets()) {
    EXPECT_NE(doc.find(Ticked(preset.name)), std::string::npos) << preset.name;
  }
  for (const char* name : {"`preset`", "`type`", "`name`", "`--set`"}) {
    EXPECT_NE(doc.find(name), std::string::npos) << name;
  }
}

TEST(ParamDocs, TableRowsFollowTheDeclaration) {
  const std::string table = RenderParamTable("scenario/airframe");
  // One header, one rule, one row per declared field.
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'),
            2 + static_cast<long>(SchemaOf<QuadrotorParams>().fields().size()));
  EXPECT_NE(table.find("| `mass_kg` | kg | `2.75` | (0, 1000] | m |"), std::string::npos) << table;
  EXPECT_NE(table.find("| `thrust_coeff` | N s²/rad² | `0.0221` | (0, ∞) |"), std::string::npos);
  // Kinds sharing a struct get a default column each; identical columns merge.
  const std::string d1 =
      RenderParamTable("disturbance:paper_random,paper_random_strong,paper_random_yaw");
  EXPECT_NE(d1.find("| key | unit | `paper_random` | `paper_random_strong` | `paper_random_yaw` |"),
            std::string::npos)
      << d1;
  const std::string gains = RenderParamTable("controller:dlsdf/x,y,z,roll,pitch,yaw");
  EXPECT_NE(gains.find("| key | unit | `x`, `y` | `z` | `roll`, `pitch` | `yaw` |"),
            std::string::npos)
      << gains;
  EXPECT_THROW(RenderParamTable("controller:no-such"), std::invalid_argument);
  EXPECT_THROW(RenderParamTable("scenario/no_section"), std::invalid_argument);
  EXPECT_THROW(RenderParamTable("bogus"), std::invalid_argument);
  EXPECT_THROW(RenderDocTables("<!-- BEGIN params scenario -->\nno end\n"), std::invalid_argument);
}

TEST(ParamDocs, DescribeFlattensSectionsAndReadsTheKindsDefaults) {
  const KindInfo* dlsdf = ControllerKind::Registry().FindInfo("dlsdf");
  ASSERT_NE(dlsdf, nullptr);
  std::set<std::string> keys;
  for (const ParamRow& row : DescribeParams(*dlsdf->schema, dlsdf->defaults, true)) {
    keys.insert(row.key);
    if (row.key == "z.lambda") {
      EXPECT_EQ(row.default_value, "1");
      EXPECT_EQ(row.unit, "1/s");
      EXPECT_EQ(row.valid, "(0, 1000]");
    }
    if (row.key == "lqr_q_position") {
      EXPECT_EQ(row.valid, "each (0, 1000000000000], checked only with `surface_from_lqr: true`");
    }
  }
  for (const char* key : {"x.lambda", "yaw.beta_r", "adaptation.kappa", "t_norm", "alpha"}) {
    EXPECT_TRUE(keys.contains(key)) << key;
  }
}

}  // namespace
}  // namespace rotorlab
