#pragma once
// SimLog: the preallocated, column-major record of one run. Capacity is fixed before the run
// starts, so appending a row never allocates. Columns are a closed enum with one table of names and
// units; docs/log-format.md lists the same table (a test keeps them in step).
//
// Rows can be written one at a time (BeginRow, Set) or a block at a time (AppendRows). The
// simulator uses blocks: a row touches one cache line in each of the 62 columns, and a 100-s log
// at 1 kHz is 50 MB (42 MB before issue 19 added 9 columns), so writing it row by row made the
// memory system read every line before writing it, several milliseconds of a 60-ms run (issue 8). A
// block of kBlockRows rows fills one whole 64-byte line per column, which is written without being
// read (non-temporal stores on x86-64).

#include <array>
#include <cstddef>
#include <new>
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
  kAeroFx,
  kAeroFy,
  kAeroFz,
  kAeroMx,
  kAeroMy,
  kAeroMz,
  kGroundEffect,
  kBatteryVoltage,
  kBatterySoc,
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

// One row's values, indexed by LogColumn (for SimLog::AppendRows).
struct LogRowValues {
  std::array<double, kLogColumnCount> values;
  void Set(LogColumn c, double value) { values[static_cast<std::size_t>(c)] = value; }
};

class SimLog {
 public:
  // Rows per cache line of a column.
  static constexpr std::size_t kBlockRows = 64 / sizeof(double);

  SimLog() = default;
  explicit SimLog(std::size_t capacity_rows) { Reserve(capacity_rows); }

  // Allocates room for `capacity_rows` rows and clears the log (rows() = 0). Call before the run.
  // A fresh log's cells are 0; when the capacity is unchanged the storage is reused without
  // refilling, so a reused row holds its earlier values in the columns not Set again.
  void Reserve(std::size_t capacity_rows);
  void Clear() { rows_ = 0; }

  // Starts a new row; returns false (and records nothing) when the log is full.
  bool BeginRow() {
    if (rows_ >= capacity_) return false;
    current_ = rows_++;
    return true;
  }
  void Set(LogColumn c, double value) {
    data_[static_cast<std::size_t>(c) * stride_ + current_] = value;
  }

  // Appends rows in order, as many as fit (the count is returned); the same as BeginRow and a Set
  // of every column per row. Whole blocks (kBlockRows rows from a multiple of kBlockRows) are
  // streamed past the cache: this thread reads them back as usual, other threads only after
  // FenceStreamedRows().
  std::size_t AppendRows(std::span<const LogRowValues> rows);
  // Orders the streamed rows before this thread's later stores (a store fence), so that a log
  // handed to another thread holds them. The simulator calls it whenever it appends its last rows.
  void FenceStreamedRows() const;

  std::size_t rows() const { return rows_; }
  std::size_t capacity() const { return capacity_; }
  std::span<const double> column(LogColumn c) const {
    return {data_.data() + static_cast<std::size_t>(c) * stride_, rows_};
  }
  double at(std::size_t row, LogColumn c) const {
    return data_[static_cast<std::size_t>(c) * stride_ + row];
  }

 private:
  // Cache-line aligned storage, so that a block of rows is whole lines of each column.
  template <class T>
  struct LineAligned {
    using value_type = T;
    static constexpr std::align_val_t kAlign{64};
    LineAligned() = default;
    template <class U>
    LineAligned(const LineAligned<U>& /*other*/) {}
    T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlign)); }
    void deallocate(T* p, std::size_t /*n*/) { ::operator delete(p, kAlign); }
    bool operator==(const LineAligned&) const = default;
  };

  std::vector<double, LineAligned<double>> data_;
  std::size_t capacity_ = 0;
  std::size_t stride_ = 0;  // doubles from one column to the next: capacity_ rounded up to a block
  std::size_t rows_ = 0;
  std::size_t current_ = 0;
};

}  // namespace rotorlab
