#pragma once
// Rotor-speed command files for `rotorlab replay` (docs/replay.md): CSV with a header row naming at
// least the columns t, cmd1, cmd2, cmd3, cmd4 (s, rad/s; any order, other columns ignored), then
// one row per command, held from its t to the next row's. Strict: a missing or unreadable file, a
// header without those columns (or naming one twice), a row with too few fields, a field of those
// columns that is not a finite number, times that do not increase, and rows that do not cover the
// run's [0, horizon] (the first t after 0, the last before the horizon) are each a ConfigError
// naming the file, the line and the column.

#include <filesystem>
#include <string_view>

#include "rotorlab/config/config_error.h"
#include "rotorlab/sim/replay.h"

namespace rotorlab {

// Reads `path` for a run over [0, horizon_s].
RotorCommandSchedule LoadRotorCommands(const std::filesystem::path& path, double horizon_s);

// The same from text; `source_name` is the file name used in error messages.
RotorCommandSchedule ParseRotorCommands(std::string_view csv_text, std::string_view source_name,
                                        double horizon_s);

}  // namespace rotorlab
