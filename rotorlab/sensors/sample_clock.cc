#include "rotorlab/sensors/sample_clock.h"

#include <algorithm>
#include <cmath>

namespace rotorlab {

bool SampleClock::Tick(double t) {
  if (t < next_due_s() - kSampleTimeTolerance_s) return false;
  // The max() guarantees progress even where rounding puts (t + tol) * rate just below next_.
  const auto passed =
      static_cast<std::int64_t>(std::floor((t + kSampleTimeTolerance_s) * rate_hz_));
  next_ = std::max(next_ + 1, passed + 1);
  return true;
}

}  // namespace rotorlab
