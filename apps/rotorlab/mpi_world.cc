#include "mpi_world.h"

// The C API only (CMake's MPI_CXX_SKIP_MPICXX defines OMPI_SKIP_MPICXX, so <mpi.h> leaves out the
// deprecated C++ bindings).
#include <fmt/format.h>
#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <exception>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include "rotorlab/io/experiment_writer.h"
#include "rotorlab/io/run_record_reader.h"

namespace rotorlab::cli {
namespace {

constexpr int kTagRecord = 1;  // payload: RunRecordToJson text
constexpr int kTagDone = 2;    // payload: "ok" or "error: MESSAGE"
constexpr int kTagAlive = 3;   // payload: empty; a rank's heartbeat while its runs run
constexpr std::string_view kErrorPrefix = "error: ";

// Polling interval while waiting: short next to a run (tens of ms and more), long enough that an
// idle rank costs nothing measurable.
constexpr auto kPoll = std::chrono::microseconds(500);

// How often a rank other than 0 says it is alive while its runs run (any message counts).
constexpr auto kHeartbeat = std::chrono::seconds(1);

using Clock = std::chrono::steady_clock;

void Check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(fmt::format("MPI: {} failed ({})", what, rc));
}

// A send that waits by polling: a blocking MPI_Send of a message past the eager limit spins a core
// until rank 0 takes it.
void SendText(const std::string& text, int tag) {
  MPI_Request request;
  Check(MPI_Isend(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, tag, MPI_COMM_WORLD,
                  &request),
        "MPI_Isend");
  for (;;) {
    int done = 0;
    Check(MPI_Test(&request, &done, MPI_STATUS_IGNORE), "MPI_Test");
    if (done) return;
    std::this_thread::sleep_for(kPoll);
  }
}

std::string Describe(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const std::exception& x) {
    return x.what();
  } catch (...) {
    return "unknown exception";
  }
}

}  // namespace

MpiWorld::MpiWorld(int timeout_s) : timeout_s_(timeout_s) {
  int provided = 0;
  Check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  // Errors come back as codes (Check) instead of aborting inside the library without a word.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  Check(MPI_Comm_rank(MPI_COMM_WORLD, &rank_), "MPI_Comm_rank");
  Check(MPI_Comm_size(MPI_COMM_WORLD, &size_), "MPI_Comm_size");
  if (provided < MPI_THREAD_FUNNELED) {
    Abort("this MPI library offers no MPI_THREAD_FUNNELED; the worker threads need it");
  }
}

MpiWorld::~MpiWorld() {
  MPI_Finalize();
}

void MpiWorld::Wait(void* request, const char* what) const {
  auto* r = static_cast<MPI_Request*>(request);
  const auto start = Clock::now();
  for (;;) {
    int done = 0;
    Check(MPI_Test(r, &done, MPI_STATUS_IGNORE), what);
    if (done) return;
    // Only rank 0 judges: the others wait for it as long as it takes (rank 0 may be writing the
    // folder, or judging a silent rank itself).
    if (root() && Clock::now() - start > std::chrono::seconds(timeout_s_)) {
      Abort(
          fmt::format("rotorlab sweep: --mpi: not every rank reached {} within {} s "
                      "(--mpi-timeout): a rank is stopped, lost or much slower",
                      what, timeout_s_));
    }
    std::this_thread::sleep_for(kPoll);
  }
}

int MpiWorld::AgreeOnCode(int code) const {
  int out = code;
  MPI_Request request;
  Check(MPI_Iallreduce(&code, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD, &request),
        "MPI_Iallreduce");
  Wait(&request, "MPI_Iallreduce");
  return out;
}

int MpiWorld::BroadcastInt(int value) const {
  MPI_Request request;
  Check(MPI_Ibcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD, &request), "MPI_Ibcast");
  Wait(&request, "MPI_Ibcast");
  return value;
}

void MpiWorld::Broadcast(std::string& text) const {
  int n = BroadcastInt(static_cast<int>(text.size()));
  text.resize(static_cast<std::size_t>(n));
  MPI_Request request;
  Check(MPI_Ibcast(text.data(), n, MPI_CHAR, 0, MPI_COMM_WORLD, &request), "MPI_Ibcast");
  Wait(&request, "MPI_Ibcast");
}

void MpiWorld::Broadcast(std::vector<bool>& mask) const {
  std::string bytes(mask.size(), '0');
  for (std::size_t i = 0; i < mask.size(); ++i) bytes[i] = mask[i] ? '1' : '0';
  Broadcast(bytes);
  mask.assign(bytes.size(), false);
  for (std::size_t i = 0; i < bytes.size(); ++i) mask[i] = bytes[i] == '1';
}

void MpiWorld::Abort(const std::string& message) const {
  std::fprintf(stderr, "%s (rank %d of %d ends every rank)\n", message.c_str(), rank_, size_);
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, 1);
  std::_Exit(1);  // MPI_Abort does not return; this keeps [[noreturn]] honest if it did
}

MpiWorld::Outcome MpiWorld::Run(const ExperimentPlan& plan, int jobs, std::atomic<bool>* stop,
                                const std::vector<bool>& skip,
                                const RecordCallback& on_done) const {
  std::mutex mutex;                // serialises on_done between the runner and the main thread
  std::deque<std::string> outbox;  // records this rank still has to send (ranks other than 0)
  std::atomic<bool> finished{false};
  std::exception_ptr failure;
  Outcome out;

  RunnerOptions options;
  options.jobs = jobs;
  options.stop = stop;
  const auto run_all = [&] {
    try {
      std::vector<RunRecord> mine =
          RunPlan(plan, options, skip, [&](const RunRecord& record, const SimLog& log) {
            const std::lock_guard<std::mutex> lock(mutex);
            on_done(record, &log);
            if (!root()) outbox.push_back(io::RunRecordToJson(record).dump());
          });
      const std::lock_guard<std::mutex> lock(mutex);
      for (RunRecord& r : mine) out.records.push_back(std::move(r));
    } catch (...) {
      failure = std::current_exception();
    }
    finished.store(true);
  };
  std::thread runner;
  try {
    runner = std::thread(run_all);
  } catch (const std::system_error& e) {
    // No thread for the runs (no memory for its stack): the runs run nowhere; say so like any
    // other failure of this rank, never std::terminate.
    failure = std::make_exception_ptr(std::runtime_error(
        fmt::format("cannot start the thread of the runs: {}", e.code().message())));
    finished.store(true);
  }

  if (!root()) {
    auto last_sent = Clock::now();
    for (;;) {
      std::deque<std::string> batch;
      const bool last = finished.load();  // read before draining: nothing can follow it
      {
        const std::lock_guard<std::mutex> lock(mutex);
        batch.swap(outbox);
      }
      for (const std::string& text : batch) SendText(text, kTagRecord);
      if (!batch.empty()) last_sent = Clock::now();
      if (last && batch.empty()) break;
      if (Clock::now() - last_sent >= kHeartbeat) {
        SendText(std::string(), kTagAlive);
        last_sent = Clock::now();
      }
      if (batch.empty()) std::this_thread::sleep_for(kPoll);
    }
    if (runner.joinable()) runner.join();
    if (failure) out.error = Describe(failure);
    SendText(out.error.empty() ? std::string("ok") : std::string(kErrorPrefix) + out.error,
             kTagDone);
    return out;
  }

  // Rank 0: take the others' records as they come, until every rank said it is done.
  const auto fail = [&](std::string message) {
    if (out.error.empty()) out.error = std::move(message);
    if (stop != nullptr) stop->store(true);
  };
  int pending = size_ - 1;
  std::vector<bool> rank_done(static_cast<std::size_t>(size_), false);
  std::vector<Clock::time_point> heard(static_cast<std::size_t>(size_), Clock::now());
  const auto timeout = std::chrono::seconds(timeout_s_);
  // A failure of rank 0's own runs ends the wait too: the caller aborts every rank.
  while (out.error.empty() && (pending > 0 || !finished.load()) && !(finished.load() && failure)) {
    const auto now = Clock::now();
    for (int r = 1; r < size_ && out.error.empty(); ++r) {
      const auto i = static_cast<std::size_t>(r);
      if (rank_done[i] || now - heard[i] <= timeout) continue;
      fail(fmt::format("rank {}: silent for {} s (--mpi-timeout {}): stopped, or its node lost", r,
                       std::chrono::duration_cast<std::chrono::seconds>(now - heard[i]).count(),
                       timeout_s_));
    }
    if (!out.error.empty()) break;
    int flag = 0;
    MPI_Status status;
    Check(MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status), "MPI_Iprobe");
    if (!flag) {
      std::this_thread::sleep_for(kPoll);
      continue;
    }
    int count = 0;
    Check(MPI_Get_count(&status, MPI_CHAR, &count), "MPI_Get_count");
    std::string text(static_cast<std::size_t>(count), '\0');
    Check(MPI_Recv(text.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
                   MPI_STATUS_IGNORE),
          "MPI_Recv");
    const int source = status.MPI_SOURCE;
    heard[static_cast<std::size_t>(source)] = Clock::now();
    if (status.MPI_TAG == kTagAlive) continue;
    if (status.MPI_TAG == kTagDone) {
      --pending;
      rank_done[static_cast<std::size_t>(source)] = true;
      if (text.starts_with(kErrorPrefix)) {
        fail(fmt::format("rank {}: {}", source, text.substr(kErrorPrefix.size())));
      }
      continue;
    }
    RunRecord record;
    try {
      record = io::RunRecordFromJson(nlohmann::json::parse(text));
      // Only the labels can be checked (rank 0's mask says nothing about the others' slices); a
      // mismatch means the ranks loaded different plans.
      if (record.index >= plan.runs.size() || plan.runs[record.index].scenario != record.scenario ||
          plan.runs[record.index].controller != record.controller ||
          plan.runs[record.index].seed() != record.seed) {
        throw std::runtime_error(
            fmt::format("sent run {} ({} / {}, seed {}), which is not that run of this plan",
                        record.index, record.scenario, record.controller, record.seed));
      }
    } catch (const std::exception& e) {
      fail(fmt::format("rank {}: {}", source, e.what()));
      break;
    }
    try {
      const std::lock_guard<std::mutex> lock(mutex);
      on_done(record, nullptr);
      out.records.push_back(std::move(record));
    } catch (const std::exception& e) {
      fail(e.what());  // writing the result failed here, on rank 0
    }
  }
  if (runner.joinable()) runner.join();
  if (failure) fail(fmt::format("rank 0: {}", Describe(failure)));
  return out;
}

}  // namespace rotorlab::cli
