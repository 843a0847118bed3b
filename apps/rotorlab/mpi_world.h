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
  // MPI_Init_thread; throws std::runtime_error when MPI cannot start or cannot give a funneled
  // thread level.
  MpiWorld();
  ~MpiWorld();  // MPI_Finalize, unless aborted
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;

  int rank() const { return rank_; }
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
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace rotorlab::cli
