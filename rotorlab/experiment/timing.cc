#include "rotorlab/experiment/timing.h"

#include <algorithm>
#include <chrono>
#include <cmath>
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

double Quantile(std::vector<double>& v, double q) {
  // The ceil(q n)-th smallest (1-based), as the simulator's M9 p99.
  const std::size_t n = v.size();
  const std::size_t k =
      std::min(n - 1, static_cast<std::size_t>(std::ceil(q * static_cast<double>(n))) - 1);
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

ReplayTiming MeasureControllerReplay(const ScenarioParams& scenario,
                                     const ReplayTimingOptions& options) {
  if (!(options.record_s > 0.0) || options.repetitions < 1 || options.warmup_calls < 0) {
    throw std::invalid_argument("MeasureControllerReplay: options out of range");
  }
  ScenarioParams recorded = scenario;
  recorded.horizon_s = std::min(scenario.horizon_s, options.record_s);
  const auto capacity =
      static_cast<std::size_t>(std::ceil(recorded.horizon_s * recorded.rates.inner_hz)) + 2;
  RecordingController recorder(MakeScenarioController(recorded), capacity);
  {
    SimLog log;
    log.Reserve(LogCapacity(recorded));
    Simulation sim(recorded, recorder);
    while (sim.Tick(log)) {
    }
  }
  const std::vector<ControlInput>& inputs = recorder.inputs();
  const auto warmup = static_cast<std::size_t>(options.warmup_calls);

  ReplayTiming out;
  out.repetitions = options.repetitions;
  out.calls_per_repetition = inputs.size() > warmup ? inputs.size() - warmup : 0;
  if (out.calls_per_repetition == 0) return out;

  using Clock = std::chrono::steady_clock;
  std::vector<double> all;
  all.reserve(out.calls_per_repetition * static_cast<std::size_t>(options.repetitions));
  std::vector<double> rep(out.calls_per_repetition);
  std::vector<double> rep_medians;
  for (int r = 0; r < options.repetitions; ++r) {
    const std::unique_ptr<Controller> fresh = MakeScenarioController(recorded);
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      const auto start = Clock::now();
      const Command cmd = fresh->Compute(inputs[i]);
      const auto stop = Clock::now();
      // The result is used, so the call cannot be optimised away.
      g_sink = cmd.thrust_N;
      if (i >= warmup)
        rep[i - warmup] = std::chrono::duration<double, std::micro>(stop - start).count();
    }
    all.insert(all.end(), rep.begin(), rep.end());
    rep_medians.push_back(Median(rep));
  }
  double sum = 0.0;
  for (const double v : all) sum += v;
  out.mean_us = sum / static_cast<double>(all.size());
  out.median_us = Median(all);
  out.p99_us = Quantile(all, 0.99);
  out.repetition_median_min_us = *std::min_element(rep_medians.begin(), rep_medians.end());
  out.repetition_median_max_us = *std::max_element(rep_medians.begin(), rep_medians.end());

  std::vector<double> overhead(1000);
  for (double& v : overhead) {
    const auto a = Clock::now();
    const auto b = Clock::now();
    v = std::chrono::duration<double, std::micro>(b - a).count();
  }
  out.timer_overhead_us = Median(overhead);
  return out;
}

}  // namespace rotorlab
