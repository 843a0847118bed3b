#include "rotorlab/io/file_writer.h"

#include <fcntl.h>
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

// std::ofstream reports a failed write as a failbit only, and by the time Commit() looks, errno no
// longer holds the reason (a full disk said "write failed: failed"). This buffer writes with
// write(2) itself and keeps the errno of the first failure; once one failed it writes nothing more.
class AtomicFileWriter::Buffer : public std::streambuf {
 public:
  explicit Buffer(int fd) : fd_(fd) { setp(data_, data_ + sizeof data_); }
  ~Buffer() override { Close(); }
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  int error() const { return error_; }

  // Writes what is buffered and closes the descriptor; false (error() says why) on any failure.
  bool Close() {
    if (fd_ < 0) return error_ == 0;
    const bool flushed = Drain();
    if (::close(fd_) != 0 && error_ == 0) error_ = errno != 0 ? errno : EIO;
    fd_ = -1;
    return flushed && error_ == 0;
  }

 protected:
  int_type overflow(int_type c) override {
    if (!Drain()) return traits_type::eof();
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    *pptr() = traits_type::to_char_type(c);
    pbump(1);
    return c;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    if (n >= static_cast<std::streamsize>(sizeof data_)) {  // large: past the buffer
      if (!Drain() || !WriteAll(s, static_cast<std::size_t>(n))) return 0;
      return n;
    }
    return std::streambuf::xsputn(s, n);
  }
  int sync() override { return Drain() ? 0 : -1; }

 private:
  bool Drain() {
    const std::size_t n = static_cast<std::size_t>(pptr() - pbase());
    setp(data_, data_ + sizeof data_);
    return WriteAll(data_, n);
  }
  bool WriteAll(const char* s, std::size_t n) {
    if (error_ != 0) return false;
    while (n > 0) {
      const ssize_t w = ::write(fd_, s, n);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) {
        error_ = w < 0 && errno != 0 ? errno : EIO;
        return false;
      }
      s += w;
      n -= static_cast<std::size_t>(w);
    }
    return true;
  }

  int fd_;
  int error_ = 0;
  char data_[1 << 16];
};

AtomicFileWriter::AtomicFileWriter(std::filesystem::path path)
    : path_(std::move(path)), temp_path_(TempPathFor(path_)), stream_(nullptr) {
  const int fd = ::open(temp_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) {
    done_ = true;
    Throw(path_, "cannot create " + temp_path_.filename().string(), errno);
  }
  buffer_ = std::make_unique<Buffer>(fd);
  stream_.rdbuf(buffer_.get());
}

AtomicFileWriter::~AtomicFileWriter() {
  if (!done_) Discard();
}

void AtomicFileWriter::Discard() noexcept {
  done_ = true;
  if (buffer_) buffer_->Close();
  std::error_code ignored;
  std::filesystem::remove(temp_path_, ignored);
}

void AtomicFileWriter::Commit() {
  if (done_) throw std::logic_error(path_.string() + ": AtomicFileWriter::Commit called twice");
  const bool stream_ok = !stream_.fail();
  const bool closed = buffer_->Close();
  if (!stream_ok || !closed) {
    const int error = buffer_->error();  // 0: the stream failed without a write failing
    Discard();
    Throw(path_, error != 0 ? "write failed" : "formatting the content failed", error);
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
