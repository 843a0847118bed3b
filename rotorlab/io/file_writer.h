#pragma once
// Output files of a run (log.csv, summary.json, scenario.yaml, ...), written atomically: the
// content goes to a temporary file in the target's directory ("<name>.tmp-<pid>-<n>"), which is
// renamed over the target only once it is completely written and closed. A reader therefore sees
// the old file or the new one, never a half-written one, and a failed or abandoned write leaves the
// target untouched and no temporary behind. (No fsync: this protects against rotorlab failing or
// being killed, not against power loss.) JSON files get a 2-space indent and a trailing newline so
// that they diff cleanly and are byte-reproducible for the same content. A committed file that lies
// in an open output folder is recorded in that folder's journal (io/output_folder.h).

#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <string_view>

namespace rotorlab::io {

// Writes `content` to `path` atomically. Throws std::runtime_error naming the path and the system
// error on failure ("out/metrics.csv: write failed: No space left on device"; the temporary file is
// removed).
void WriteFileAtomic(const std::filesystem::path& path, std::string_view content);

// Streaming form for large files:
//   AtomicFileWriter w(path);  w.stream() << ...;  w.Commit();
// Without Commit() (an exception, an early return) the destructor removes the temporary file and
// the target keeps its old content.
class AtomicFileWriter {
 public:
  // Opens the temporary file; throws std::runtime_error when it cannot be created.
  explicit AtomicFileWriter(std::filesystem::path path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  std::ostream& stream() { return stream_; }

  // Flushes, closes and renames the temporary file over the target. Throws std::runtime_error
  // (after removing the temporary) when any write, the close or the rename failed, naming the
  // target and the OS reason of the first failure (a write that failed while streaming included);
  // throws std::logic_error when called a second time.
  void Commit();

  const std::filesystem::path& path() const { return path_; }
  const std::filesystem::path& temp_path() const { return temp_path_; }

 private:
  void Discard() noexcept;

  class Buffer;  // a stream buffer on the file descriptor that keeps the errno of a failed write

  std::filesystem::path path_;
  std::filesystem::path temp_path_;
  std::unique_ptr<Buffer> buffer_;
  std::ostream stream_;
  bool done_ = false;
};

// nlohmann's dump(2) plus '\n'. Doubles come out in shortest round-trip form.
std::string FormatJson(const nlohmann::json& value);

// FormatJson(value) written with WriteFileAtomic.
void WriteJsonAtomic(const std::filesystem::path& path, const nlohmann::json& value);

// Parses a JSON file; throws std::runtime_error naming the path when it cannot be read or parsed.
nlohmann::json ReadJsonFile(const std::filesystem::path& path);

// The current UTC time in ISO 8601 ("2026-12-13T09:30:00Z"): the manifests' started_utc and
// ended_utc (the CLI's and the Python module's). The system clock, read at the edge only.
std::string UtcNow();

}  // namespace rotorlab::io
