#include "satlayout/io/output_set.hpp"

#include "satlayout/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace satlayout {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void io_failure(const std::string& what, const fs::path& p, int err) {
  throw std::runtime_error(fmt::format("cannot {} '{}': {}", what, p.string(), std::strerror(err)));
}

// Writes and flushes an open file, closing it.
void write_fd(int fd, const fs::path& p, const std::string& contents) {
  std::size_t done = 0;
  while (done < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      io_failure("write", p, err);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    io_failure("write", p, err);
  }
  if (::close(fd) != 0) io_failure("write", p, errno);
}

// A new file (the staging folder is ours, so no temporary is needed).
void write_new_file(const fs::path& p, const std::string& contents) {
  const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) io_failure("write", p, errno);
  write_fd(fd, p, contents);
}

void sync_dir(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

bool is_plain_name(const std::string& name) {
  return !name.empty() && name.front() != '.' && name.find('/') == std::string::npos &&
         name.find('\0') == std::string::npos && name.size() <= 255;
}

// A file of a set: a plain name, or a relative path of plain names
// ("compare/summary.json") for sets with subfolders; never "..", never hidden.
bool is_set_name(const std::string& name) {
  if (name.empty() || name.size() > 1024 || name.back() == '/') return false;
  std::size_t start = 0;
  int depth = 0;
  for (;;) {
    const std::size_t slash = name.find('/', start);
    if (!is_plain_name(name.substr(start, slash == std::string::npos ? std::string::npos : slash - start)))
      return false;
    if (slash == std::string::npos) return true;
    if (++depth > 8) return false;
    start = slash + 1;
  }
}

// After removing `name` from `dir`: its subfolders that are now empty (the
// tool made them for its files); a folder holding anything else stays.
void remove_empty_parents(const fs::path& dir, const std::string& name) {
  std::error_code ec;
  for (fs::path p = fs::path(name).parent_path(); !p.empty(); p = p.parent_path())
    if (!fs::remove(dir / p, ec)) break;  // fails (and stops) unless empty
}

std::string manifest_text(const std::set<std::string>& names) {
  std::string text = "# files written by satlayout into this folder; a later run removes only these\n";
  for (const auto& n : names) text += n + "\n";
  return text;
}

}  // namespace

OutputSet::OutputSet(fs::path dir, std::string main_file) : dir_(std::move(dir)), main_file_(std::move(main_file)) {
  if (!is_plain_name(main_file_)) throw std::invalid_argument("OutputSet: the main file needs a plain name");
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_))
    throw std::runtime_error(fmt::format("cannot create the output folder '{}' ({})", dir_.string(),
                                         ec ? ec.message() : "not a folder"));
  // Staging folders left by a killed run are the tool's own: remove them.
  for (const auto& entry : fs::directory_iterator(dir_, ec))
    if (entry.path().filename().string().rfind(kStagingPrefix, 0) == 0) fs::remove_all(entry.path(), ec);
  std::string tmpl = (dir_ / (std::string(kStagingPrefix) + "XXXXXX")).string();
  if (::mkdtemp(tmpl.data()) == nullptr) io_failure("create a staging folder in", dir_, errno);
  staging_ = tmpl;
}

OutputSet::~OutputSet() {
  std::error_code ec;
  if (!staging_.empty()) fs::remove_all(staging_, ec);
}

void OutputSet::add(const std::string& name, const std::string& contents) {
  if (committed_) throw std::logic_error("OutputSet: add() after commit()");
  if (!is_set_name(name) || name == kManifestName)
    throw std::invalid_argument(fmt::format("OutputSet: '{}' is not a plain file name or relative path", name));
  if (std::find(names_.begin(), names_.end(), name) != names_.end())
    throw std::invalid_argument(fmt::format("OutputSet: '{}' added twice", name));
  if (name.find('/') != std::string::npos) {
    std::error_code ec;
    fs::create_directories((staging_ / name).parent_path(), ec);
    if (ec) io_failure("create a folder in", staging_, ec.value());
  }
  write_new_file(staging_ / name, contents);
  names_.push_back(name);
}

std::vector<std::string> OutputSet::manifest(const fs::path& dir) {
  std::vector<std::string> names;
  std::ifstream in(dir / kManifestName);
  std::string line;
  while (std::getline(in, line))
    if (is_set_name(line) && line.front() != '#') names.push_back(line);
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

void OutputSet::discard(const fs::path& dir, const std::string& main_file) {
  std::error_code ec;
  const std::vector<std::string> ours = manifest(dir);
  if (std::find(ours.begin(), ours.end(), main_file) != ours.end()) fs::remove(dir / main_file, ec);
  for (const auto& name : ours) {
    fs::remove(dir / name, ec);
    remove_empty_parents(dir, name);
  }
  fs::remove(dir / kManifestName, ec);
  fs::remove(dir, ec);  // only when empty
}

void OutputSet::commit(const std::function<void(const std::string&)>& before_rename) {
  if (committed_) throw std::logic_error("OutputSet: commit() twice");
  if (std::find(names_.begin(), names_.end(), main_file_) == names_.end())
    throw std::logic_error(fmt::format("OutputSet: the main file '{}' was not added", main_file_));
  sync_dir(staging_);
  const std::vector<std::string> previous = manifest(dir_);
  const std::set<std::string> fresh(names_.begin(), names_.end());
  std::set<std::string> both(previous.begin(), previous.end());
  both.insert(fresh.begin(), fresh.end());
  std::error_code ec;
  // 1. No main file while the folder changes: the set reads as incomplete.
  if (!fs::remove(dir_ / main_file_, ec) && ec) io_failure("remove", dir_ / main_file_, ec.value());
  sync_dir(dir_);
  // 2. Everything that may be ours from now on, so a run killed here still
  //    lets the next one clean up.
  write_file_atomically((dir_ / kManifestName).string(), manifest_text(both));
  // 3. Stale files of the previous set (never files we did not write).
  for (const auto& old : previous)
    if (!fresh.count(old) && old != main_file_) {
      fs::remove(dir_ / old, ec);
      remove_empty_parents(dir_, old);
    }
  // 4. The new files, the main one last.
  std::vector<std::string> order;
  for (const auto& n : names_)
    if (n != main_file_) order.push_back(n);
  order.push_back(main_file_);
  for (const auto& n : order) {
    if (n == main_file_) {
      write_file_atomically((dir_ / kManifestName).string(), manifest_text(fresh));
      sync_dir(dir_);
    }
    if (before_rename) before_rename(n);
    if (n.find('/') != std::string::npos) {
      fs::create_directories((dir_ / n).parent_path(), ec);
      if (ec) io_failure("create a folder in", dir_, ec.value());
    }
    if (std::rename((staging_ / n).c_str(), (dir_ / n).c_str()) != 0) io_failure("move into place", dir_ / n, errno);
  }
  sync_dir(dir_);
  committed_ = true;
  fs::remove_all(staging_, ec);
  staging_.clear();
}

StagedFiles::~StagedFiles() {
  for (const auto& e : entries_)
    if (!e.temp.empty()) ::unlink(e.temp.c_str());
}

void StagedFiles::stage(const std::string& path, const std::string& contents) {
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string tmpl = (dir / (target.filename().string() + ".tmp.XXXXXX")).string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) io_failure("write", target, errno);
  entries_.push_back({path, tmpl});
  ::fchmod(fd, 0644);
  write_fd(fd, target, contents);
}

void StagedFiles::commit() {
  for (auto& e : entries_) {
    if (std::rename(e.temp.c_str(), e.target.c_str()) != 0) io_failure("write", e.target, errno);
    e.temp.clear();
  }
}

}  // namespace satlayout
