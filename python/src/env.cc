// The environments' C++ cores (docs/python.md "Environments"): EnvCore behind
// rotorlab.env.QuadrotorEnv, VecEnvCore behind rotorlab.env.VecEnv. Both drive the step API
// (sim/simulator.h) without a log, one outer-loop (control) period per step.
//
// Observation (float64, ObservationNames()): what a built-in controller sees (the estimator's
// position and velocity, the AHRS angles and the gyro by default), the reference with its first
// two derivatives and yaw, and the observer's d̂. The truth and the reference also go to `info`.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "module.h"
#include "rotorlab/dynamics/mixer.h"
#include "rotorlab/sim/simulator.h"

namespace rotorlab::python {
namespace {

constexpr int kObsSize = 28;
constexpr int kTruthSize = 16;
constexpr int kReferenceSize = 10;

const std::vector<std::string>& ObservationNames() {
  static const std::vector<std::string> names = {
      "x",       "y",      "z",      "vx",     "vy",       "vz",         "phi",
      "theta",   "psi",    "p",      "q",      "r",        "x_ref",      "y_ref",
      "z_ref",   "vx_ref", "vy_ref", "vz_ref", "ax_ref",   "ay_ref",     "az_ref",
      "psi_ref", "dhat_x", "dhat_y", "dhat_z", "dhat_phi", "dhat_theta", "dhat_psi"};
  return names;
}

const std::vector<std::string>& TruthNames() {
  static const std::vector<std::string> names = {"x",      "y",      "z",      "vx",    "vy", "vz",
                                                 "phi",    "theta",  "psi",    "p",     "q",  "r",
                                                 "Omega1", "Omega2", "Omega3", "Omega4"};
  return names;
}

const std::vector<std::string>& ReferenceNames() {
  static const std::vector<std::string> names = {"x_ref",  "y_ref",  "z_ref",  "vx_ref", "vy_ref",
                                                 "vz_ref", "ax_ref", "ay_ref", "az_ref", "psi_ref"};
  return names;
}

enum class ActionKind { kThrustTorques, kRotorSpeeds };

ActionKind ParseAction(const std::string& action) {
  if (action == "thrust_torques") return ActionKind::kThrustTorques;
  if (action == "rotor_speeds") return ActionKind::kRotorSpeeds;
  throw py::value_error(fmt::format(
      "action: unknown value '{}'; valid values: thrust_torques, rotor_speeds", action));
}

void WriteObservation(const Observation& o, double* out) {
  const ControlInput& c = o.control;
  const Vec3* v[] = {&c.state.p_W, &c.state.v_W, &c.state.euler, &c.state.w_B,
                     &c.ref.p_W,   &c.ref.v_W,   &c.ref.a_W};
  int k = 0;
  for (const Vec3* x : v) {
    out[k++] = x->x();
    out[k++] = x->y();
    out[k++] = x->z();
  }
  out[k++] = c.ref.yaw;
  out[k++] = c.dhat.translational.x();
  out[k++] = c.dhat.translational.y();
  out[k++] = c.dhat.translational.z();
  out[k++] = c.dhat.rotational.x();
  out[k++] = c.dhat.rotational.y();
  out[k++] = c.dhat.rotational.z();
}

void WriteTruth(const Observation& o, double* out) {
  const TruthState& t = o.truth;
  const Vec3* v[] = {&t.p_W, &t.v_W, &t.euler, &t.w_B};
  int k = 0;
  for (const Vec3* x : v) {
    out[k++] = x->x();
    out[k++] = x->y();
    out[k++] = x->z();
  }
  for (int i = 0; i < 4; ++i) out[k++] = t.rotor_speed[i];
}

void WriteReference(const Observation& o, double* out) {
  const Reference& r = o.control.ref;
  const Vec3* v[] = {&r.p_W, &r.v_W, &r.a_W};
  int k = 0;
  for (const Vec3* x : v) {
    out[k++] = x->x();
    out[k++] = x->y();
    out[k++] = x->z();
  }
  out[k++] = r.yaw;
}

// The default reward: minus the squared true position error.
double PositionReward(const Observation& o) {
  return -(o.truth.p_W - o.control.ref.p_W).squaredNorm();
}

// One simulation driven one control period at a time.
class Stepper {
 public:
  Stepper(const ScenarioParams& scenario, ActionKind action)
      : sim_(scenario, StepApiOptions{.keep_log = false}),
        action_(action),
        periods_(scenario.rates.outer_every() / scenario.rates.inner_every()) {}

  const Observation& Reset(std::uint64_t seed) { return sim_.Reset(seed); }

  // `a` has 4 finite values (checked by the caller).
  const Observation& Step(const double* a) {
    if (action_ == ActionKind::kThrustTorques) {
      Command c;
      c.thrust_N = a[0];
      c.tau_B = Vec3(a[1], a[2], a[3]);
      return sim_.Step(c, periods_);
    }
    return sim_.StepRotorSpeeds(Vec4(a[0], a[1], a[2], a[3]), periods_);
  }

  // A terminal state: diverged, or the battery emptied (a scenario with `battery`).
  bool terminated() const {
    const SimExit e = sim_.status().exit;
    return e == SimExit::kDiverged || e == SimExit::kBatteryEmpty;
  }
  bool truncated() const { return sim_.status().exit == SimExit::kCompleted; }
  bool clipped() const { return sim_.last_command_saturated(); }
  const Observation& observation() const { return sim_.observation(); }
  const Simulation& simulation() const { return sim_; }
  int periods() const { return periods_; }

 private:
  Simulation sim_;
  ActionKind action_;
  int periods_;
};

// The action's bounds: the airframe's rotor-speed limits, and for thrust and torques the range
// the mixer can reach (every corner of the rotor-speed box through the rotor map).
std::pair<std::array<double, 4>, std::array<double, 4>> ActionBounds(const ScenarioParams& s,
                                                                     ActionKind action) {
  const double lo = s.airframe.min_rotor_speed();
  const double hi = s.airframe.max_rotor_speed();
  if (action == ActionKind::kRotorSpeeds) return {{lo, lo, lo, lo}, {hi, hi, hi, hi}};
  const Mixer mixer(s.airframe);
  std::array<double, 4> low, high;
  low.fill(std::numeric_limits<double>::infinity());
  high.fill(-std::numeric_limits<double>::infinity());
  for (int corner = 0; corner < 16; ++corner) {
    Vec4 omega;
    for (int i = 0; i < 4; ++i) omega[i] = (corner >> i) & 1 ? hi : lo;
    const Command c = mixer.Forward(omega);
    const double u[4] = {c.thrust_N, c.tau_B.x(), c.tau_B.y(), c.tau_B.z()};
    for (int i = 0; i < 4; ++i) {
      low[static_cast<std::size_t>(i)] = std::min(low[static_cast<std::size_t>(i)], u[i]);
      high[static_cast<std::size_t>(i)] = std::max(high[static_cast<std::size_t>(i)], u[i]);
    }
  }
  return {low, high};
}

// The action as 4 finite float64 values; ValueError naming the problem otherwise.
std::array<double, 4> ReadAction(const py::handle& action) {
  std::array<double, 4> a{};
  if (py::isinstance<py::array>(action)) {
    const auto arr = py::reinterpret_borrow<py::array>(action);
    const char kind = arr.dtype().kind();
    if (kind != 'f' && kind != 'i' && kind != 'u') {
      throw py::value_error(
          fmt::format("action: dtype {} is not a real number type; expected "
                      "float64 (or another float or integer dtype)",
                      std::string(py::str(arr.dtype()))));
    }
    if (arr.ndim() != 1 || arr.shape(0) != 4) {
      std::string shape;
      for (py::ssize_t i = 0; i < arr.ndim(); ++i) {
        shape += fmt::format("{}{}", i > 0 ? ", " : "", arr.shape(i));
      }
      throw py::value_error(fmt::format("action: shape ({}{}) is wrong; expected (4,)", shape,
                                        arr.ndim() == 1 ? "," : ""));
    }
    const auto f = py::array_t<double, py::array::forcecast>::ensure(action);
    for (int i = 0; i < 4; ++i) a[static_cast<std::size_t>(i)] = f.at(i);
  } else if (PyTuple_Check(action.ptr()) || PyList_Check(action.ptr())) {
    const auto seq = py::reinterpret_borrow<py::sequence>(action);
    if (seq.size() != 4) {
      throw py::value_error(fmt::format("action: {} values; expected 4 (shape (4,))", seq.size()));
    }
    for (std::size_t i = 0; i < 4; ++i) {
      const py::handle v = seq[i];
      if (PyBool_Check(v.ptr()) ||
          !(PyFloat_Check(v.ptr()) || PyLong_Check(v.ptr()) ||
            py::isinstance(v, py::module_::import("numbers").attr("Real")))) {
        throw py::value_error(fmt::format("action[{}]: {} is not a real number", i,
                                          std::string(py::str(py::type::of(v).attr("__name__")))));
      }
      a[i] = v.cast<double>();
    }
  } else {
    throw py::value_error(fmt::format("action: a {} is not an array of 4 numbers",
                                      std::string(py::str(py::type::of(action).attr("__name__")))));
  }
  for (std::size_t i = 0; i < 4; ++i) {
    if (!std::isfinite(a[i])) {
      throw py::value_error(fmt::format(
          "action[{}]: {} is not finite (action ({}, {}, {}, {})); nothing was integrated", i, a[i],
          a[0], a[1], a[2], a[3]));
    }
  }
  return a;
}

PyObject* NewArray(const double* values, Py_intptr_t n) {
  py::array_t<double> a(n);
  std::memcpy(a.mutable_data(), values, static_cast<std::size_t>(n) * sizeof(double));
  return a.release().ptr();
}

// rotorlab.env.QuadrotorEnv's core.
class EnvCore {
 public:
  EnvCore(const ScenarioHandle& scenario, const std::string& action,
          std::optional<std::uint64_t> seed)
      : scenario_(scenario.params),
        action_(ParseAction(action)),
        stepper_(scenario_, action_),
        next_seed_(seed.value_or(scenario_.seed)) {}

  py::tuple Reset(std::optional<std::uint64_t> seed) {
    const std::uint64_t s = seed.value_or(next_seed_);
    next_seed_ = s + 1;
    seed_ = s;
    stepper_.Reset(s);
    started_ = true;
    return py::make_tuple(Obs(), Info());
  }

  py::tuple Step(const py::handle& action) {
    if (!started_) throw std::logic_error("step() before reset(): call reset() first");
    if (done()) {
      throw std::logic_error(
          "step() after the episode ended (terminated or truncated): call reset()");
    }
    const std::array<double, 4> a = ReadAction(action);
    const Observation& o = stepper_.Step(a.data());
    return py::make_tuple(Obs(), PositionReward(o), stepper_.terminated(), stepper_.truncated(),
                          Info());
  }

  bool done() const { return stepper_.terminated() || stepper_.truncated(); }
  std::uint64_t seed() const { return seed_; }
  double time() const { return stepper_.simulation().time(); }
  int periods() const { return stepper_.periods(); }
  double control_period() const { return 1.0 / scenario_.rates.outer_hz; }
  double horizon() const { return scenario_.horizon_s; }
  std::string status() const { return SimExitName(stepper_.simulation().status().exit); }
  std::string reason() const { return DivergenceReasonName(stepper_.simulation().status().reason); }
  py::tuple bounds() const {
    const auto [lo, hi] = ActionBounds(scenario_, action_);
    return py::make_tuple(std::vector<double>(lo.begin(), lo.end()),
                          std::vector<double>(hi.begin(), hi.end()));
  }

 private:
  py::object Obs() const {
    double obs[kObsSize];
    WriteObservation(stepper_.observation(), obs);
    return py::reinterpret_steal<py::object>(NewArray(obs, kObsSize));
  }
  py::dict Info() const {
    const Observation& o = stepper_.observation();
    double truth[kTruthSize], ref[kReferenceSize];
    WriteTruth(o, truth);
    WriteReference(o, ref);
    py::dict info;
    info["t"] = o.control.t;
    info["truth"] = py::reinterpret_steal<py::object>(NewArray(truth, kTruthSize));
    info["reference"] = py::reinterpret_steal<py::object>(NewArray(ref, kReferenceSize));
    info["clipped"] = stepper_.clipped();
    return info;
  }

  ScenarioParams scenario_;
  ActionKind action_;
  Stepper stepper_;
  std::uint64_t next_seed_;
  std::uint64_t seed_ = 0;
  bool started_ = false;
};

// A fixed pool: Run(work) calls work(w) for w = 0..threads-1, w = 0 on the calling thread, and
// returns when every call has returned. Nothing is allocated per Run (no std::function). Waiting
// spins for up to kSpin before it sleeps on a condition variable: a step of a few hundred
// microseconds should not pay a sleeping thread's wake-up, and a pool left alone between steps
// (the caller's Python running) should not burn a core for long.
class WorkerPool {
 public:
  explicit WorkerPool(int threads) : threads_(std::max(1, threads)) {
    for (int w = 1; w < threads_; ++w) workers_.emplace_back([this, w] { Loop(w); });
  }
  ~WorkerPool() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_.store(true, std::memory_order_relaxed);
      generation_.fetch_add(1, std::memory_order_release);
    }
    start_.notify_all();
    for (auto& t : workers_) t.join();
  }
  int threads() const { return threads_; }

  template <class F>
  void Run(F& work) {
    if (threads_ == 1) {
      work(0);
      return;
    }
    // Type-erased by hand; published to the workers by the release of generation_.
    work_ = [](void* context, int w) { (*static_cast<F*>(context))(w); };
    context_ = &work;
    pending_.store(threads_ - 1, std::memory_order_relaxed);
    {
      std::lock_guard<std::mutex> lock(mutex_);  // a worker about to sleep sees it or is woken
      generation_.fetch_add(1, std::memory_order_release);
    }
    start_.notify_all();
    work(0);
    if (!SpinUntil([this] { return pending_.load(std::memory_order_acquire) == 0; })) {
      std::unique_lock<std::mutex> lock(mutex_);
      done_.wait(lock, [this] { return pending_.load(std::memory_order_acquire) == 0; });
    }
  }

 private:
  static constexpr auto kSpin = std::chrono::microseconds(100);

  template <class Done>
  static bool SpinUntil(Done done) {
    const auto until = std::chrono::steady_clock::now() + kSpin;
    for (int i = 1;; ++i) {
      if (done()) return true;
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();
#endif
      if (i % 64 == 0 && std::chrono::steady_clock::now() > until) return false;
    }
  }

  void Loop(int w) {
    std::uint64_t seen = 0;
    for (;;) {
      std::uint64_t g = seen;
      const auto fresh = [&] {
        g = generation_.load(std::memory_order_acquire);
        return g != seen;
      };
      if (!SpinUntil(fresh)) {
        std::unique_lock<std::mutex> lock(mutex_);
        start_.wait(lock, fresh);
      }
      seen = g;
      if (stop_.load(std::memory_order_relaxed)) return;
      work_(context_, w);
      if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
        std::lock_guard<std::mutex> lock(mutex_);  // the caller checks under it before sleeping
        done_.notify_one();
      }
    }
  }

  int threads_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  void (*work_)(void*, int) = nullptr;
  void* context_ = nullptr;
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<int> pending_{0};
  std::atomic<bool> stop_{false};
};

py::array NewMatrix(py::ssize_t rows, py::ssize_t cols) {
  py::array_t<double> a({rows, cols});
  std::fill(a.mutable_data(), a.mutable_data() + rows * cols, 0.0);
  return a;
}

// rotorlab.env.VecEnv's core: every array is allocated here once and rewritten in place by
// Step(); the returned tuple is the same object every time.
class VecEnvCore {
 public:
  VecEnvCore(const ScenarioHandle& scenario, int num_envs, const std::string& action, int threads)
      : scenario_(scenario.params), action_(ParseAction(action)) {
    if (num_envs < 1)
      throw py::value_error(fmt::format("num_envs: {} must be at least 1", num_envs));
    if (threads < 0)
      throw py::value_error(fmt::format("threads: {} must be at least 1 (0 = all cores)", threads));
    const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const int t = std::min(threads > 0 ? threads : hw, num_envs);
    n_ = num_envs;
    {
      py::gil_scoped_release release;
      envs_.reserve(static_cast<std::size_t>(n_));
      for (int i = 0; i < n_; ++i) envs_.push_back(std::make_unique<Stepper>(scenario_, action_));
    }
    seeds_.assign(static_cast<std::size_t>(n_), 0);
    episodes_.assign(static_cast<std::size_t>(n_), 0);
    obs_ = NewMatrix(n_, kObsSize);
    final_obs_ = NewMatrix(n_, kObsSize);
    truth_ = NewMatrix(n_, kTruthSize);
    actions_ = NewMatrix(n_, 4);
    rewards_ = py::array_t<double>(n_);
    terminated_ = py::array_t<bool>(n_);
    truncated_ = py::array_t<bool>(n_);
    final_mask_ = py::array_t<bool>(n_);
    clipped_ = py::array_t<bool>(n_);
    std::fill_n(static_cast<double*>(rewards_.mutable_data()), n_, 0.0);
    for (py::array* a : {&terminated_, &truncated_, &final_mask_, &clipped_}) {
      std::fill_n(static_cast<bool*>(a->mutable_data()), n_, false);
    }
    info_["final_observation"] = final_obs_;
    info_["_final_observation"] = final_mask_;
    info_["truth"] = truth_;
    info_["clipped"] = clipped_;
    step_result_ = py::make_tuple(obs_, rewards_, terminated_, truncated_, info_);
    const auto doubles = [](py::array& a) { return static_cast<double*>(a.mutable_data()); };
    const auto flags = [](py::array& a) { return static_cast<bool*>(a.mutable_data()); };
    obs_data_ = doubles(obs_);
    final_obs_data_ = doubles(final_obs_);
    truth_data_ = doubles(truth_);
    rewards_data_ = doubles(rewards_);
    terminated_data_ = flags(terminated_);
    truncated_data_ = flags(truncated_);
    final_mask_data_ = flags(final_mask_);
    clipped_data_ = flags(clipped_);
    // About eight chunks per thread: small enough to balance, large enough to share few lines.
    chunk_ = std::max(1, n_ / (8 * t));
    pool_ = std::make_unique<WorkerPool>(t);
  }

  py::tuple Reset(std::uint64_t seed) {
    base_seed_ = seed;
    {
      py::gil_scoped_release release;
      next_.store(0, std::memory_order_relaxed);
      auto work = [&](int) {
        for (auto [lo, hi] = NextChunk(); lo < hi; std::tie(lo, hi) = NextChunk()) {
          for (int i = lo; i < hi; ++i) {
            const auto k = static_cast<std::size_t>(i);
            episodes_[k] = 0;
            seeds_[k] = seed + static_cast<std::uint64_t>(i);
            const Observation& o = envs_[k]->Reset(seeds_[k]);
            WriteObservation(o, obs_data_ + i * kObsSize);
            WriteTruth(o, truth_data_ + i * kTruthSize);
            final_mask_data_[i] = false;
            clipped_data_[i] = false;
          }
        }
      };
      pool_->Run(work);
    }
    started_ = true;
    return py::make_tuple(obs_, info_);
  }

  // `actions` (N, 4) float64; every value is checked before any environment steps.
  const py::tuple& Step(const py::handle& actions) {
    if (!started_) throw std::logic_error("step() before reset(): call reset() first");
    if (!py::isinstance<py::array>(actions)) {
      throw py::value_error(
          fmt::format("actions: a {} is not a float64 array of shape ({}, 4)",
                      std::string(py::str(py::type::of(actions).attr("__name__"))), n_));
    }
    const auto arr = py::reinterpret_borrow<py::array>(actions);
    if (!arr.dtype().is(py::dtype::of<double>())) {
      throw py::value_error(fmt::format("actions: dtype {}; expected float64 (shape ({}, 4))",
                                        std::string(py::str(arr.dtype())), n_));
    }
    if (arr.ndim() != 2 || arr.shape(0) != n_ || arr.shape(1) != 4) {
      std::string shape;
      for (py::ssize_t i = 0; i < arr.ndim(); ++i) {
        shape += fmt::format("{}{}", i > 0 ? ", " : "", arr.shape(i));
      }
      throw py::value_error(fmt::format("actions: shape ({}{}) is wrong; expected ({}, 4)", shape,
                                        arr.ndim() == 1 ? "," : "", n_));
    }
    const auto* data = static_cast<const char*>(arr.data());
    const py::ssize_t s0 = arr.strides(0), s1 = arr.strides(1);
    auto at = [&](int i, int j) {
      return *reinterpret_cast<const double*>(data + i * s0 + j * s1);
    };
    for (int i = 0; i < n_; ++i) {
      for (int j = 0; j < 4; ++j) {
        if (!std::isfinite(at(i, j))) {
          throw py::value_error(fmt::format(
              "actions[{}, {}]: {} is not finite; nothing was integrated", i, j, at(i, j)));
        }
      }
    }
    {
      py::gil_scoped_release release;
      next_.store(0, std::memory_order_relaxed);
      auto work = [&](int) {
        for (auto [lo, hi] = NextChunk(); lo < hi; std::tie(lo, hi) = NextChunk()) {
          for (int i = lo; i < hi; ++i) {
            const double a[4] = {at(i, 0), at(i, 1), at(i, 2), at(i, 3)};
            StepOne(i, a);
          }
        }
      };
      pool_->Run(work);
    }
    return step_result_;
  }

  int num_envs() const { return n_; }
  int threads() const { return pool_->threads(); }
  int periods() const { return envs_.front()->periods(); }
  py::array actions() const { return actions_; }
  py::array seeds() const {
    py::array_t<std::uint64_t> out(n_);
    std::copy(seeds_.begin(), seeds_.end(), out.mutable_data());
    return out;
  }
  py::tuple bounds() const {
    const auto [lo, hi] = ActionBounds(scenario_, action_);
    return py::make_tuple(std::vector<double>(lo.begin(), lo.end()),
                          std::vector<double>(hi.begin(), hi.end()));
  }

 private:
  // The next chunk of environments for whichever thread asks: a thread the scheduler holds back
  // does less, the others more (which environment a thread steps never changes its numbers).
  std::pair<int, int> NextChunk() {
    const int lo = next_.fetch_add(chunk_, std::memory_order_relaxed);
    return {std::min(lo, n_), std::min(lo + chunk_, n_)};
  }

  void StepOne(int i, const double* a) {
    Stepper& env = *envs_[static_cast<std::size_t>(i)];
    const Observation& o = env.Step(a);
    rewards_data_[i] = PositionReward(o);
    const bool term = env.terminated(), trunc = env.truncated();
    terminated_data_[i] = term;
    truncated_data_[i] = trunc;
    clipped_data_[i] = env.clipped();
    WriteTruth(o, truth_data_ + i * kTruthSize);
    final_mask_data_[i] = term || trunc;
    if (term || trunc) {
      // Autoreset: the final observation goes to info, the next episode's first to obs.
      WriteObservation(o, final_obs_data_ + i * kObsSize);
      const auto k = static_cast<std::size_t>(i);
      ++episodes_[k];
      seeds_[k] = base_seed_ + static_cast<std::uint64_t>(i) +
                  episodes_[k] * static_cast<std::uint64_t>(n_);
      WriteObservation(env.Reset(seeds_[k]), obs_data_ + i * kObsSize);
    } else {
      WriteObservation(o, obs_data_ + i * kObsSize);
    }
  }

  ScenarioParams scenario_;
  ActionKind action_;
  int n_ = 0;
  std::vector<std::unique_ptr<Stepper>> envs_;
  std::vector<std::uint64_t> seeds_;
  std::vector<std::uint64_t> episodes_;
  std::uint64_t base_seed_ = 0;
  bool started_ = false;
  py::array obs_, final_obs_, truth_, actions_, rewards_, terminated_, truncated_, final_mask_,
      clipped_;
  // Their buffers, for the worker threads (which never touch a Python object): the arrays are
  // ours and cannot be resized while we hold them.
  double *obs_data_ = nullptr, *final_obs_data_ = nullptr, *truth_data_ = nullptr,
         *rewards_data_ = nullptr;
  bool *terminated_data_ = nullptr, *truncated_data_ = nullptr, *final_mask_data_ = nullptr,
       *clipped_data_ = nullptr;
  py::dict info_;
  py::tuple step_result_;
  std::atomic<int> next_{0};
  int chunk_ = 1;
  std::unique_ptr<WorkerPool> pool_;
};

}  // namespace

void DefineEnv(py::module_& m) {
  m.attr("OBSERVATION_NAMES") = ObservationNames();
  m.attr("TRUTH_NAMES") = TruthNames();
  m.attr("REFERENCE_NAMES") = ReferenceNames();
  py::class_<EnvCore>(m, "EnvCore")
      .def(py::init<const ScenarioHandle&, const std::string&, std::optional<std::uint64_t>>(),
           py::arg("scenario"), py::arg("action"), py::arg("seed"))
      .def("reset", &EnvCore::Reset, py::arg("seed"))
      .def("step", &EnvCore::Step, py::arg("action"))
      .def_property_readonly("done", &EnvCore::done)
      .def_property_readonly("seed", &EnvCore::seed)
      .def_property_readonly("time", &EnvCore::time)
      .def_property_readonly("periods", &EnvCore::periods)
      .def_property_readonly("control_period", &EnvCore::control_period)
      .def_property_readonly("horizon", &EnvCore::horizon)
      .def_property_readonly("status", &EnvCore::status)
      .def_property_readonly("reason", &EnvCore::reason)
      .def("bounds", &EnvCore::bounds);
  py::class_<VecEnvCore>(m, "VecEnvCore")
      .def(py::init<const ScenarioHandle&, int, const std::string&, int>(), py::arg("scenario"),
           py::arg("num_envs"), py::arg("action"), py::arg("threads"))
      .def("reset", &VecEnvCore::Reset, py::arg("seed"))
      .def("step", &VecEnvCore::Step, py::arg("actions"), py::return_value_policy::reference)
      .def_property_readonly("num_envs", &VecEnvCore::num_envs)
      .def_property_readonly("threads", &VecEnvCore::threads)
      .def_property_readonly("periods", &VecEnvCore::periods)
      .def_property_readonly("actions", &VecEnvCore::actions)
      .def_property_readonly("seeds", &VecEnvCore::seeds)
      .def("bounds", &VecEnvCore::bounds);
}

}  // namespace rotorlab::python
