// Python controllers in the loop (docs/python.md "Your controller in Python"), simulate() and
// run_experiment().
//
// A Python controller is a C++ Controller like every other (PythonController below): the
// simulator times its Compute() for M9, the mixer clips its command, the metrics and summaries
// score its runs. Compute() takes the GIL, fills the observation dict with fresh NumPy arrays,
// calls the object's compute(obs) and reads four floats back. Runs release the GIL, so an
// experiment's worker threads fly Python controllers side by side, serialised on the GIL only
// while Python runs; each run gets its own copy (copy.deepcopy) of the object, so no state is
// shared between runs and the results do not depend on the thread count.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "module.h"
#include "rotorlab/config/builtin.h"
#include "rotorlab/config/experiment_reader.h"
#include "rotorlab/config/scenario_reader.h"
#include "rotorlab/control/controller_registry.h"
#include "rotorlab/core/params.h"
#include "rotorlab/core/rotation.h"
#include "rotorlab/core/state.h"
#include "rotorlab/experiment/runner.h"
#include "rotorlab/experiment/summary.h"
#include "rotorlab/experiment/timing.h"
#include "rotorlab/io/experiment_writer.h"
#include "rotorlab/io/file_writer.h"
#include "rotorlab/io/output_folder.h"
#include "rotorlab/io/run_output.h"
#include "rotorlab/io/trace_writer.h"
#include "rotorlab/plugin/plugin_loader.h"
#include "rotorlab/sim/simulator.h"
#include "rotorlab/version.h"
#include "rotorlab_version.h"

namespace rotorlab::python {
namespace {

// ---- the python controller kind ----

// The scenario's record of a Python controller: which class it was (the object itself comes
// with the call that flies it). `controller: {name: python, class: mymodule.MyPd}` in a resolved
// scenario.yaml.
struct PythonControllerParams {
  std::string python_class;

  static void Declare(ParamDeclaration<PythonControllerParams>& d) {
    d.Field("class", &PythonControllerParams::python_class)
        .Doc(
            "the Python class of the controller object (a record: the object comes with the "
            "rotorlab.simulate or run_experiment call that flies it)");
  }
};

// Thrown out of a run by a failing Python controller; its what() is the whole message.
class PythonControllerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "TypeName: message" of the Python error being handled (GIL held).
std::string DescribePythonError(const py::error_already_set& e) {
  std::string type = "Exception";
  try {
    type = py::str(e.type().attr("__name__"));
  } catch (const py::error_already_set&) {
  }
  std::string text;
  try {
    text = py::str(e.value());
  } catch (const py::error_already_set&) {
  }
  return text.empty() ? type : fmt::format("{}: {}", type, text);
}

// Interned keys of the observation dicts.
struct ObsKeys {
  py::str t{"t"}, outer_tick{"outer_tick"}, position{"position"}, velocity{"velocity"},
      euler{"euler"}, body_rates{"body_rates"}, position_ref{"position_ref"},
      velocity_ref{"velocity_ref"}, acceleration_ref{"acceleration_ref"}, yaw_ref{"yaw_ref"},
      disturbance_estimate{"disturbance_estimate"}, truth{"truth"};
};

const ObsKeys& Keys() {
  static const ObsKeys* keys = new ObsKeys();  // never destroyed: it outlives the interpreter
  return *keys;
}

// A fresh 1-D float64 array holding `n` values (NumPy's own constructor: a fraction of
// py::array_t's setup cost, which matters at 500 calls per simulated second).
PyObject* NewVector(const double* values, Py_intptr_t n) {
  auto& api = py::detail::npy_api::get();
  PyObject* descr = api.PyArray_DescrFromType_(py::detail::npy_api::NPY_DOUBLE_);
  PyObject* array =
      api.PyArray_NewFromDescr_(api.PyArray_Type_, descr, 1, &n, nullptr, nullptr, 0, nullptr);
  if (array == nullptr) throw py::error_already_set();
  std::memcpy(py::detail::array_proxy(array)->data, values, static_cast<std::size_t>(n) * 8);
  return array;
}

void SetItem(PyObject* dict, const py::str& key, PyObject* value) {
  if (value == nullptr) throw py::error_already_set();
  const int rc = PyDict_SetItem(dict, key.ptr(), value);
  Py_DECREF(value);
  if (rc != 0) throw py::error_already_set();
}

// GIL for the calling thread, keeping its Python thread state alive between calls (constructed
// on the thread that flies the run; see PythonController).
class ThreadStateKeeper {
 public:
  ThreadStateKeeper() {
    py::gil_scoped_acquire gil;
    gil.inc_ref();  // one count beyond this scope: the state lives until the destructor
  }
  ~ThreadStateKeeper() {
    py::gil_scoped_acquire gil;
    gil.dec_ref();  // the scope's own count ends it (on a thread Python did not start)
  }
};

}  // namespace

// A Python object with compute(obs) (and optionally reset(scenario)) as a Controller. Built and
// destroyed on the thread that flies its run (ExecuteRun and simulate() do both); any thread may
// hold the GIL or not when it is called.
class PythonController final : public Controller, public SimulationAware {
 public:
  // `object` is used as given (simulate) or as a template copied with copy.deepcopy (experiment
  // runs). `scenario` is the run's resolved scenario, passed to reset().
  PythonController(py::object object, std::string label, const ScenarioParams& scenario, bool copy)
      : label_(std::move(label)), scenario_params_(scenario) {
    py::gil_scoped_acquire gil;
    try {
      object_ = copy ? py::module_::import("copy").attr("deepcopy")(object) : object;
      compute_ = object_.attr("compute");
      if (py::hasattr(object_, "reset")) reset_ = object_.attr("reset");
      scenario_ = py::module_::import("rotorlab")
                      .attr("Scenario")
                      .attr("_from_core")(ScenarioHandle{"", {}, scenario});
    } catch (const py::error_already_set& e) {
      const std::string message =
          fmt::format("controller '{}': {}", label_, DescribePythonError(e));
      ReleaseObjects();  // while the GIL is held: the members' destructors run without it
      throw PythonControllerError(message);
    }
  }

  ~PythonController() override {
    py::gil_scoped_acquire gil;
    ReleaseObjects();
  }

  void AttachSimulation(const Simulation& simulation) override { simulation_ = &simulation; }

  // The Python exception behind the last failure (for simulate's `raise ... from`), or None.
  py::object TakeError() {
    py::object e = std::move(error_);
    error_ = py::object();
    return e;
  }

 private:
  // Drops every Python reference (GIL held).
  void ReleaseObjects() {
    object_ = py::object();
    compute_ = py::object();
    reset_ = py::object();
    scenario_ = py::object();
    error_ = py::object();
    obs_cache_ = ObsCache{};
  }

  [[noreturn]] void Fail(std::string message) {
    throw PythonControllerError(fmt::format("controller '{}': {}", label_, message));
  }

  [[noreturn]] void FailPython(py::error_already_set& e) {
    const std::string text = DescribePythonError(e);
    error_ = e.value();
    Fail(text);
  }

  // The observation of this call, in the dicts and arrays of the last one wherever the controller
  // kept no reference to them (so nothing it holds ever changes under it), fresh otherwise.
  PyObject* FillObservation(const ControlInput& in) {
    const ObsKeys& k = Keys();
    ObsCache& c = obs_cache_;
    // Ours alone: the obs dict (one reference, ours), the truth dict (ours and obs's), each array
    // (ours and its dict's), with the keys and buffers we made. Anything else: the controller
    // kept or changed it, and it gets new objects.
    bool reuse = c.obs && Py_REFCNT(c.obs.ptr()) == 1 && PyDict_GET_SIZE(c.obs.ptr()) == 12 &&
                 Py_REFCNT(c.truth.ptr()) == 2 && PyDict_GET_SIZE(c.truth.ptr()) == 4;
    if (!reuse) {
      c.obs = py::reinterpret_steal<py::object>(PyDict_New());
      c.truth = py::reinterpret_steal<py::object>(PyDict_New());
      if (!c.obs || !c.truth) throw py::error_already_set();
      for (auto& a : c.arrays) a = py::object();
      SetItem(c.obs.ptr(), k.truth, (Py_INCREF(c.truth.ptr()), c.truth.ptr()));
    }
    const Vec3 euler_true = simulation_ != nullptr
                                ? Vec3(simulation_->state()[state_index::kEuler],
                                       simulation_->state()[state_index::kEuler + 1],
                                       WrapAngle(simulation_->state()[state_index::kEuler + 2]))
                                : Vec3::Zero();
    const StateVector x = simulation_ != nullptr ? simulation_->state() : StateVector::Zero();
    const double dhat[6] = {in.dhat.translational.x(), in.dhat.translational.y(),
                            in.dhat.translational.z(), in.dhat.rotational.x(),
                            in.dhat.rotational.y(),    in.dhat.rotational.z()};
    const Vec3 p_true = Position(x), v_true = Velocity(x), w_true = BodyRate(x);
    const struct {
      const py::str& key;
      bool in_truth;
      const double* values;
      Py_intptr_t n;
    } fields[ObsCache::kArrays] = {
        {k.position, false, in.state.p_W.data(), 3},
        {k.velocity, false, in.state.v_W.data(), 3},
        {k.euler, false, in.state.euler.data(), 3},
        {k.body_rates, false, in.state.w_B.data(), 3},
        {k.position_ref, false, in.ref.p_W.data(), 3},
        {k.velocity_ref, false, in.ref.v_W.data(), 3},
        {k.acceleration_ref, false, in.ref.a_W.data(), 3},
        {k.disturbance_estimate, false, dhat, 6},
        {k.position, true, p_true.data(), 3},
        {k.velocity, true, v_true.data(), 3},
        {k.euler, true, euler_true.data(), 3},
        {k.body_rates, true, w_true.data(), 3},
    };
    for (std::size_t i = 0; i < ObsCache::kArrays; ++i) {
      py::object& a = c.arrays[i];
      const auto bytes = static_cast<std::size_t>(fields[i].n) * sizeof(double);
      if (a && Py_REFCNT(a.ptr()) == 2 && py::detail::array_proxy(a.ptr())->data == c.data[i]) {
        std::memcpy(c.data[i], fields[i].values, bytes);
        continue;
      }
      a = py::reinterpret_steal<py::object>(NewVector(fields[i].values, fields[i].n));
      c.data[i] = py::detail::array_proxy(a.ptr())->data;
      SetItem(fields[i].in_truth ? c.truth.ptr() : c.obs.ptr(), fields[i].key,
              (Py_INCREF(a.ptr()), a.ptr()));
    }
    SetItem(c.obs.ptr(), k.t, PyFloat_FromDouble(in.t));
    SetItem(c.obs.ptr(), k.outer_tick, PyBool_FromLong(in.outer_tick ? 1 : 0));
    SetItem(c.obs.ptr(), k.yaw_ref, PyFloat_FromDouble(in.ref.yaw));
    return c.obs.ptr();
  }

  Command DoCompute(const ControlInput& in) override {
    py::gil_scoped_acquire gil;
    try {
      PyObject* obs = FillObservation(in);
      const py::object out =
          py::reinterpret_steal<py::object>(PyObject_CallOneArg(compute_.ptr(), obs));
      if (!out) throw py::error_already_set();
      return ReadCommand(out);
    } catch (py::error_already_set& e) {
      FailPython(e);
    }
  }

  Command ReadCommand(const py::handle& out) {
    double u[4];
    PyObject* o = out.ptr();
    if (o == Py_None) {
      Fail(
          "compute() returned None; expected a sequence of 4 numbers (U1 [N], tau_x, tau_y, "
          "tau_z [N m])");
    }
    if (PyTuple_Check(o) || PyList_Check(o)) {
      const Py_ssize_t n = PySequence_Fast_GET_SIZE(o);
      if (n != 4)
        Fail(fmt::format(
            "compute() returned {} values; expected 4 (U1 [N], tau_x, tau_y, tau_z [N m])", n));
      PyObject** items = PySequence_Fast_ITEMS(o);
      for (int i = 0; i < 4; ++i) {
        u[i] = PyFloat_AsDouble(items[i]);
        if (u[i] == -1.0 && PyErr_Occurred()) throw py::error_already_set();
      }
    } else {
      const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(out);
      if (!a) {
        Fail(
            fmt::format("compute() returned {}; expected a sequence of 4 numbers (U1 [N], "
                        "tau_x, tau_y, tau_z [N m])",
                        std::string(py::str(py::type::of(out).attr("__name__")))));
      }
      if (a.ndim() != 1 || a.shape(0) != 4) {
        std::string shape = "(";
        for (py::ssize_t i = 0; i < a.ndim(); ++i) {
          shape += fmt::format("{}{}", i > 0 ? ", " : "", a.shape(i));
        }
        shape += a.ndim() == 1 ? ",)" : ")";
        Fail(
            fmt::format("compute() returned an array of shape {}; expected shape (4,) (U1 [N], "
                        "tau_x, tau_y, tau_z [N m])",
                        shape));
      }
      for (int i = 0; i < 4; ++i) u[i] = a.at(i);
    }
    for (int i = 0; i < 4; ++i) {
      if (!std::isfinite(u[i])) {
        Fail(fmt::format("compute() returned a non-finite command ({}, {}, {}, {}) at t = {} s",
                         u[0], u[1], u[2], u[3],
                         simulation_ != nullptr ? simulation_->time() : 0.0));
      }
    }
    Command c;
    c.thrust_N = u[0];
    c.tau_B = Vec3(u[1], u[2], u[3]);
    return c;
  }

  void DoReset() override {
    if (!reset_) return;
    py::gil_scoped_acquire gil;
    try {
      reset_(scenario_);
    } catch (py::error_already_set& e) {
      FailPython(e);
    }
  }

  std::unique_ptr<Controller> DoClone() const override {
    py::gil_scoped_acquire gil;
    return std::make_unique<PythonController>(object_, label_, scenario_params_, true);
  }

  std::string_view DoName() const override { return label_; }

  // The last observation's objects (FillObservation).
  struct ObsCache {
    static constexpr std::size_t kArrays = 12;
    py::object obs, truth;
    std::array<py::object, kArrays> arrays;
    std::array<char*, kArrays> data{};
  };

  ThreadStateKeeper thread_state_;  // first: alive before and after every Python object below
  std::string label_;
  ScenarioParams scenario_params_;
  py::object object_, compute_, reset_, scenario_, error_;
  ObsCache obs_cache_;
  const Simulation* simulation_ = nullptr;
};

namespace {

std::string PythonClassName(const py::handle& object) {
  const py::handle type = py::type::of(object);
  const std::string module = py::str(type.attr("__module__"));
  const std::string name = py::str(type.attr("__qualname__"));
  return module.empty() ? name : module + "." + name;
}

void RequireCompute(const py::handle& object, const std::string& label) {
  if (!py::hasattr(object, "compute") || !PyCallable_Check(object.attr("compute").ptr())) {
    RaiseConfigError(fmt::format(
        "controllers: {}: a {} has no compute(obs) method; a controller is a registered name or "
        "an object with compute(obs) -> 4 floats",
        label, std::string(py::str(py::type::of(object).attr("__name__")))));
  }
}

// Raises rotorlab.ControllerError(message), chained to `cause` when there is one.
[[noreturn]] void RaiseControllerError(const std::string& message, py::object cause) {
  if (cause && !cause.is_none()) {
    py::object error = ControllerErrorType()(message);
    PyErr_SetObject(ControllerErrorType().ptr(), error.ptr());
    // Chain: the Python traceback of the controller's own error stays reachable.
    PyException_SetCause(error.ptr(), cause.release().ptr());
    throw py::error_already_set();
  }
  PyErr_SetString(ControllerErrorType().ptr(), message.c_str());
  throw py::error_already_set();
}

py::object LogColumns(std::shared_ptr<SimLog> log) {
  // Views on the log's own storage: one read-only float64 array per log.csv column, kept alive by
  // a capsule that owns the log.
  auto* holder = new std::shared_ptr<SimLog>(std::move(log));
  py::capsule owner(holder, [](void* p) { delete static_cast<std::shared_ptr<SimLog>*>(p); });
  py::dict columns;
  const SimLog& l = **holder;
  for (std::size_t c = 0; c < kLogColumnCount; ++c) {
    const auto column = l.column(static_cast<LogColumn>(c));
    py::array_t<double> a({static_cast<py::ssize_t>(column.size())}, {8}, column.data(), owner);
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    columns[py::str(std::string(LogColumnTable()[c].name))] = std::move(a);
  }
  return columns;
}

// simulate(): one run, exactly `rotorlab simulate`'s, returned as (columns, summary dict).
py::tuple Simulate(const ScenarioHandle& handle, py::object controller, std::string label,
                   std::optional<std::int64_t> seed, std::optional<std::string> out) {
  ScenarioParams scenario = handle.params;
  if (seed) {
    if (*seed < 0) {
      RaiseConfigError(fmt::format("--seed: seed: {} must be a non-negative integer", *seed));
    }
    scenario.seed = static_cast<std::uint64_t>(*seed);
  }
  std::unique_ptr<Controller> owned;
  PythonController* python = nullptr;
  if (!controller.is_none()) {
    RequireCompute(controller, label);
    scenario = WithPythonController(scenario, PythonClassName(controller));
    auto p = std::make_unique<PythonController>(controller, label, scenario, false);
    python = p.get();
    owned = std::move(p);
  } else {
    owned = MakeScenarioController(scenario);
  }
  auto log = std::make_shared<SimLog>();
  SimResult result;
  std::string failure;
  {
    py::gil_scoped_release release;
    try {
      result = rotorlab::Simulate(scenario, *owned, *log);
    } catch (const PythonControllerError& e) {
      failure = e.what();
    }
  }
  if (!failure.empty()) {
    py::object cause = python->TakeError();
    owned.reset();
    RaiseControllerError(failure + " (the run was abandoned; nothing written)", cause);
  }
  owned.reset();
  io::RunOutputInfo info;
  info.scenario_file = handle.source.empty() ? scenario.name : handle.source;
  info.git = ROTORLAB_GIT_DESCRIBE;
  // The folder, as `rotorlab simulate` opens it (io/output_folder.h); only now, so that a run
  // that failed leaves nothing behind.
  std::unique_ptr<io::OutputFolder> folder;
  if (out) {
    try {
      folder = io::OpenRunFolder(*out, {handle.source}, "out");
    } catch (const io::FolderRefused& e) {
      RaiseConfigError(e.what());
    }
  }
  nlohmann::json summary;
  {
    py::gil_scoped_release release;
    summary = io::RunSummaryJson(scenario, result, *log, info);
    if (out) io::WriteRunOutputs(*out, scenario, result, *log, info);
  }
  return py::make_tuple(LogColumns(log), JsonToPython(summary), DumpScenarioYaml(scenario));
}

// ---- run_experiment ----

// The experiment folder `rotorlab run --out` writes (docs/experiment-output.md), for the runs of
// one run_experiment call: manifest.json, runs/<scenario>/<controller>/seed-<n>/result.json and
// scenario.yaml, the first seed's trace.csv and trace_window.csv, and once every run is done
// metrics.csv, summary.json and summary.md, each file written atomically through io/.
class ExperimentFolder {
 public:
  ExperimentFolder(std::filesystem::path out, const ExperimentPlan& plan, std::string source,
                   std::vector<std::string> overrides, int jobs, bool overwrite)
      : out_(std::move(out)),
        plan_(plan),
        source_(std::move(source)),
        overrides_(std::move(overrides)),
        jobs_(jobs) {
    namespace fs = std::filesystem;
    const fs::path manifest = out_ / "manifest.json";
    // The folder as `rotorlab run --out` opens it (io/output_folder.h): locked until the call
    // returns, refused unless rotorlab made it; overwrite=True removes only the files it lists.
    io::FolderRequest request;
    request.kind = "experiment";
    request.config_hash = plan.config_hash;
    request.overwrite = overwrite;
    request.overwrite_flag = "overwrite=True";
    request.out_flag = "out";
    if (fs::exists(source_)) request.inputs.emplace_back(source_);
    try {
      folder_ = io::OutputFolder::Open(out_, request);
    } catch (const io::FolderRefused& e) {
      RaiseConfigError(e.what());
    }
    started_ = io::UtcNow();
    fs::create_directories(out_);
    io::WriteJsonAtomic(manifest, Manifest("running"));
  }

  std::filesystem::path RunDir(const RunSpec& run) const {
    return io::RunDirectory(out_, run, false);
  }

  // A finished run (serialised by the runner).
  void RunDone(const RunRecord& record, const SimLog& log) {
    const RunSpec& run = plan_.runs[record.index];
    const std::filesystem::path dir = RunDir(run);
    std::filesystem::create_directories(dir);
    if (run.seed() == plan_.seeds.front()) io::WriteRunTraces(dir, run.params, log);
    io::WriteFileAtomic(dir / "scenario.yaml", DumpScenarioYaml(run.params));
    io::WriteJsonAtomic(dir / "result.json", io::RunResultJson(record, plan_.config_hash));
  }

  void Finish(const std::vector<RunRecord>& records, const ExperimentSummary* summary,
              const std::string& status) {
    nlohmann::json files;
    if (summary != nullptr) {
      const std::string metrics = io::FormatMetricsCsv(records);
      const std::string summary_text = io::FormatJson(io::SummaryToJson(plan_, *summary));
      const std::string markdown = io::FormatSummaryMarkdown(plan_, *summary);
      io::WriteFileAtomic(out_ / "metrics.csv", metrics);
      io::WriteFileAtomic(out_ / "summary.json", summary_text);
      io::WriteFileAtomic(out_ / "summary.md", markdown);
      files = io::ResultFilesJson(metrics, summary_text, markdown);
    }
    nlohmann::json m = Manifest(status);
    if (!files.is_null()) m["files"] = files;
    m["runs_done"] = records.size();
    m["ended_utc"] = io::UtcNow();
    io::WriteJsonAtomic(out_ / "manifest.json", m);
  }

 private:
  nlohmann::json Manifest(const std::string& status) const {
    nlohmann::json studies = nlohmann::json::array();
    for (const auto& s : plan_.studies) studies.push_back(s.name);
    nlohmann::json plugins = nlohmann::json::array();
    for (const LoadedPlugin* p : LoadedPlugins()) {
      plugins.push_back(
          {{"path", p->path}, {"content_hash", p->content_hash}, {"kinds", p->kinds}});
    }
    return {{"experiment", plan_.name},
            {"source", source_},
            {"command", "python run_experiment"},
            {"config_hash", plan_.config_hash},
            {"seeds", plan_.seeds},
            {"runs", plan_.runs.size()},
            {"groups", plan_.groups.size()},
            {"studies", studies},
            {"overrides", overrides_},
            {"jobs", jobs_},
            {"started_utc", started_},
            {"status", status},
            {"rotorlab_version", std::string(VersionString())},
            {"git", ROTORLAB_GIT_DESCRIBE},
            {"compiler", ROTORLAB_COMPILER},
            {"build_type", ROTORLAB_BUILD_TYPE},
            {"cxx_flags", ROTORLAB_CXX_FLAGS},
            {"python", std::string(py::str(py::module_::import("sys").attr("version")))},
            {"plugins", plugins}};
  }

  std::filesystem::path out_;
  const ExperimentPlan& plan_;
  std::string source_;
  std::vector<std::string> overrides_;
  int jobs_;
  std::string started_;
  std::unique_ptr<io::OutputFolder> folder_;  // the lock and the journal
};

struct Failure {
  std::size_t index;
  std::string message;
};

ExperimentPlan LoadPlan(const std::string& experiment, const ExperimentLoadOptions& load) {
  try {
    if (!std::filesystem::exists(experiment) && FindBuiltinExperiment(experiment) != nullptr) {
      return LoadBuiltinExperiment(experiment, load);
    }
    return LoadExperimentFile(experiment, load);
  } catch (const ConfigError& e) {
    RaiseConfigError(e.what());
  }
}

// run_experiment(): returns {metrics_csv, summary, failures}; raises for bad input.
py::dict RunExperiment(const std::string& experiment, std::optional<int> seed_count,
                       std::optional<std::vector<std::uint64_t>> seeds, int jobs,
                       const std::vector<std::string>& overrides, std::optional<std::string> out,
                       bool overwrite,
                       const std::vector<std::pair<std::string, py::object>>& extra) {
  // The CLI's messages for the same values (apps/rotorlab/integer_options.h).
  if (jobs < 0) {
    RaiseConfigError(fmt::format("--jobs: {} is out of range: valid values are 0 to {}", jobs,
                                 std::numeric_limits<int>::max()));
  }
  if (seed_count && *seed_count < 1) {
    RaiseConfigError(fmt::format("--seeds: {} is out of range: valid values are 1 to {}",
                                 *seed_count, std::numeric_limits<int>::max()));
  }
  ExperimentLoadOptions load;
  load.seed_count = seed_count;
  load.seeds = seeds;
  load.overrides = overrides;
  std::map<std::string, py::object> python_objects;
  for (const auto& [label, value] : extra) {
    ControllerDefinition def;
    def.label = label;
    if (py::isinstance<py::str>(value)) {
      def.controller = std::string(py::str(value));
    } else {
      RequireCompute(value, label);
      def.controller = "python";
      def.set.push_back(fmt::format("controller.class=\"{}\"", PythonClassName(value)));
      python_objects.emplace(label, value);
    }
    load.extra_controllers.push_back(std::move(def));
  }
  const ExperimentPlan plan = LoadPlan(experiment, load);
  for (const ExperimentStudy& study : plan.studies) {
    if (study.tuning) {
      RaiseConfigError(fmt::format(
          "{}: study '{}' is tuned before it runs, which `rotorlab run` does (its tuning phase is "
          "the CLI's); run it with the CLI, or give the tuned controller file it writes",
          experiment, study.name));
    }
  }
  for (const RunSpec& run : plan.runs) {
    if (run.params.controller.Holds<PythonControllerParams>() &&
        !python_objects.contains(run.controller)) {
      RaiseConfigError(fmt::format(
          "{}: controller label '{}' is of kind 'python' but no Python object was given for it "
          "(run_experiment(controllers={{'{}': obj}}))",
          experiment, run.controller, run.controller));
    }
  }

  std::optional<ExperimentFolder> folder;
  if (out) folder.emplace(*out, plan, experiment, overrides, jobs, overwrite);

  std::vector<Failure> failures;
  std::vector<RunRecord> records;
  RunnerOptions runner;
  runner.jobs = jobs;
  runner.make_controller = [&](const RunSpec& run) -> std::unique_ptr<Controller> {
    if (!run.params.controller.Holds<PythonControllerParams>()) {
      return MakeScenarioController(run.params);
    }
    py::gil_scoped_acquire gil;
    return std::make_unique<PythonController>(python_objects.at(run.controller), run.controller,
                                              run.params, true);
  };
  runner.on_error = [&](const RunSpec& run, const std::exception_ptr& error) {
    try {
      std::rethrow_exception(error);
    } catch (const PythonControllerError& e) {
      failures.push_back({run.index, e.what()});
    }
    // Anything else is not the controller's: it stops the experiment (RunPlan rethrows it).
  };
  // The runs go on a thread of their own, so that this one can answer Ctrl-C: Python's handler
  // only sets a flag, which PyErr_CheckSignals (GIL held) turns into KeyboardInterrupt. Then no
  // new run starts, the ones in flight finish and are kept, and the interrupt is raised.
  std::atomic<bool> stop{false};
  runner.stop = &stop;
  std::exception_ptr error;
  PyObject *interrupt_type = nullptr, *interrupt_value = nullptr, *interrupt_trace = nullptr;
  {
    std::mutex mutex;
    std::condition_variable finished_cv;
    bool finished = false;
    py::gil_scoped_release release;
    std::thread runs([&] {
      try {
        records = RunPlan(plan, runner, {}, [&](const RunRecord& record, const SimLog& log) {
          if (folder) folder->RunDone(record, log);  // files only: no Python, no GIL
        });
      } catch (...) {
        error = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(mutex);
      finished = true;
      finished_cv.notify_one();
    });
    for (;;) {
      std::unique_lock<std::mutex> lock(mutex);
      if (finished_cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return finished; })) {
        break;
      }
      lock.unlock();
      if (interrupt_type == nullptr) {
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) {
          PyErr_Fetch(&interrupt_type, &interrupt_value, &interrupt_trace);  // kept for the end
          stop = true;
        }
      }
    }
    runs.join();
  }
  const bool interrupted = interrupt_type != nullptr;
  if (error || interrupted) {
    if (folder) {
      try {
        folder->Finish(records, nullptr, error ? "failed" : "interrupted");
      } catch (const std::exception&) {
        // The error below matters more; the finished runs are on disk either way.
      }
    }
    if (error) {
      Py_XDECREF(interrupt_type);
      Py_XDECREF(interrupt_value);
      Py_XDECREF(interrupt_trace);
      std::rethrow_exception(error);
    }
    PyErr_Restore(interrupt_type, interrupt_value, interrupt_trace);  // KeyboardInterrupt
    throw py::error_already_set();
  }
  py::dict result;
  result["metrics_csv"] = io::FormatMetricsCsv(records);
  py::list failed;
  std::sort(failures.begin(), failures.end(),
            [](const Failure& a, const Failure& b) { return a.index < b.index; });
  for (const Failure& f : failures) {
    const RunSpec& run = plan.runs[f.index];
    failed.append(py::make_tuple(run.scenario, run.controller, run.seed(), f.message));
  }
  result["failures"] = failed;
  result["runs"] = plan.runs.size();
  if (failures.empty()) {
    ExperimentSummary summary = SummarizeExperiment(plan, records);
    // The Table 6 execution time from the timing pass, as `rotorlab run` measures it; a Python
    // controller's groups keep the in-loop measurement (a replay would time the interpreter).
    {
      py::gil_scoped_release release;
      RunTimingPass(plan, summary, [](const ScenarioParams& s) {
        return !s.controller.Holds<PythonControllerParams>();
      });
    }
    result["summary"] = JsonToPython(io::SummaryToJson(plan, summary));
    if (folder) folder->Finish(records, &summary, "complete");
  } else {
    result["summary"] = py::none();
    if (folder) folder->Finish(records, nullptr, "failed");
  }
  if (folder) result["out"] = *out;
  return result;
}

}  // namespace

void RegisterPythonControllerKind() {
  static std::once_flag once;
  std::call_once(once, [] {
    RegisterController<PythonControllerParams>(
        ControllerKind::Registry(),
        {.name = "python",
         .description = "a Python object's compute(obs), flown by rotorlab's Python module "
                        "(rotorlab.simulate, run_experiment)",
         .make = [](const PythonControllerParams& p,
                    const ControllerContext&) -> std::unique_ptr<Controller> {
           throw std::invalid_argument(fmt::format(
               "controller 'python' (class '{}') needs its Python object: pass the object to "
               "rotorlab.simulate(controller=...) or run_experiment(controllers=...)",
               p.python_class));
         }});
  });
}

ScenarioParams WithPythonController(const ScenarioParams& scenario,
                                    const std::string& python_class) {
  ScenarioParams s = scenario;
  s.controller = ControllerConfig("python", PythonControllerParams{python_class});
  return s;
}

void DefineController(py::module_& m) {
  m.def("simulate", &Simulate, py::arg("scenario"), py::arg("controller"), py::arg("label"),
        py::arg("seed"), py::arg("out"));
  m.def("run_experiment", &RunExperiment, py::arg("experiment"), py::arg("seed_count"),
        py::arg("seeds"), py::arg("jobs"), py::arg("overrides"), py::arg("out"),
        py::arg("overwrite"), py::arg("controllers"));
}

}  // namespace rotorlab::python
