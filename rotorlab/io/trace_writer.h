#pragma once
// Figure traces of a run (issue 6; docs/experiment-output.md#figure-traces): the two small files
// the report draws its time plots from, because the full 1-kHz log.csv (~80 MB a run) is far too
// large to keep for every run of an experiment.
//
//   trace.csv         one row every `stride` log rows (10 Hz from a 1-kHz log): the slow signals
//                     (position, velocity, reference, z estimate, GPS z, attitude) point-sampled at
//                     that row, the fast ones as statistics of the bin of log rows around it: the
//                     mean of the true and estimated disturbance, and min, mean and max of U1..U4
//                     and of the four rotor speeds. A sign-switching input sampled every 50 ms
//                     would alias into noise; its per-bin envelope shows what it does.
//   trace_window.csv  U1..U4 and the rotor speeds at the full log rate over a short window (the
//                     report's zoom on chattering).
//
// Pure formatting, like experiment_writer.h; WriteRunTraces writes both with io/file_writer.h.
// Numbers: `t` in shortest round-trip form (exact), every other value with six significant
// digits (`{:.6g}`: a figure cannot show more, and the files stay a tenth of that size);
// non-finite values as nan / inf / -inf, as in log.csv.

#include <cstddef>
#include <filesystem>
#include <string>

#include "rotorlab/core/sim_log.h"
#include "rotorlab/sim/scenario.h"

namespace rotorlab::io {

struct TraceOptions {
  // trace.csv rate; the stride is the nearest whole number of log rows. 10 Hz is one sample per
  // pixel of a 100-s plot across the page; the reproduce experiment's traces then total ~18 MB.
  double trace_hz = 10.0;
  double window_s = 1.0;  // length of trace_window.csv
  // How long before the disturbance onset the window starts, so the zoom shows the onset itself.
  double window_lead_s = 0.25;
};

// Log rows per trace row: round(log rate / trace_hz), at least 1. The log rate comes from the `t`
// column ((t_last - t_first) / (rows - 1)); 1 for a log of fewer than two rows.
std::size_t TraceStride(const SimLog& log, const TraceOptions& options);

// trace.csv. Row k samples log row r = k * stride (t, x ... gps_z are the log's values there);
// its bin is the log rows r - stride/2 ... r + stride - stride/2 - 1 (integer division; the first
// bin starts at row 0, the last one runs to the end of the log), so the bins tile the log without
// overlap and each is centred on its row to within half a log row. A bin statistic is nan when a
// value in the bin is not finite. Header:
//   t,x,y,z,vx,vy,vz,x_ref,y_ref,z_ref,vx_ref,vy_ref,vz_ref,z_hat,vz_hat,gps_z,phi,theta,psi,
//   d_x_mean,...,d_psi_mean,dhat_x_mean,...,dhat_psi_mean,
//   U1_min,U1_mean,U1_max,...,U4_max,Omega1_min,Omega1_mean,Omega1_max,...,Omega4_max
std::string FormatTraceCsv(const SimLog& log, const TraceOptions& options = {});

struct TraceWindow {
  double begin_s = 0.0;
  double end_s = 0.0;
};

// The zoom window of a run: window_s long, starting window_lead_s before the scenario's first
// disturbance or fault onset (experiment/run_scoring.h), or at t = 0 without one (the take-off or
// the step, where a run without a disturbance does something); moved earlier so that it ends at the
// last logged time when the log is shorter (a diverged run shows its last moments), and never
// before t = 0.
TraceWindow DefaultTraceWindow(const ScenarioParams& scenario, double log_end_s,
                               const TraceOptions& options = {});

// trace_window.csv: every log row with t in [begin_s, end_s] (± 1e-9 s). Header:
//   t,U1,U2,U3,U4,Omega1,Omega2,Omega3,Omega4
std::string FormatTraceWindowCsv(const SimLog& log, const TraceWindow& window);

// Writes `dir`/trace.csv and `dir`/trace_window.csv (DefaultTraceWindow) atomically. Throws
// std::runtime_error naming the path on failure.
void WriteRunTraces(const std::filesystem::path& dir, const ScenarioParams& scenario,
                    const SimLog& log, const TraceOptions& options = {});

}  // namespace rotorlab::io
