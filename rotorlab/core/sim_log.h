#pragma once
// SimLog: the preallocated, column-major record of one run. Capacity is fixed before the run
// starts, so appending a row never allocates. Columns are a closed enum with one table of names and
// units; docs/log-format.md lists the same table (a test keeps them in step).

#include <array>
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace rotorlab {

enum class LogColumn : int {
  kT,
  kX,
  kY,
  kZ,
  kVx,
  kVy,
  kVz,
  kPhi,
  kTheta,
  kPsi,
  kP,
  kQ,
  kR,
  kXRef,
  kYRef,
  kZRef,
  kVxRef,
  kVyRef,
  kVzRef,
  kAxRef,
  kAyRef,
  kAzRef,
  kPsiRef,
  kU1,
  kU2,
  kU3,
  kU4,
  kOmega1,
  kOmega2,
  kOmega3,
  kOmega4,
  kDx,
  kDy,
  kDz,
  kDPhi,
  kDTheta,
  kDPsi,
  kDhatX,
  kDhatY,
  kDhatZ,
  kDhatPhi,
  kDhatTheta,
  kDhatPsi,
  kXHat,
  kYHat,
  kZHat,
  kVxHat,
  kVyHat,
  kVzHat,
  kGpsX,
  kGpsY,
  kGpsZ,
  kSaturated,
  kCount
};

inline constexpr std::size_t kLogColumnCount = static_cast<std::size_t>(LogColumn::kCount);

struct LogColumnInfo {
  std::string_view name;
  std::string_view unit;
  std::string_view description;
};

const std::array<LogColumnInfo, kLogColumnCount>& LogColumnTable();
inline std::string_view ColumnName(LogColumn c) {
  return LogColumnTable()[static_cast<std::size_t>(c)].name;
}

class SimLog {
 public:
  SimLog() = default;
  explicit SimLog(std::size_t capacity_rows) { Reserve(capacity_rows); }

  // Allocates room for `capacity_rows` rows and clears the log. Call before the run.
  void Reserve(std::size_t capacity_rows);
  void Clear() { rows_ = 0; }

  // Starts a new row; returns false (and records nothing) when the log is full.
  bool BeginRow() {
    if (rows_ >= capacity_) return false;
    current_ = rows_++;
    return true;
  }
  void Set(LogColumn c, double value) {
    data_[static_cast<std::size_t>(c) * capacity_ + current_] = value;
  }

  std::size_t rows() const { return rows_; }
  std::size_t capacity() const { return capacity_; }
  std::span<const double> column(LogColumn c) const {
    return {data_.data() + static_cast<std::size_t>(c) * capacity_, rows_};
  }
  double at(std::size_t row, LogColumn c) const {
    return data_[static_cast<std::size_t>(c) * capacity_ + row];
  }

 private:
  std::vector<double> data_;
  std::size_t capacity_ = 0;
  std::size_t rows_ = 0;
  std::size_t current_ = 0;
};

}  // namespace rotorlab
