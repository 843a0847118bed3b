#pragma once
// The output folders rotorlab owns (docs/experiment-output.md "Folders rotorlab owns"). Every
// command that writes a folder (simulate, replay, run, reproduce, sweep, merge, tune, report, view
// and the Python package's simulate/run_experiment/view with out=) opens it through here, once,
// for the whole command:
//
//   DIR/.rotorlab/lock     flock(2)ed exclusively while the command runs; holds the holder's PID
//   DIR/.rotorlab/mark.json  {"format": "rotorlab-folder-1", "kind", "config_hash"}
//   DIR/.rotorlab/files    the journal: every file the commands wrote into DIR, one relative path
//                          a line, appended as each is written (so a run's write stays O(1))
//
// Rules, checked before anything is written:
// * a second writer is refused at once, naming the holder's PID;
// * a non-empty folder without a mark is refused, with or without --overwrite, naming its first
//   foreign entry (a folder of an earlier rotorlab, manifest.json without a mark, is refused too:
//   rotorlab cannot tell its files from the user's there);
// * a folder of another kind, or of the same kind without --resume/--overwrite, is refused;
// * --overwrite removes only the files the journal lists, then the folders left empty by that;
// * --resume needs a mark of the same kind and config hash; --resume with --overwrite is refused;
// * a folder that holds one of the command's inputs, or lies inside one, is refused;
// * stale temporaries (`*.tmp-<pid>-<n>` of io/file_writer.h, `.figures.tmp-<pid>` of the report)
//   left by a killed command are removed once the lock is held.
//
// The journal is fed by io/file_writer.h: every atomic write that lands inside an open folder is
// recorded (NoteFileWritten). Files made otherwise (gnuplot's figures, another MPI rank's log.csv)
// are recorded with OutputFolder::NoteWritten. Hidden paths (a component starting with '.') are
// rotorlab's own workspace and never recorded.

#include <filesystem>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace rotorlab::io {

// A folder rotorlab will not write into as asked: bad input (the CLI exits 2). Other failures
// (permissions, a full disk) are std::runtime_error / std::filesystem_error (exit 1).
struct FolderRefused : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct FolderRequest {
  // What writes the folder: "simulate" (simulate, replay), "experiment" (run, reproduce, sweep,
  // Python run_experiment), "merge", "tune". For `add_to` the command's name ("report", "view").
  std::string kind;
  std::string config_hash;  // compared by --resume; may be empty
  bool overwrite = false;   // remove the files the journal lists first
  bool resume = false;      // keep them; the mark must match kind and config hash
  bool resumable = false;   // the command has --resume (named in the refusal)
  // A folder of the same kind is replaced file by file without --overwrite (simulate: its three
  // files are the whole run, as before).
  bool replace_same_kind = false;
  // Non-empty: write into a folder another command made (report, view), which must carry one of
  // these kinds; its mark and journal are kept and the new files appended.
  std::vector<std::string> add_to;
  // Files or folders the command reads: the output folder must neither hold nor lie inside one.
  std::vector<std::filesystem::path> inputs;
  std::string overwrite_flag = "--overwrite";  // how the caller spells it (Python: overwrite=True)
  std::string out_flag = "--out";
};

class OutputFolder {
 public:
  // Creates `dir` if missing, takes the lock and applies the rules above. Throws FolderRefused
  // (nothing changed in `dir`) or std::runtime_error on an I/O failure.
  static std::unique_ptr<OutputFolder> Open(const std::filesystem::path& dir,
                                            const FolderRequest& request);
  ~OutputFolder();  // stops recording and releases the lock
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // Records `file` (inside the folder) in the journal; thread-safe. Files written with
  // io/file_writer.h are recorded without it.
  void NoteWritten(const std::filesystem::path& file);

  const std::filesystem::path& dir() const { return dir_; }
  // The stale temporaries Open removed (relative paths), for a note.
  const std::vector<std::string>& removed_temporaries() const { return removed_; }

  // The paths the journal lists (relative to the folder, each once, in first-written order).
  static std::vector<std::string> ReadJournal(const std::filesystem::path& dir);

 private:
  OutputFolder(std::filesystem::path dir, std::filesystem::path root, int lock_fd);
  bool Record(const std::filesystem::path& absolute);
  friend void NoteFileWritten(const std::filesystem::path& file) noexcept;

  std::filesystem::path dir_;
  std::filesystem::path root_;  // absolute, normal form
  int lock_fd_ = -1;
  int journal_fd_ = -1;
  std::mutex journal_mutex_;
  std::set<std::string> recorded_;  // the journal's lines, each written once
  std::vector<std::string> removed_;
};

// Called by io/file_writer.h after a file has been renamed into place: records it in the journal
// of the open folder that holds it, if any. Thread-safe; never throws (a journal that cannot be
// appended to costs only a later --overwrite's knowledge of that file).
void NoteFileWritten(const std::filesystem::path& file) noexcept;

// The checksum rotorlab records for a file's content (result.json, metrics.csv, summary.*):
// FNV-1a 64 (rotorlab/core/fnv1a.h, length-prefixed) as 16 hex digits. It detects truncation and
// edits, not tampering.
std::string ContentChecksum(std::string_view content);

}  // namespace rotorlab::io
