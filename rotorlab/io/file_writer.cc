#include "rotorlab/io/file_writer.h"

#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

#include "rotorlab/io/output_folder.h"

namespace rotorlab::io {
namespace {

// The pid keeps concurrent processes apart, the counter concurrent writers in one process.
std::filesystem::path TempPathFor(const std::filesystem::path& path) {
  static std::atomic<unsigned long> counter{0};
  std::filesystem::path temp = path;
  temp += fmt::format(".tmp-{}-{}", static_cast<long>(::getpid()), counter.fetch_add(1));
  return temp;
}

[[noreturn]] void Throw(const std::filesystem::path& path, std::string_view what, int error) {
  throw std::runtime_error(
      fmt::format("{}: {}: {}", path.string(), what, error != 0 ? std::strerror(error) : "failed"));
}

}  // namespace

AtomicFileWriter::AtomicFileWriter(std::filesystem::path path)
    : path_(std::move(path)), temp_path_(TempPathFor(path_)) {
  errno = 0;
  stream_.open(temp_path_, std::ios::binary | std::ios::out | std::ios::trunc);
  if (!stream_.is_open()) {
    done_ = true;
    Throw(path_, "cannot create " + temp_path_.filename().string(), errno);
  }
}

AtomicFileWriter::~AtomicFileWriter() {
  if (!done_) Discard();
}

void AtomicFileWriter::Discard() noexcept {
  done_ = true;
  if (stream_.is_open()) stream_.close();
  std::error_code ignored;
  std::filesystem::remove(temp_path_, ignored);
}

void AtomicFileWriter::Commit() {
  if (done_) throw std::logic_error(path_.string() + ": AtomicFileWriter::Commit called twice");
  errno = 0;
  stream_.flush();
  const bool write_ok = !stream_.fail();
  const int write_error = errno;
  stream_.close();
  const bool close_ok = !stream_.fail();
  const int close_error = errno;
  if (!write_ok || !close_ok) {
    Discard();
    Throw(path_, "write failed", write_ok ? close_error : write_error);
  }
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    const int error = errno;
    Discard();
    Throw(path_, "cannot rename the temporary file into place", error);
  }
  done_ = true;
  NoteFileWritten(path_);  // into the journal of the output folder that holds it, if one is open
}

void WriteFileAtomic(const std::filesystem::path& path, std::string_view content) {
  AtomicFileWriter writer(path);
  writer.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  writer.Commit();
}

std::string FormatJson(const nlohmann::json& value) {
  return value.dump(2) + "\n";
}

void WriteJsonAtomic(const std::filesystem::path& path, const nlohmann::json& value) {
  WriteFileAtomic(path, FormatJson(value));
}

nlohmann::json ReadJsonFile(const std::filesystem::path& path) {
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::runtime_error(fmt::format("{}: cannot read: {}", path.string(),
                                         errno != 0 ? std::strerror(errno) : "failed"));
  }
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(fmt::format("{}: invalid JSON: {}", path.string(), e.what()));
  }
}

std::string UtcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace rotorlab::io
