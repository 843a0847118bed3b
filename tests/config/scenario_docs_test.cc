// docs/scenario-format.md documents every key the reader accepts: each key of each params struct,
// each type name and each controller name appears there in backticks. A new field or kind without
// documentation fails here.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <variant>

#include "rotorlab/config/kinds.h"
#include "rotorlab/config/params_fields.h"
#include "rotorlab/config/registry.h"
#include "rotorlab/control/controller_registry.h"
#include "rotorlab/dynamics/quadrotor_params.h"

namespace rotorlab {
namespace {

using config_internal::KeyCollector;
using config_internal::VisitFields;

std::string ReadDoc() {
  std::ifstream in("docs/scenario-format.md");  // tests run from the repository root
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// fmt rather than "`" + name + "`": GCC 12 -O3 raises a false -Wrestrict on the latter.
std::string Ticked(std::string_view name) {
  return fmt::format("`{}`", name);
}

template <class P>
void ExpectKeysDocumented(const std::string& doc, P params, const std::string& where) {
  KeyCollector keys;
  VisitFields(keys, params);
  ASSERT_FALSE(keys.keys.empty()) << where;
  for (const auto key : keys.keys) {
    EXPECT_NE(doc.find(Ticked(key)), std::string::npos)
        << where << " key `" << key << "` is not in docs/scenario-format.md";
  }
}

TEST(ScenarioFormatDoc, MentionsEveryKeyAndName) {
  const std::string doc = ReadDoc();
  ASSERT_FALSE(doc.empty()) << "docs/scenario-format.md not found";

  ScenarioParams scenario;
  ExpectKeysDocumented(doc, scenario, "top level");
  ExpectKeysDocumented(doc, scenario.airframe, "airframe");
  ExpectKeysDocumented(doc, scenario.plant, "plant");
  ExpectKeysDocumented(doc, scenario.rates, "rates");
  ExpectKeysDocumented(doc, scenario.initial, "initial");
  for (const auto& kind : config_internal::TrajectoryKindTable()) {
    EXPECT_NE(doc.find(Ticked(kind.name)), std::string::npos) << kind.name;
    std::visit([&](auto p) { ExpectKeysDocumented(doc, p, std::string(kind.name)); }, kind.make());
  }
  for (const auto& kind : config_internal::DisturbanceKindTable()) {
    EXPECT_NE(doc.find(Ticked(kind.name)), std::string::npos) << kind.name;
    std::visit([&](auto p) { ExpectKeysDocumented(doc, p, std::string(kind.name)); }, kind.make());
  }
  for (const auto& entry : ControllerRegistry()) {
    EXPECT_NE(doc.find(Ticked(entry.name)), std::string::npos) << entry.name;
    std::visit([&](auto p) { ExpectKeysDocumented(doc, p, std::string(entry.name)); },
               entry.defaults);
  }
  for (const auto& preset : AirframePresets()) {
    EXPECT_NE(doc.find(Ticked(preset.name)), std::string::npos) << preset.name;
  }
  for (const char* name :
       {"`preset`", "`type`", "`name`", "`full`", "`design`", "`none`", "`dryden`", "`--set`"}) {
    EXPECT_NE(doc.find(name), std::string::npos) << name;
  }
}

}  // namespace
}  // namespace rotorlab
