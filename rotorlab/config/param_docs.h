#pragma once
// What the parameter declarations say, for people: the rows `rotorlab describe` prints and the
// parameter tables of docs/scenario-format.md, both generated from the declarations (params.h).
//
// The tables in the docs sit between markers,
//   <!-- BEGIN params SPEC -->
//   ...generated table...
//   <!-- END params -->
// with SPEC one of
//   scenario[/SECTION]                 a section of the scenario file (the top level without one)
//   ROLE:NAME[,NAME...][/SECTION,...]  a controller, trajectory or disturbance kind; several names
//                                      (kinds sharing a struct) or several sections (sections
//                                      sharing a struct, e.g. /x,y,z,roll,pitch,yaw) give one
//                                      default column each, identical columns merged
// RenderDocTables rewrites every such block from the declarations; a test keeps the file equal to
// its rendering (scripts/update-docs rewrites it).

#include <string>
#include <string_view>
#include <vector>

#include "rotorlab/core/kinds.h"
#include "rotorlab/core/params.h"

namespace rotorlab {

struct ParamRow {
  std::string key;            // dotted within the described struct: "x.lambda"
  std::string type;           // "number", "list of 3 numbers", "name", ...
  std::string unit;           // "" when dimensionless or not a number
  std::string default_value;  // YAML flow text of the default
  std::string valid;          // "(0, 1000]", "finite", "product, min", ...
  std::string description;
};

// Every field of the struct `schema` declares, with the defaults read from `defaults`. With
// `flatten` nested sections become their fields ("x.lambda"); without, one row "x" (mapping).
std::vector<ParamRow> DescribeParams(const ParamSchema& schema, const void* defaults, bool flatten);

// The registry of a role named on the command line: "controller", "trajectory", "disturbance";
// nullptr for anything else.
const KindRegistryBase* RegistryOfRole(std::string_view role);

// The Markdown table of one SPEC (see above); throws std::invalid_argument for a bad SPEC.
std::string RenderParamTable(std::string_view spec);

// `text` with every marked block re-rendered; throws std::invalid_argument naming a bad SPEC or
// an unterminated block.
std::string RenderDocTables(std::string_view text);

}  // namespace rotorlab
