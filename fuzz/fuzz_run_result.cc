// libFuzzer target: the run-result reader, a run's result.json as `--resume`, `merge` and the MPI
// ranks read it (io::RunRecordFromJson; docs/fuzzing.md). Text that is not JSON is refused by the
// JSON parser before; any JSON must end in a RunRecord or the std::runtime_error the reader
// documents.
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "rotorlab/io/run_record_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const nlohmann::json json =
      nlohmann::json::parse(data, data + size, /*cb=*/nullptr, /*allow_exceptions=*/false);
  if (json.is_discarded()) return 0;
  try {
    rotorlab::io::RunRecordFromJson(json);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
