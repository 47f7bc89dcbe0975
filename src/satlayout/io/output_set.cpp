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
#include <set>
#include <sstream>
#include <stdexcept>

namespace satlayout {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void io_failure(const std::string& what, const fs::path& p, int err) {
  const std::string text = fmt::format("cannot {} '{}': {}", what, p.string(), std::strerror(err));
  if (is_unusable_path_error(err)) throw OutputPathError(text);
  throw std::runtime_error(text);
}

std::string manifest_text(const std::set<std::string>& names) {
  std::string text = "# files written by satlayout into this folder; a later run removes only these\n";
  for (const auto& n : names) text += n + "\n";
  return text;
}

// The entries of a manifest's text: set names only (comments and anything
// else a hand may have added are ignored), sorted, once each.
std::vector<std::string> manifest_names(const std::string& text) {
  std::vector<std::string> names;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty() && line.front() != '#' && is_set_name(line)) names.push_back(line);
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

// "a/b/c.svg" -> {"a/b", "c.svg"}; "c.svg" -> {"", "c.svg"}.
std::pair<std::string, std::string> split_parent(const std::string& name) {
  const auto slash = name.rfind('/');
  if (slash == std::string::npos) return {"", name};
  return {name.substr(0, slash), name.substr(slash + 1)};
}

Fd folder_below(int base, const std::string& rel, bool create, const fs::path& shown) {
  if (rel.empty()) {
    Fd f(::fcntl(base, F_DUPFD_CLOEXEC, 0));
    if (!f) io_failure("open", shown, errno);
    return f;
  }
  return open_folder_at(base, rel, create, shown);
}

}  // namespace

OutputSet::OutputSet(fs::path dir, std::string main_file)
    : dir_(std::move(dir)), main_file_(std::move(main_file)), folder_(dir_) {
  if (!is_set_name(main_file_) || main_file_.find('/') != std::string::npos)
    throw std::invalid_argument("OutputSet: the main file needs a plain name");
  // Staging folders left by a killed run are the tool's own: remove them.
  folder_.remove_leftovers();
  auto [name, fd] = folder_.make_staging();
  staging_ = std::move(name);
  staging_fd_ = std::move(fd);
}

OutputSet::~OutputSet() {
  if (!staging_.empty()) remove_tree_at(folder_.fd(), staging_);
}

void OutputSet::add(const std::string& name, const std::string& contents) {
  if (committed_) throw std::logic_error("OutputSet: add() after commit()");
  if (!is_set_name(name) || name == kManifestName)
    throw std::invalid_argument(fmt::format("OutputSet: '{}' is not a plain file name or relative path", name));
  if (std::find(names_.begin(), names_.end(), name) != names_.end())
    throw std::invalid_argument(fmt::format("OutputSet: '{}' added twice", name));
  const fs::path shown = dir_ / staging_;
  const auto [parent, leaf] = split_parent(name);
  const Fd at = folder_below(staging_fd_.get(), parent, true, shown);
  write_new_file_at(at.get(), leaf, contents, (shown / name).string());
  names_.push_back(name);
}

std::vector<std::string> OutputSet::manifest(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(fs::symlink_status(dir, ec))) return {};
  const OutputFolder folder(dir);
  return manifest_names(folder.read_file(kManifestName));
}

void OutputSet::discard(const fs::path& dir, const std::string& main_file) {
  std::error_code ec;
  if (!fs::is_directory(fs::symlink_status(dir, ec))) return;
  bool empty = false;
  {
    const OutputFolder folder(dir);
    const std::vector<std::string> ours = manifest_names(folder.read_file(kManifestName));
    if (std::find(ours.begin(), ours.end(), main_file) != ours.end()) folder.remove_file(main_file);
    for (const auto& name : ours) folder.remove_file(name);
    ::unlinkat(folder.fd(), kManifestName, 0);
    folder.sync();
    empty = fs::is_empty(dir, ec) && !ec;
  }
  if (empty) fs::remove(dir, ec);  // only when empty (a folder inside a held one has no lock file)
}

void OutputSet::commit(const std::function<void(const std::string&)>& before_rename) {
  if (committed_) throw std::logic_error("OutputSet: commit() twice");
  if (std::find(names_.begin(), names_.end(), main_file_) == names_.end())
    throw std::logic_error(fmt::format("OutputSet: the main file '{}' was not added", main_file_));
  ::fsync(staging_fd_.get());
  const std::vector<std::string> previous = manifest_names(folder_.read_file(kManifestName));
  const std::set<std::string> fresh(names_.begin(), names_.end());
  std::set<std::string> both(previous.begin(), previous.end());
  both.insert(fresh.begin(), fresh.end());
  // 1. No main file while the folder changes: the set reads as incomplete.
  if (::unlinkat(folder_.fd(), main_file_.c_str(), 0) != 0 && errno != ENOENT)
    io_failure("remove", dir_ / main_file_, errno);
  folder_.sync();
  // 2. Everything that may be ours from now on, so a run killed here still
  //    lets the next one clean up.
  folder_.write_file(kManifestName, manifest_text(both));
  // 3. Stale files of the previous set (never files we did not write, never
  //    through a link).
  for (const auto& old : previous)
    if (!fresh.count(old) && old != main_file_) folder_.remove_file(old);
  // 4. Every new file can be placed (no link or file where it needs a
  //    folder) before the first one moves in.
  for (const auto& n : names_) folder_.check_target(n);
  // 5. The new files, the main one last.
  std::vector<std::string> order;
  for (const auto& n : names_)
    if (n != main_file_) order.push_back(n);
  order.push_back(main_file_);
  for (const auto& n : order) {
    if (n == main_file_) {
      folder_.write_file(kManifestName, manifest_text(fresh));
      folder_.sync();
    }
    if (before_rename) before_rename(n);
    const auto [parent, leaf] = split_parent(n);
    const Fd from = folder_below(staging_fd_.get(), parent, false, dir_ / staging_);
    const Fd to = folder_below(folder_.fd(), parent, true, dir_);
    if (!from || ::renameat(from.get(), leaf.c_str(), to.get(), leaf.c_str()) != 0)
      io_failure("move into place", dir_ / n, errno);
    if (!parent.empty()) ::fsync(to.get());
  }
  folder_.sync();
  committed_ = true;
  remove_tree_at(folder_.fd(), staging_);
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
  std::size_t done = 0;
  while (done < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      throw std::runtime_error(fmt::format("cannot write '{}': {}", path, std::strerror(err)));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0)
    throw std::runtime_error(fmt::format("cannot write '{}': {}", path, std::strerror(errno)));
}

void StagedFiles::commit() {
  for (auto& e : entries_) {
    if (std::rename(e.temp.c_str(), e.target.c_str()) != 0) io_failure("write", e.target, errno);
    e.temp.clear();
  }
}

}  // namespace satlayout
