#pragma once
// The one exception the config layer throws. Its what() is a single line a user can act on,
// compiler style:
//   FILE:LINE: KEY: REASON      e.g. "scenarios/x.yaml:7: airframe.mass_kg: -1 must be in (0,
//   1000]" FILE: KEY: REASON           when the line is unknown (line() == 0) FILE: REASON when no
//   key is involved ("cannot read: ...", "empty scenario file")
// FILE is "--set" for a problem in a command-line override. KEY is the dotted path of the offending
// key, with list indices in brackets ("disturbances[1].start_s", "airframe.inertia_kgm2[0]").

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace rotorlab {

// The most characters of a user's value that a message echoes (docs/scenario-format.md "Limits").
inline constexpr std::size_t kMaxEchoChars = 80;

// A value as a message echoes it: control characters escaped (\n, \t, \xNN) so the message stays
// one line, and cut after kMaxEchoChars characters with "... (N bytes)" so a 200-MB value or a
// file read by mistake is not copied into the terminal.
std::string EchoValue(std::string_view text);

class ConfigError : public std::runtime_error {
 public:
  // Where a problem is: file ("--set" for an override), 1-based line (0 = unknown), dotted key.
  struct Location {
    std::string file;
    int line = 0;
    std::string key;
  };

  ConfigError(std::string file, int line, std::string key, std::string reason);
  ConfigError(Location where, std::string reason);
  // Several problems found at once (validation): the first one is what(); all of them, one line
  // each in the same format, are in messages().
  ConfigError(std::string file, int line, std::string key, std::string reason,
              std::vector<std::string> messages);

  const std::string& file() const { return file_; }
  int line() const { return line_; }  // 1-based; 0 when unknown
  const std::string& key() const { return key_; }
  const std::string& reason() const { return reason_; }
  const std::vector<std::string>& messages() const { return messages_; }

  // The one-line form shared by what() and messages().
  static std::string Format(const std::string& file, int line, const std::string& key,
                            const std::string& reason);

 private:
  std::string file_;
  int line_;
  std::string key_;
  std::string reason_;
  std::vector<std::string> messages_;
};

}  // namespace rotorlab
