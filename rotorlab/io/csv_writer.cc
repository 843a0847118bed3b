#include "rotorlab/io/csv_writer.h"

#include <fmt/format.h>

#include <array>
#include <iterator>
#include <span>

#include "rotorlab/io/file_writer.h"

namespace rotorlab::io {

void WriteLogCsv(const SimLog& log, std::ostream& out) {
  fmt::memory_buffer buffer;
  for (std::size_t c = 0; c < kLogColumnCount; ++c) {
    if (c > 0) buffer.push_back(',');
    const std::string_view name = LogColumnTable()[c].name;
    buffer.append(name.data(), name.data() + name.size());
  }
  buffer.push_back('\n');

  std::array<std::span<const double>, kLogColumnCount> columns;
  for (std::size_t c = 0; c < kLogColumnCount; ++c) {
    columns[c] = log.column(static_cast<LogColumn>(c));
  }
  constexpr std::size_t kFlushBytes = 1 << 20;
  for (std::size_t row = 0; row < log.rows(); ++row) {
    for (std::size_t c = 0; c < kLogColumnCount; ++c) {
      if (c > 0) buffer.push_back(',');
      fmt::format_to(std::back_inserter(buffer), "{}", columns[c][row]);
    }
    buffer.push_back('\n');
    if (buffer.size() >= kFlushBytes) {
      out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      buffer.clear();
    }
  }
  out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
}

void WriteLogCsv(const SimLog& log, const std::filesystem::path& path) {
  AtomicFileWriter writer(path);
  WriteLogCsv(log, writer.stream());
  writer.Commit();
}

}  // namespace rotorlab::io
