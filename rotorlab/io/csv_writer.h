#pragma once
// log.csv (docs/log-format.md): one header row with the column names of LogColumnTable() in enum
// order, then one row per SimLog sample. Numbers are written in shortest round-trip form (fmt "{}":
// parsing the text gives back the same double), so the file is exact and byte-reproducible;
// comma-separated, no spaces, '\n' line ends. Non-finite values appear as nan / inf / -inf.

#include <filesystem>
#include <ostream>

#include "rotorlab/core/sim_log.h"

namespace rotorlab::io {

// Formats a chunk of rows at a time into one buffer, so a 100 s run at 1 kHz (~35 MB) is written
// without an iostream call per number.
void WriteLogCsv(const SimLog& log, std::ostream& out);

// The same into `path`, atomically (io/file_writer.h). Throws std::runtime_error on failure.
void WriteLogCsv(const SimLog& log, const std::filesystem::path& path);

}  // namespace rotorlab::io
