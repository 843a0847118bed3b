#include "rotorlab/io/output_folder.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <system_error>
#include <utility>

#include "rotorlab/core/fnv1a.h"
#include "rotorlab/io/file_writer.h"

namespace rotorlab::io {
namespace {

namespace fs = std::filesystem;

constexpr const char* kMarkDir = ".rotorlab";
constexpr const char* kMarkFormat = "rotorlab-folder-1";

// The folders open in this process, for NoteFileWritten.
std::mutex& RegistryMutex() {
  static std::mutex m;
  return m;
}
std::vector<OutputFolder*>& Registry() {
  static std::vector<OutputFolder*> r;
  return r;
}

fs::path Normal(const fs::path& p) {
  fs::path n = fs::absolute(p).lexically_normal();
  if (!n.has_filename() && n.has_parent_path() && n != n.root_path()) n = n.parent_path();
  return n;
}

// `inner` equals `outer` or lies below it (both in normal form).
bool IsWithin(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

fs::path Canonical(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(fs::absolute(p), ec);
  return ec ? Normal(p) : Normal(c);
}

[[noreturn]] void Refuse(std::string message) {
  throw FolderRefused(std::move(message));
}

std::string Describe(const std::string& kind) {
  if (kind == "experiment") return "an experiment (rotorlab run, reproduce or sweep)";
  if (kind == "simulate") return "a single run (rotorlab simulate or replay)";
  if (kind == "merge") return "a merged sweep (rotorlab merge)";
  if (kind == "tune") return "a tuning (rotorlab tune)";
  return "rotorlab " + kind;
}

struct Mark {
  std::string kind;
  std::string config_hash;
};

std::optional<Mark> ReadMark(const fs::path& dir) {
  const fs::path file = dir / kMarkDir / "mark.json";
  std::error_code ec;
  if (!fs::exists(file, ec)) return std::nullopt;
  nlohmann::json j;
  try {
    j = ReadJsonFile(file);
  } catch (const std::exception& e) {
    Refuse(fmt::format("{}: the folder's mark is damaged ({}); use another --out", file.string(),
                       e.what()));
  }
  if (!j.is_object() || j.value("format", "") != kMarkFormat || !j.contains("kind") ||
      !j["kind"].is_string()) {
    Refuse(fmt::format("{}: not a rotorlab folder mark of format {}; use another --out",
                       file.string(), kMarkFormat));
  }
  return Mark{j["kind"].get<std::string>(), j.value("config_hash", "")};
}

void WriteMark(const fs::path& dir, const FolderRequest& request) {
  WriteJsonAtomic(
      dir / kMarkDir / "mark.json",
      {{"format", kMarkFormat}, {"kind", request.kind}, {"config_hash", request.config_hash}});
}

// The entries of `dir` but the mark's folder, sorted.
std::vector<std::string> Entries(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name != kMarkDir) names.push_back(name);
  }
  if (ec) throw std::runtime_error(fmt::format("{}: cannot list: {}", dir.string(), ec.message()));
  std::sort(names.begin(), names.end());
  return names;
}

std::string NotEvenWith(const FolderRequest& request) {
  return request.overwrite_flag.empty() ? std::string()
                                        : fmt::format(", not even with {}", request.overwrite_flag);
}

void RefuseForeign(const fs::path& dir, const std::vector<std::string>& entries,
                   const FolderRequest& request) {
  const bool legacy = std::find(entries.begin(), entries.end(), "manifest.json") != entries.end();
  if (legacy) {
    Refuse(fmt::format(
        "{}: holds manifest.json but no rotorlab mark ({}/mark.json): written by an earlier "
        "version of rotorlab or by hand, so rotorlab cannot tell its files from others and will "
        "not "
        "write there{}; use another {} (or move the files away)",
        dir.string(), kMarkDir, NotEvenWith(request), request.out_flag));
  }
  const std::string more =
      entries.size() > 1 ? fmt::format(" and {} more", entries.size() - 1) : std::string();
  Refuse(fmt::format(
      "{}: not empty and not a rotorlab output folder (it holds '{}'{}); rotorlab writes only "
      "into a new or empty folder or one it made{}; use another {}",
      dir.string(), entries.front(), more, NotEvenWith(request), request.out_flag));
}

std::string ReadPid(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string pid = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid.empty() ? "unknown" : pid;
}

// Removes the journal's files, then the folders that leaves empty (deepest first), never `dir`
// itself nor anything the journal does not list.
void RemoveListed(const fs::path& dir, const std::vector<std::string>& journal) {
  std::set<fs::path> parents;
  for (const std::string& rel : journal) {
    const fs::path p = (dir / rel).lexically_normal();
    if (!IsWithin(Normal(p), Normal(dir))) continue;  // a journal line with "..": never
    std::error_code ec;
    const fs::file_status st = fs::symlink_status(p, ec);
    if (ec || !fs::exists(st)) continue;
    if (fs::is_directory(st)) continue;  // files only; folders go below once empty
    if (!fs::remove(p, ec) && ec) {
      throw std::runtime_error(fmt::format("{}: cannot remove: {}", p.string(), ec.message()));
    }
    for (fs::path d = p.parent_path(); d != dir && IsWithin(Normal(d), Normal(dir)) && d != "";
         d = d.parent_path()) {
      parents.insert(d);
    }
  }
  std::vector<fs::path> order(parents.begin(), parents.end());
  std::sort(order.begin(), order.end(), [](const fs::path& a, const fs::path& b) {
    return std::distance(a.begin(), a.end()) > std::distance(b.begin(), b.end());
  });
  for (const fs::path& d : order) {
    std::error_code ec;
    if (fs::is_directory(d, ec) && fs::is_empty(d, ec)) fs::remove(d, ec);
  }
}

bool AllDigits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// "<name>.tmp-<pid>-<n>" (io/file_writer.h).
bool IsTempFile(const std::string& name) {
  const std::size_t at = name.rfind(".tmp-");
  if (at == std::string::npos || at == 0) return false;
  const std::string_view rest = std::string_view(name).substr(at + 5);
  const std::size_t dash = rest.find('-');
  return dash != std::string_view::npos && AllDigits(rest.substr(0, dash)) &&
         AllDigits(rest.substr(dash + 1));
}

// ".figures.tmp-<pid>" (report/report.cc).
bool IsTempFolder(const std::string& name) {
  constexpr std::string_view prefix = ".figures.tmp-";
  return name.starts_with(prefix) && AllDigits(std::string_view(name).substr(prefix.size()));
}

std::vector<std::string> RemoveTemporaries(const fs::path& dir) {
  std::vector<std::string> removed;
  std::vector<fs::path> doomed;
  std::error_code ec;
  fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec);
  for (const fs::recursive_directory_iterator end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    std::error_code st_ec;
    const bool is_dir = it->is_directory(st_ec) && !it->is_symlink(st_ec);
    if (is_dir && (name == kMarkDir || IsTempFolder(name))) {
      if (name != kMarkDir) doomed.push_back(it->path());
      it.disable_recursion_pending();
    } else if (!is_dir && IsTempFile(name)) {
      doomed.push_back(it->path());
    }
  }
  for (const fs::path& p : doomed) {
    std::error_code rm_ec;
    fs::remove_all(p, rm_ec);
    removed.push_back(p.lexically_relative(dir).generic_string());
  }
  return removed;
}

void CheckInputs(const fs::path& dir, const FolderRequest& request) {
  const fs::path out = Canonical(dir);
  for (const fs::path& input : request.inputs) {
    if (input.empty()) continue;
    std::error_code ec;
    if (!fs::exists(input, ec)) continue;
    const fs::path in = Canonical(input);
    if (IsWithin(in, out)) {
      Refuse(fmt::format(
          "{}: is one of this command's inputs and lies in the output folder {}, which it "
          "writes; use another {}",
          input.string(), dir.string(), request.out_flag));
    }
    if (fs::is_directory(in, ec) && IsWithin(out, in)) {
      Refuse(fmt::format("{}: lies inside {}, one of this command's inputs; use another {}",
                         dir.string(), input.string(), request.out_flag));
    }
  }
}

}  // namespace

std::string ContentChecksum(std::string_view content) {
  Fnv1a64 h;
  h.Add(content);
  return h.Hex();
}

std::vector<std::string> OutputFolder::ReadJournal(const fs::path& dir) {
  std::vector<std::string> lines;
  std::set<std::string> seen;
  std::ifstream in(dir / kMarkDir / "files");
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && seen.insert(line).second) lines.push_back(line);
  }
  return lines;
}

OutputFolder::OutputFolder(fs::path dir, fs::path root, int lock_fd)
    : dir_(std::move(dir)), root_(std::move(root)), lock_fd_(lock_fd) {}

std::unique_ptr<OutputFolder> OutputFolder::Open(const fs::path& dir,
                                                 const FolderRequest& request) {
  if (request.resume && request.overwrite) {
    Refuse(fmt::format(
        "{}: --resume and --overwrite exclude each other (--resume keeps the finished runs, "
        "--overwrite deletes them); give one",
        dir.string()));
  }
  CheckInputs(dir, request);
  const bool add_to = !request.add_to.empty();
  std::error_code ec;
  const bool existed = fs::exists(dir, ec);
  if (existed && !fs::is_directory(dir, ec)) {
    Refuse(fmt::format("{}: exists and is not a folder; use another {}", dir.string(),
                       request.out_flag));
  }
  if (add_to && !existed) Refuse(fmt::format("{}: not a folder", dir.string()));
  // Refused before anything is created in a foreign folder (checked again under the lock).
  if (existed && !fs::exists(dir / kMarkDir / "mark.json", ec)) {
    const std::vector<std::string> entries = Entries(dir);
    if (!entries.empty()) RefuseForeign(dir, entries, request);
  }

  const fs::path mark_dir = dir / kMarkDir;
  const bool mark_dir_existed = fs::exists(mark_dir, ec);
  fs::create_directories(mark_dir);
  const fs::path lock_path = mark_dir / "lock";
  const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw std::runtime_error(
        fmt::format("{}: cannot open the lock: {}", lock_path.string(), std::strerror(errno)));
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    const std::string pid = ReadPid(fd);
    ::close(fd);
    if (error == EWOULDBLOCK) {
      Refuse(fmt::format(
          "{}: in use by another rotorlab command (pid {}, {}); wait for it to end, or use "
          "another {}",
          dir.string(), pid, lock_path.string(), request.out_flag));
    }
    throw std::runtime_error(
        fmt::format("{}: cannot lock: {}", lock_path.string(), std::strerror(error)));
  }
  std::unique_ptr<OutputFolder> folder(new OutputFolder(dir, Normal(dir), fd));
  const std::string pid = fmt::format("{}\n", static_cast<long>(::getpid()));
  if (::ftruncate(fd, 0) != 0 ||
      ::pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    throw std::runtime_error(
        fmt::format("{}: cannot write: {}", lock_path.string(), std::strerror(errno)));
  }

  // Under the lock.
  bool fresh = false;
  try {
    const std::optional<Mark> mark = ReadMark(dir);
    if (!mark) {
      const std::vector<std::string> entries = Entries(dir);
      if (!entries.empty()) RefuseForeign(dir, entries, request);
      if (add_to) {
        Refuse(fmt::format("{}: empty: no output of {} to add to", dir.string(),
                           Describe(request.add_to.front())));
      }
      fresh = true;  // --resume into an empty folder: nothing to reuse, every run runs
    } else if (add_to) {
      if (std::find(request.add_to.begin(), request.add_to.end(), mark->kind) ==
          request.add_to.end()) {
        Refuse(fmt::format("{}: holds {}; {} writes only into the folder of {}", dir.string(),
                           Describe(mark->kind), request.kind, Describe(request.add_to.front())));
      }
    } else if (mark->kind != request.kind) {
      if (!request.overwrite) {
        Refuse(fmt::format("{}: holds {}, not {}; {}use another {}", dir.string(),
                           Describe(mark->kind), Describe(request.kind),
                           request.overwrite_flag.empty()
                               ? std::string()
                               : fmt::format("use {} to replace it, or ", request.overwrite_flag),
                           request.out_flag));
      }
      RemoveListed(dir, ReadJournal(dir));
      fresh = true;
    } else if (request.resume) {
      if (mark->config_hash != request.config_hash) {
        Refuse(fmt::format(
            "{}: --resume: the folder holds config hash {}, this one is {}; the resolved runs "
            "differ (use --overwrite or another {})",
            dir.string(), mark->config_hash, request.config_hash, request.out_flag));
      }
    } else if (request.overwrite) {
      RemoveListed(dir, ReadJournal(dir));
      fresh = true;
    } else if (request.replace_same_kind) {
      RemoveListed(dir, ReadJournal(dir));
      fresh = true;
    } else {
      Refuse(fmt::format("{}: already holds {}; use {}{} to replace it, or another {}",
                         dir.string(), Describe(mark->kind),
                         request.resumable ? "--resume to complete it, " : "",
                         request.overwrite_flag, request.out_flag));
    }
  } catch (const FolderRefused&) {
    if (!mark_dir_existed) {
      ::close(folder->lock_fd_);
      folder->lock_fd_ = -1;
      fs::remove_all(mark_dir, ec);
    }
    throw;
  }

  folder->removed_ = RemoveTemporaries(dir);
  if (fresh) {
    WriteMark(dir, request);
  } else {
    for (std::string& line : ReadJournal(dir)) folder->recorded_.insert(std::move(line));
  }
  const fs::path journal = mark_dir / "files";
  folder->journal_fd_ = ::open(
      journal.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | (fresh ? O_TRUNC : 0), 0644);
  if (folder->journal_fd_ < 0) {
    throw std::runtime_error(
        fmt::format("{}: cannot open: {}", journal.string(), std::strerror(errno)));
  }
  {
    const std::lock_guard<std::mutex> lock(RegistryMutex());
    Registry().push_back(folder.get());
  }
  return folder;
}

OutputFolder::~OutputFolder() {
  {
    const std::lock_guard<std::mutex> lock(RegistryMutex());
    auto& r = Registry();
    r.erase(std::remove(r.begin(), r.end(), this), r.end());
  }
  if (journal_fd_ >= 0) ::close(journal_fd_);
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the flock
}

bool OutputFolder::Record(const fs::path& absolute) {
  if (!IsWithin(absolute, root_) || absolute == root_) return false;
  const fs::path rel = absolute.lexically_relative(root_);
  for (const fs::path& part : rel) {
    if (part.string().starts_with('.')) return true;  // rotorlab's workspace, a temporary
  }
  std::string line = rel.generic_string();
  const std::lock_guard<std::mutex> lock(journal_mutex_);
  if (!recorded_.insert(line).second) return true;  // listed already
  line += '\n';
  if (journal_fd_ >= 0) {
    [[maybe_unused]] const ssize_t n = ::write(journal_fd_, line.data(), line.size());
  }
  return true;
}

void OutputFolder::NoteWritten(const fs::path& file) {
  Record(Normal(file));
}

void NoteFileWritten(const fs::path& file) noexcept {
  try {
    const fs::path absolute = Normal(file);
    const std::lock_guard<std::mutex> lock(RegistryMutex());
    for (OutputFolder* f : Registry()) {
      if (f->Record(absolute)) return;
    }
  } catch (...) {
    // Recording is best effort: the file itself is written.
  }
}

}  // namespace rotorlab::io
