#include "rotorlab/experiment/timing.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "rotorlab/core/sim_log.h"
#include "rotorlab/sim/simulator.h"

namespace rotorlab {
namespace {

// Written with every replayed call's result, so that no call can be optimised away.
volatile double g_sink = 0.0;

// Forwards to the real controller and keeps a copy of every input (capacity reserved up front,
// so the simulation step still allocates nothing).
class RecordingController final : public Controller {
 public:
  RecordingController(std::unique_ptr<Controller> inner, std::size_t capacity)
      : inner_(std::move(inner)) {
    inputs_.reserve(capacity);
  }
  const std::vector<ControlInput>& inputs() const { return inputs_; }

 private:
  Command DoCompute(const ControlInput& input) override {
    if (inputs_.size() < inputs_.capacity()) inputs_.push_back(input);
    return inner_->Compute(input);
  }
  void DoReset() override {
    inputs_.clear();
    inner_->Reset();
  }
  std::unique_ptr<Controller> DoClone() const override {
    return std::make_unique<RecordingController>(inner_->Clone(), inputs_.capacity());
  }
  std::string_view DoName() const override { return inner_->name(); }

  std::unique_ptr<Controller> inner_;
  std::vector<ControlInput> inputs_;
};

template <class T>
double Quantile(std::vector<T>& v, double q) {
  // The ceil(q n)-th smallest (1-based), as the simulator's M9 p99.
  const std::size_t n = v.size();
  const std::size_t k =
      std::min(n - 1, static_cast<std::size_t>(std::ceil(q * static_cast<double>(n))) - 1);
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return static_cast<double>(v[k]);
}

// Of a copy (the caller's order is kept); nth_element, not a sort: the pass holds ~10^5 values
// per group.
template <class T>
double Median(std::vector<T> v) {
  const std::size_t n = v.size();
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(n / 2);
  std::nth_element(v.begin(), mid, v.end());
  const double hi = static_cast<double>(*mid);
  if (n % 2 == 1) return hi;
  const double lo = static_cast<double>(*std::max_element(v.begin(), mid));
  return 0.5 * (lo + hi);
}

}  // namespace

ReplayTiming MeasureControllerReplay(const ScenarioParams& scenario,
                                     const ReplayTimingOptions& options) {
  return MeasureControllerReplays({&scenario}, options).front();
}

std::vector<ReplayTiming> MeasureControllerReplays(
    const std::vector<const ScenarioParams*>& scenarios, const ReplayTimingOptions& options) {
  if (!(options.record_s > 0.0) || options.repetitions < 1 || options.warmup_calls < 0) {
    throw std::invalid_argument("MeasureControllerReplay: options out of range");
  }
  const auto warmup = static_cast<std::size_t>(options.warmup_calls);
  const auto reps = static_cast<std::size_t>(options.repetitions);

  // Record every group's inputs first.
  struct Group {
    ScenarioParams recorded;
    std::vector<ControlInput> inputs;
    std::vector<std::uint32_t> all_ns;  // every timed call of every repetition [ns]
    std::vector<double> rep_medians_us;
  };
  std::vector<Group> groups(scenarios.size());
  for (std::size_t g = 0; g < scenarios.size(); ++g) {
    Group& group = groups[g];
    group.recorded = *scenarios[g];
    group.recorded.horizon_s = std::min(scenarios[g]->horizon_s, options.record_s);
    const auto capacity = static_cast<std::size_t>(
                              std::ceil(group.recorded.horizon_s * group.recorded.rates.inner_hz)) +
                          2;
    RecordingController recorder(MakeScenarioController(group.recorded), capacity);
    {
      SimLog log;
      log.Reserve(LogCapacity(group.recorded));
      Simulation sim(group.recorded, recorder);
      while (sim.Tick(log)) {
      }
    }
    group.inputs = recorder.inputs();
    const std::size_t timed = group.inputs.size() > warmup ? group.inputs.size() - warmup : 0;
    group.all_ns.reserve(timed * reps);
  }

  // Then the rounds: repetition r of every group, one group after the other.
  using Clock = std::chrono::steady_clock;
  std::vector<std::uint32_t> rep;
  for (std::size_t r = 0; r < reps; ++r) {
    for (Group& group : groups) {
      const std::vector<ControlInput>& inputs = group.inputs;
      if (inputs.size() <= warmup) continue;
      rep.assign(inputs.size() - warmup, 0);
      const std::unique_ptr<Controller> fresh = MakeScenarioController(group.recorded);
      for (std::size_t i = 0; i < inputs.size(); ++i) {
        const auto start = Clock::now();
        const Command cmd = fresh->Compute(inputs[i]);
        const auto stop = Clock::now();
        // The result is used, so the call cannot be optimised away.
        g_sink = cmd.thrust_N;
        if (i >= warmup) {
          const auto ns =
              std::chrono::duration_cast<std::chrono::nanoseconds>(stop - start).count();
          rep[i - warmup] = static_cast<std::uint32_t>(
              std::clamp<std::int64_t>(ns, 0, std::numeric_limits<std::uint32_t>::max()));
        }
      }
      group.all_ns.insert(group.all_ns.end(), rep.begin(), rep.end());
      group.rep_medians_us.push_back(1e-3 * Median(rep));
    }
  }

  std::vector<double> overhead(1000);
  for (double& v : overhead) {
    const auto a = Clock::now();
    const auto b = Clock::now();
    v = std::chrono::duration<double, std::micro>(b - a).count();
  }
  const double timer_overhead_us = Median(overhead);

  std::vector<ReplayTiming> out(groups.size());
  for (std::size_t g = 0; g < groups.size(); ++g) {
    Group& group = groups[g];
    ReplayTiming& t = out[g];
    t.repetitions = options.repetitions;
    t.calls_per_repetition = group.inputs.size() > warmup ? group.inputs.size() - warmup : 0;
    if (t.calls_per_repetition == 0) continue;
    double sum = 0.0;
    for (const std::uint32_t v : group.all_ns) sum += v;
    t.mean_us = 1e-3 * sum / static_cast<double>(group.all_ns.size());
    t.median_us = 1e-3 * Median(group.all_ns);
    t.p99_us = 1e-3 * Quantile(group.all_ns, 0.99);
    t.repetition_median_min_us =
        *std::min_element(group.rep_medians_us.begin(), group.rep_medians_us.end());
    t.repetition_median_max_us =
        *std::max_element(group.rep_medians_us.begin(), group.rep_medians_us.end());
    t.timer_overhead_us = timer_overhead_us;
    // Free the group's inputs and times before the next one is summarised.
    std::vector<ControlInput>().swap(group.inputs);
    std::vector<std::uint32_t>().swap(group.all_ns);
  }
  return out;
}

}  // namespace rotorlab
