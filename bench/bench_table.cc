// Prints the table of `make bench` (issue 8, bench/README.md) from Google Benchmark's JSON output:
// each benchmark's median, its real-time factor where it has one, the issue's target and
// PASS/FAIL against it. PASS/FAIL is informational: the exit code is 0 whenever the file could be
// read (1 otherwise, 2 for a bad command line).
//
//   rotorlab_bench_table bench/results.json

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

using nlohmann::json;

// A benchmark's median (or its only run, for those that run once), with its counters.
struct Measurement {
  std::optional<double> real_time_ns;
  std::optional<double> cpu_time_ns;  // of the benchmark's own thread
  std::map<std::string, double> counters;
  std::string error;  // set when the benchmark failed
  std::string label;
  int repetitions = 1;
};

// "BM_Sweep200/jobs:1/iterations:1/real_time" -> "BM_Sweep200/jobs:1": the options Google
// Benchmark appends to a name are not part of what the table looks up.
std::string Key(const std::string& run_name) {
  std::string key;
  std::stringstream parts(run_name);
  std::string part;
  while (std::getline(parts, part, '/')) {
    if (part.starts_with("iterations:") || part.starts_with("repeats:") ||
        part.starts_with("min_time:") || part.starts_with("threads:") || part == "real_time" ||
        part == "manual_time") {
      continue;
    }
    key += key.empty() ? part : "/" + part;
  }
  return key;
}

double ToNanoseconds(double value, const std::string& unit) {
  if (unit == "us") return value * 1e3;
  if (unit == "ms") return value * 1e6;
  if (unit == "s") return value * 1e9;
  return value;
}

// Every field of an entry that is not one of Google Benchmark's own is a user counter.
bool IsCounter(const std::string& name, const json& value) {
  static const char* const kOwn[] = {"family_index", "per_family_instance_index",
                                     "repetitions",  "repetition_index",
                                     "threads",      "iterations",
                                     "real_time",    "cpu_time"};
  if (!value.is_number()) return false;
  for (const char* own : kOwn) {
    if (name == own) return false;
  }
  return true;
}

std::map<std::string, Measurement> ReadMeasurements(const json& doc) {
  std::map<std::string, Measurement> out;
  std::map<std::string, bool> has_median;
  for (const json& b : doc.at("benchmarks")) {
    const std::string key = Key(b.value("run_name", b.value("name", "")));
    const std::string run_type = b.value("run_type", "iteration");
    const bool median = run_type == "aggregate" && b.value("aggregate_name", "") == "median";
    if (run_type == "aggregate" && !median) continue;
    // A median replaces single runs; a single run never replaces a median.
    if (!median && has_median[key]) continue;
    if (median) has_median[key] = true;
    Measurement m;
    m.repetitions = b.value("repetitions", 1);
    if (b.value("error_occurred", false)) {
      m.error = b.value("error_message", "failed");
    } else {
      m.real_time_ns = ToNanoseconds(b.value("real_time", 0.0), b.value("time_unit", "ns"));
      m.cpu_time_ns = ToNanoseconds(b.value("cpu_time", 0.0), b.value("time_unit", "ns"));
    }
    m.label = b.value("label", "");
    for (const auto& [name, value] : b.items()) {
      if (IsCounter(name, value)) m.counters[name] = value.get<double>();
    }
    out[key] = m;
  }
  return out;
}

std::string FormatTime(double ns) {
  if (ns < 1e3) return fmt::format("{:.1f} ns", ns);
  if (ns < 1e6) return fmt::format("{:.2f} us", ns / 1e3);
  if (ns < 1e9) return fmt::format("{:.2f} ms", ns / 1e6);
  return fmt::format("{:.2f} s", ns / 1e9);
}

enum class Goal { kNone, kMaxTimeNs, kMinRealTimeFactor, kCounterZero, kCounterBelow };

// Single-threaded benchmarks are judged on CPU time: the issue's targets are for one core, and on
// a busy machine wall time also counts the waits for it. Work on the runner's threads (the sweeps)
// and in the CLI child is invisible to the benchmark thread's CPU clock: those use wall time.
enum class Clock { kCpu, kWall };

struct Row {
  std::string key;
  std::string what;
  Goal goal = Goal::kNone;
  double limit = 0.0;
  std::string counter;  // for the counter goals
  Clock clock = Clock::kCpu;
};

struct Line {
  std::string what, wall, cpu, rtf, target, result;
};

std::string PassFail(bool pass) {
  return pass ? "PASS" : "FAIL";
}

std::string TargetText(const Row& row) {
  switch (row.goal) {
    case Goal::kNone:
      return "-";
    case Goal::kMaxTimeNs:
      return fmt::format("<= {:g} ns", row.limit);
    case Goal::kMinRealTimeFactor:
      return fmt::format(">= {:g}x (<= {:g} ms per run)", row.limit, 100e3 / row.limit);
    case Goal::kCounterZero:
      return "0";
    case Goal::kCounterBelow:
      return fmt::format("< {:.0f} MB", row.limit);
  }
  return "-";
}

Line Evaluate(const Row& row, const std::map<std::string, Measurement>& results) {
  Line line{row.what, "-", "-", "", TargetText(row), row.goal == Goal::kNone ? "" : "n/a"};
  const auto it = results.find(row.key);
  if (it == results.end()) {
    line.wall = "not run";
    return line;
  }
  const Measurement& m = it->second;
  if (!m.error.empty()) {
    line.wall = "error: " + m.error;
    if (row.goal != Goal::kNone) line.result = "FAIL";
    return line;
  }
  line.wall = FormatTime(*m.real_time_ns);
  if (row.clock == Clock::kCpu) line.cpu = FormatTime(*m.cpu_time_ns);
  // The counter is simulated seconds per wall second; per CPU second it scales by wall / CPU.
  std::optional<double> rtf;
  if (const auto c = m.counters.find("real_time_factor"); c != m.counters.end()) {
    rtf = c->second;
    if (row.clock == Clock::kCpu && *m.cpu_time_ns > 0.0) {
      rtf = c->second * *m.real_time_ns / *m.cpu_time_ns;
      line.rtf = fmt::format("{:.0f}x / {:.0f}x", c->second, *rtf);
    } else {
      line.rtf = fmt::format("{:.0f}x", c->second);
    }
  }
  if (m.counters.count("runs") && m.counters.count("horizon_s")) {
    line.what +=
        fmt::format(" ({:.0f} runs x {:g} s)", m.counters.at("runs"), m.counters.at("horizon_s"));
  }
  if (!m.label.empty()) line.what += " [" + m.label + "]";
  const double judged_ns = row.clock == Clock::kCpu ? *m.cpu_time_ns : *m.real_time_ns;
  const auto counter = m.counters.find(row.counter);
  switch (row.goal) {
    case Goal::kNone:
      break;
    case Goal::kMaxTimeNs:
      line.result = PassFail(judged_ns <= row.limit);
      break;
    case Goal::kMinRealTimeFactor:
      line.result = rtf ? PassFail(*rtf >= row.limit) : "n/a";
      break;
    case Goal::kCounterZero:
      if (counter == m.counters.end()) break;
      line.cpu = "-";
      line.wall =
          fmt::format("{:.0f} in {:.0f} steps", counter->second,
                      m.counters.count("counted_steps") ? m.counters.at("counted_steps") : 0.0);
      line.result = PassFail(counter->second == 0.0);
      break;
    case Goal::kCounterBelow:
      if (counter == m.counters.end()) break;
      line.cpu = "-";
      line.wall = fmt::format("{:.1f} MB in {}", counter->second, FormatTime(*m.real_time_ns));
      line.result = PassFail(counter->second < row.limit);
      break;
  }
  return line;
}

// jobs 2 against jobs 1 of the same plan: the ratio of the wall-time medians.
Line SpeedUp(const std::map<std::string, Measurement>& results, double limit) {
  Line line{"sweep speed-up, --jobs 2 over --jobs 1", "not run", "-", "",
            fmt::format(">= {:.1f}x", limit),         "n/a"};
  const auto one = results.find("BM_Sweep200/jobs:1");
  const auto two = results.find("BM_Sweep200/jobs:2");
  if (one == results.end() || two == results.end() || !one->second.real_time_ns ||
      !two->second.real_time_ns) {
    return line;
  }
  const double ratio = *one->second.real_time_ns / *two->second.real_time_ns;
  line.wall = fmt::format("{:.2f}x", ratio);
  // The CPU each sweep got: a ratio measured while the machine could not give jobs 1 one core and
  // jobs 2 two is the scheduler's share, not the code's scaling.
  const auto one_cores = one->second.counters.find("cores_used");
  const auto two_cores = two->second.counters.find("cores_used");
  if (one_cores != one->second.counters.end() && two_cores != two->second.counters.end()) {
    line.what +=
        fmt::format(" [cores used: {:.2f} and {:.2f}]", one_cores->second, two_cores->second);
  }
  line.result = PassFail(ratio >= limit);
  const bool busy = one_cores == one->second.counters.end() ||
                    two_cores == two->second.counters.end() || one_cores->second < 0.9 ||
                    two_cores->second < 1.8;
  if (busy) line.result += " (busy machine)";
  return line;
}

std::string ContextString(const json& context, const char* key) {
  if (!context.contains(key)) return "unknown";
  const json& v = context.at(key);
  return v.is_string() ? v.get<std::string>() : v.dump();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: rotorlab_bench_table RESULTS.json\n");
    return 2;
  }
  json doc;
  try {
    std::ifstream in(argv[1]);
    if (!in) {
      std::fprintf(stderr, "%s: cannot open\n", argv[1]);
      return 1;
    }
    // Google Benchmark writes a counter's undefined statistics (the cv of a counter that is 0 in
    // every repetition) as NaN, which is not JSON; they are not used here.
    std::stringstream text;
    text << in.rdbuf();
    static const std::regex kNonFinite(R"(:\s*-?(nan|NaN|inf|Infinity)\b)");
    doc = json::parse(std::regex_replace(text.str(), kNonFinite, ": null"));
    if (!doc.contains("benchmarks")) throw std::runtime_error("no 'benchmarks' array");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: not Google Benchmark JSON output: %s\n", argv[1], e.what());
    return 1;
  }
  const auto results = ReadMeasurements(doc);
  const json context = doc.value("context", json::object());

  constexpr double kPaperUpdateNs = 300.0;
  std::vector<Row> micro = {
      {"BM_PlantRk4Step", "plant RK4 step (truth model, motor lag)", Goal::kMaxTimeNs, 150.0, ""},
      {"BM_PlantDerivatives", "plant derivatives (one of RK4's four)", Goal::kNone, 0.0, ""},
      {"BM_PlantRk4StepXLayout", "plant RK4 step, general rotor model (x layout)", Goal::kNone, 0.0,
       ""},
      {"BM_PlantRk4StepAero", "plant RK4 step, aerodynamics on (3 m/s wind)", Goal::kNone, 0.0, ""},
      {"BM_PlantRk4StepAeroGround", "plant RK4 step, aerodynamics and ground effect", Goal::kNone,
       0.0, ""},
      {"BM_Mixer", "mixer", Goal::kNone, 0.0, ""},
      {"BM_Flc2", "FLC2 evaluation (7x7 table)", Goal::kMaxTimeNs, 15.0, ""},
      {"BM_Flc1", "FLC1 evaluation (signed distance)", Goal::kMaxTimeNs, 5.0, ""},
  };
  for (const char* name : {"smc", "fsmc", "dlsdf"}) {
    micro.push_back({fmt::format("BM_ControllerUpdate/{}", name),
                     fmt::format("controller update: {}", name), Goal::kMaxTimeNs, kPaperUpdateNs,
                     ""});
  }
  for (const char* name : {"pd", "pid", "lqr", "se3", "stsmc"}) {
    micro.push_back({fmt::format("BM_ControllerUpdate/{}", name),
                     fmt::format("controller update: {} (baseline)", name), Goal::kNone, 0.0, ""});
  }
  micro.push_back(
      {"BM_PositionEstimatorStep", "position estimator, one outer tick", Goal::kNone, 0.0, ""});
  micro.push_back({"BM_ObserverAttitudeUpdate", "observer: attitude update (inner tick)",
                   Goal::kNone, 0.0, ""});
  micro.push_back({"BM_ObserverPositionUpdate", "observer: position update (outer tick)",
                   Goal::kNone, 0.0, ""});

  std::vector<Row> runs;
  for (const char* name : {"smc", "fsmc", "dlsdf", "pd", "pid", "lqr", "se3", "stsmc"}) {
    const bool target = std::string_view(name) == "dlsdf";
    runs.push_back({fmt::format("BM_S1Run/{}", name), fmt::format("S1 100-s run: {}", name),
                    target ? Goal::kMinRealTimeFactor : Goal::kNone, 2000.0, ""});
  }
  runs.push_back({"BM_S1LogRefill", "log refill inside Simulate (50 MB)", Goal::kNone, 0.0, ""});
  runs.push_back({"BM_S1RunScored/dlsdf", "S1 100-s run + ScoreRun: dlsdf", Goal::kNone, 0.0, ""});
  runs.push_back({"BM_S1Score/dlsdf", "ScoreRun alone: dlsdf", Goal::kNone, 0.0, ""});
  runs.push_back({"BM_S1StepAllocations", "heap allocations in the step after warm-up (all 8)",
                  Goal::kCounterZero, 0.0, "allocations"});

  std::vector<Row> sweep = {
      {"BM_Sweep200/jobs:1", "sweep S1 x dlsdf, --jobs 1", Goal::kNone, 0.0, "", Clock::kWall},
      {"BM_Sweep200/jobs:2", "sweep S1 x dlsdf, --jobs 2", Goal::kNone, 0.0, "", Clock::kWall},
  };
  const Row memory{"BM_Sweep2000PeakMemory",
                   "peak RSS, CLI sweep S1 x dlsdf, --jobs 2",
                   Goal::kCounterBelow,
                   200.0,
                   "peak_rss_MB",
                   Clock::kWall};

  std::vector<Line> lines;
  const Line header{"benchmark", "wall", "CPU", "real-time wall / CPU", "target", "result"};
  lines.push_back(header);
  for (const auto* group : {&micro, &runs, &sweep}) {
    for (const Row& row : *group) lines.push_back(Evaluate(row, results));
  }
  lines.push_back(SpeedUp(results, 1.8));
  lines.push_back(Evaluate(memory, results));

  std::size_t w[5] = {0, 0, 0, 0, 0};
  for (const Line& l : lines) {
    w[0] = std::max(w[0], l.what.size());
    w[1] = std::max(w[1], l.wall.size());
    w[2] = std::max(w[2], l.cpu.size());
    w[3] = std::max(w[3], l.rtf.size());
    w[4] = std::max(w[4], l.target.size());
  }
  int repetitions = 1;
  for (const auto& [key, m] : results) repetitions = std::max(repetitions, m.repetitions);

  fmt::print("\nrotorlab benchmarks ({}): {} on {} ({} CPUs), load average at start {}\n", argv[1],
             ContextString(context, "date"), ContextString(context, "host_name"),
             ContextString(context, "num_cpus"), ContextString(context, "load_average_at_start"));
  fmt::print("build {} [{}]; median of {} repetitions\n",
             ContextString(context, "rotorlab_build_type"),
             ContextString(context, "rotorlab_cxx_flags"), repetitions);
  fmt::print(
      "real-time = simulated s per wall s / per CPU s. Single-threaded targets are judged on CPU\n"
      "time (one core), the sweeps and the CLI child on wall time. PASS/FAIL is "
      "informational.\n\n");
  std::size_t row = 0;
  for (const Line& l : lines) {
    fmt::print("{:<{}}  {:>{}}  {:>{}}  {:>{}}  {:<{}}  {}\n", l.what, w[0], l.wall, w[1], l.cpu,
               w[2], l.rtf, w[3], l.target, w[4], l.result);
    if (row++ == 0) fmt::print("{}\n", std::string(w[0] + w[1] + w[2] + w[3] + w[4] + 10, '-'));
  }
  return 0;
}
