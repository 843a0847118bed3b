#pragma once
// FNV-1a, 64 bit, length-prefixed: the config hashes of experiments and sweeps. Stable across
// platforms, compilers and runs (std::hash is none of these), so a hash written in one result
// folder can be compared with one computed later for --resume and `rotorlab merge`.

#include <fmt/format.h>

#include <cstdint>
#include <string>
#include <string_view>

namespace rotorlab {

class Fnv1a64 {
 public:
  // Length-prefixed, so ("ab", "c") and ("a", "bc") differ.
  void Add(std::string_view text) {
    AddBytes(fmt::format("{}:", text.size()));
    AddBytes(text);
  }
  std::string Hex() const { return fmt::format("{:016x}", state_); }

 private:
  void AddBytes(std::string_view bytes) {
    for (const char c : bytes) {
      state_ ^= static_cast<unsigned char>(c);
      state_ *= 0x100000001b3ULL;
    }
  }
  std::uint64_t state_ = 0xcbf29ce484222325ULL;
};

}  // namespace rotorlab
