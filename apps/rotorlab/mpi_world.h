#pragma once
// MPI for `rotorlab sweep --mpi` (issue 7, docs/sweeps.md). Only mpi_world.cc includes <mpi.h>;
// MPI is initialised only when --mpi is given, so every other command (and a sweep without --mpi)
// runs exactly as without MPI.
//
// The protocol: every rank loads the same plan and runs its own slice of it (experiment/sweep.h,
// SliceSkipMask) on its own threads; the ranks other than 0 send each finished run's record to
// rank 0 as JSON text (io::RunRecordToJson, exact to the bit) and a last "done" message with their
// outcome; rank 0 hands every record, its own and the others', to one callback, which writes the
// result files. Only the main thread of a rank calls MPI (MPI_THREAD_FUNNELED); waiting polls with
// short sleeps rather than spinning in a blocking call, so a rank's MPI traffic does not take a
// core from its worker threads. A failure on any rank ends in MPI_Abort with a message naming the
// rank, so no rank waits for ever.
//
// Silence (issue 18): while the runs run, every rank other than 0 sends rank 0 a heartbeat at
// least once a second besides its records; a rank rank 0 has not heard from for timeout_s seconds
// (--mpi-timeout: stopped with SIGSTOP, its node lost without its connection closing) fails the
// job with a message naming it. Rank 0's collective calls wait at most timeout_s as well.

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "rotorlab/core/sim_log.h"
#include "rotorlab/experiment/experiment_plan.h"
#include "rotorlab/experiment/runner.h"

namespace rotorlab::cli {

class MpiWorld {
 public:
  // --mpi-timeout's default, in seconds (docs/sweeps.md#mpi).
  static constexpr int kDefaultTimeoutS = 300;
  // The longest --mpi-timeout accepted (a day).
  static constexpr int kMaxTimeoutS = 86400;

  // MPI_Init_thread; throws std::runtime_error when MPI cannot start or cannot give a funneled
  // thread level.
  explicit MpiWorld(int timeout_s = kDefaultTimeoutS);
  ~MpiWorld();  // MPI_Finalize, unless aborted
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;

  int rank() const { return rank_; }
  int timeout_s() const { return timeout_s_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }

  // Collective: the largest of every rank's code.
  int AgreeOnCode(int code) const;
  // Collective: rank 0's value on every rank.
  int BroadcastInt(int value) const;
  void Broadcast(std::string& text) const;
  void Broadcast(std::vector<bool>& mask) const;

  // Prints "MESSAGE (rank R of N ends every rank)" on stderr and ends every rank (exit code 1).
  [[noreturn]] void Abort(const std::string& message) const;

  struct Outcome {
    std::vector<RunRecord> records;  // rank 0: every rank's; elsewhere: this rank's
    std::string error;               // empty when every rank ran without a failure
  };

  // Collective. Runs plan.runs[i] for every !skip[i] (this rank's slice) on `jobs` threads; no new
  // run starts once *stop is set (Ctrl-C). On every rank `on_done` is called for this rank's runs
  // with their log; on rank 0 also for the other ranks' records, with a null log. Calls are
  // serialised. A failure (an exception here, a failure another rank reports, a message that is
  // not a record of this plan) sets *stop and comes back in `error` on rank 0 at once, without
  // waiting for the other ranks: the caller records it and calls Abort. Elsewhere `error` holds
  // this rank's own failure, already reported to rank 0.
  using RecordCallback = std::function<void(const RunRecord& record, const SimLog* log)>;
  Outcome Run(const ExperimentPlan& plan, int jobs, std::atomic<bool>* stop,
              const std::vector<bool>& skip, const RecordCallback& on_done) const;

 private:
  // Completes a non-blocking collective by polling; on rank 0, gives up after timeout_s with a
  // message naming `what` and ends every rank.
  void Wait(void* request, const char* what) const;

  int rank_ = 0;
  int size_ = 1;
  int timeout_s_ = kDefaultTimeoutS;
};

}  // namespace rotorlab::cli
