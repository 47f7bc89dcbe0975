#include "satlayout/io/output_folder.hpp"

#include "satlayout/io/atomic_file.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <mutex>
#include <random>
#include <sstream>
#include <vector>

namespace satlayout {
namespace fs = std::filesystem;
namespace {

constexpr int kMaxTreeDepth = 64;                 // remove_tree_at gives up below this
constexpr std::size_t kMaxBookkeepingBytes = 16 << 20;  // read_file reads at most this much

bool is_plain_name(std::string_view name) {
  return !name.empty() && name.front() != '.' && name.find('/') == std::string_view::npos &&
         name.find('\0') == std::string_view::npos && name.size() <= 255;
}

// The components of a relative path; empty, "." and ".." components are refused.
std::vector<std::string> components(std::string_view rel, const fs::path& shown) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= rel.size() && !rel.empty()) {
    const std::size_t slash = rel.find('/', start);
    const std::string_view c = rel.substr(start, slash == std::string_view::npos ? std::string_view::npos : slash - start);
    if (c.empty() || c == "." || c == ".." || c.find('\0') != std::string_view::npos)
      throw OutputPathError(fmt::format("'{}' is not a relative path of plain names", (shown / rel).string()));
    out.emplace_back(c);
    if (slash == std::string_view::npos) break;
    start = slash + 1;
  }
  return out;
}

[[noreturn]] void unusable(const fs::path& p, const std::string& why) {
  throw OutputPathError(fmt::format("--out: cannot use '{}': {}", p.string(), why));
}

// Why `name` of `dir_fd` could not be opened as a folder: a link, a file or the system's reason.
[[noreturn]] void not_a_folder(int dir_fd, const std::string& name, const fs::path& shown, int err) {
  struct stat st {};
  if (::fstatat(dir_fd, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0) {
    if (S_ISLNK(st.st_mode))
      unusable(shown, "it is a symbolic link, and satlayout never writes or removes through a link inside its output folder");
    if (!S_ISDIR(st.st_mode)) unusable(shown, "it is a file, not a folder");
  }
  unusable(shown, std::strerror(err));
}

// Opens the folders `comps` below `base` one by one, never following a link;
// makes the missing ones when `create`. Returns one descriptor per level
// (front: a duplicate of base), or an empty vector when a folder is missing
// and not made.
std::vector<Fd> walk(int base, const std::vector<std::string>& comps, bool create, const fs::path& base_path) {
  std::vector<Fd> fds;
  fds.emplace_back(::fcntl(base, F_DUPFD_CLOEXEC, 0));
  if (!fds.back()) unusable(base_path, std::strerror(errno));
  fs::path shown = base_path;
  for (const auto& c : comps) {
    shown /= c;
    const int at = fds.back().get();
    if (create && ::mkdirat(at, c.c_str(), 0755) != 0 && errno != EEXIST) unusable(shown, std::strerror(errno));
    const int f = ::openat(at, c.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (f < 0) {
      const int err = errno;
      if (err == ENOENT && !create) return {};
      not_a_folder(at, c, shown, err);
    }
    fds.emplace_back(f);
  }
  return fds;
}

std::string random_suffix() {
  static constexpr char kChars[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  static thread_local std::mt19937_64 engine{std::random_device{}()};
  std::string s(6, 'x');
  for (auto& c : s) c = kChars[engine() % (sizeof(kChars) - 1)];
  return s;
}

std::vector<std::string> entries_of(int dir_fd) {
  std::vector<std::string> names;
  const int copy = ::fcntl(dir_fd, F_DUPFD_CLOEXEC, 0);
  if (copy < 0) return names;
  DIR* d = ::fdopendir(copy);
  if (d == nullptr) {
    ::close(copy);
    return names;
  }
  ::rewinddir(d);
  while (const dirent* e = ::readdir(d)) {
    const std::string n = e->d_name;
    if (n != "." && n != "..") names.push_back(n);
  }
  ::closedir(d);
  return names;
}

void remove_tree(int dir_fd, const std::string& name, int depth) {
  struct stat st {};
  if (::fstatat(dir_fd, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) return;
  if (!S_ISDIR(st.st_mode)) {
    ::unlinkat(dir_fd, name.c_str(), 0);
    return;
  }
  if (depth >= kMaxTreeDepth) return;
  const Fd sub(::openat(dir_fd, name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
  if (!sub) return;
  for (const auto& n : entries_of(sub.get())) remove_tree(sub.get(), n, depth + 1);
  ::unlinkat(dir_fd, name.c_str(), AT_REMOVEDIR);
}

// The process holding the flock of the open file `lock_fd` (from
// /proc/locks, Linux), empty when unknown.
std::string lock_holder(int lock_fd) {
  struct stat st {};
  if (::fstat(lock_fd, &st) != 0) return {};
  const std::string file = fmt::format("{:02x}:{:02x}:{}", major(st.st_dev), minor(st.st_dev), st.st_ino);
  std::ifstream in("/proc/locks");
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string index, kind, mode, access, pid, where;
    if (words >> index >> kind >> mode >> access >> pid >> where && kind == "FLOCK" && where == file) return pid;
  }
  return {};
}

// The exclusive lock of a folder: DIR/.satlayout-lock, flocked without
// waiting (the file stays empty, so a folder's bytes do not depend on the
// process). The file is checked to still be the one at that name after
// locking (it could have been replaced in between), else locked again.
Fd lock_folder(int dir_fd, const fs::path& shown) {
  for (int attempt = 0; attempt < 8; ++attempt) {
    Fd lock(::openat(dir_fd, kLockName, O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644));
    if (!lock) {
      if (errno == ELOOP) unusable(shown / kLockName, "it is a symbolic link");
      unusable(shown, fmt::format("cannot create its lock file {} ({})", kLockName, std::strerror(errno)));
    }
    if (::flock(lock.get(), LOCK_EX | LOCK_NB) != 0) {
      if (errno != EWOULDBLOCK) unusable(shown, fmt::format("cannot lock it ({})", std::strerror(errno)));
      const std::string pid = lock_holder(lock.get());
      throw OutputPathError(fmt::format(
          "--out: the folder '{}' is in use by another satlayout run{} (it holds {}); wait for it to finish or choose "
          "another --out",
          shown.string(), pid.empty() ? "" : " (process " + pid + ")", kLockName));
    }
    struct stat held {}, named {};
    if (::fstat(lock.get(), &held) == 0 && ::fstatat(dir_fd, kLockName, &named, AT_SYMLINK_NOFOLLOW) == 0 &&
        held.st_dev == named.st_dev && held.st_ino == named.st_ino)
      return lock;
  }
  unusable(shown, "its lock file keeps being replaced");
}

bool is_within(const fs::path& inner, const fs::path& outer) {
  auto o = outer.begin(), i = inner.begin();
  for (; o != outer.end(); ++o, ++i)
    if (i == inner.end() || *o != *i) return false;
  return true;
}

fs::path normal_absolute(const fs::path& p) {
  fs::path a = fs::absolute(p).lexically_normal();
  if (!a.has_filename() && a.has_parent_path() && a != a.root_path()) a = a.parent_path();
  return a;
}

}  // namespace

bool is_set_name(std::string_view name) {
  if (name.empty() || name.size() > 1024 || name.back() == '/') return false;
  std::size_t start = 0;
  int depth = 0;
  for (;;) {
    const std::size_t slash = name.find('/', start);
    if (!is_plain_name(name.substr(start, slash == std::string_view::npos ? std::string_view::npos : slash - start)))
      return false;
    if (slash == std::string_view::npos) return true;
    if (++depth > 8) return false;
    start = slash + 1;
  }
}

Fd::~Fd() {
  if (fd_ >= 0) ::close(fd_);
}

Fd& Fd::operator=(Fd&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.release();
  }
  return *this;
}

// A folder this process holds the lock of; nested OutputFolders share it.
struct OutputFolder::Root {
  fs::path path;  // absolute, normal
  Fd dir, lock;
  pid_t owner = 0;  // a child made by fork() holds nothing of its parent's
};

namespace {
std::mutex registry_mutex;
}  // namespace

std::vector<std::weak_ptr<OutputFolder::Root>>& OutputFolder::held_roots() {
  static std::vector<std::weak_ptr<Root>> roots;
  return roots;
}

OutputFolder::OutputFolder(const fs::path& dir) : path_(dir) {
  const fs::path abs = normal_absolute(dir);
  const std::lock_guard<std::mutex> guard(registry_mutex);
  auto& roots = held_roots();
  roots.erase(std::remove_if(roots.begin(), roots.end(), [](const auto& w) { return w.expired(); }), roots.end());
  std::shared_ptr<Root> enclosing;
  for (const auto& w : roots)
    if (auto r = w.lock(); r && r->owner == ::getpid() && is_within(abs, r->path) &&
                            (!enclosing || std::distance(r->path.begin(), r->path.end()) >
                                               std::distance(enclosing->path.begin(), enclosing->path.end())))
      enclosing = r;
  if (enclosing) {
    // Inside a folder this run holds: reached from its descriptor, no link followed.
    const std::string rel = abs.lexically_relative(enclosing->path).generic_string();
    auto fds = walk(enclosing->dir.get(), rel == "." ? std::vector<std::string>{} : components(rel, enclosing->path),
                    true, enclosing->path);
    fd_ = std::move(fds.back());
    root_ = std::move(enclosing);
    return;
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  // The user's own path: resolved once, here (it may be a link the user made).
  fd_ = Fd(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (!fd_) {
    const int err = errno;
    if (ec) unusable(dir, fmt::format("cannot create the output folder ({})", ec.message()));
    unusable(dir, err == ENOTDIR ? "it is a file, not a folder" : std::strerror(err));
  }
  auto root = std::make_shared<Root>();
  root->path = abs;
  root->owner = ::getpid();
  root->lock = lock_folder(fd_.get(), dir);
  root->dir = Fd(::fcntl(fd_.get(), F_DUPFD_CLOEXEC, 0));
  if (!root->dir) unusable(dir, std::strerror(errno));
  roots.push_back(root);
  root_ = std::move(root);
}

OutputFolder::~OutputFolder() {
  const std::lock_guard<std::mutex> guard(registry_mutex);
  root_.reset();  // the last one releases the lock
}

Fd open_folder_at(int base, std::string_view rel, bool create, const fs::path& shown) {
  auto fds = walk(base, components(rel, shown), create, shown);
  if (fds.empty()) return Fd();
  return std::move(fds.back());
}

Fd OutputFolder::open_folder(std::string_view rel, bool create) const { return open_folder_at(fd(), rel, create, path_); }

std::pair<std::string, Fd> OutputFolder::make_staging() const {
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::string name = kStagingPrefix + random_suffix();
    if (::mkdirat(fd(), name.c_str(), 0700) != 0) {
      if (errno == EEXIST) continue;
      unusable(path_, fmt::format("cannot create a staging folder in it ({})", std::strerror(errno)));
    }
    Fd f(::openat(fd(), name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
    if (!f) unusable(path_ / name, std::strerror(errno));
    return {name, std::move(f)};
  }
  unusable(path_, "cannot create a staging folder in it");
}

void OutputFolder::check_target(std::string_view rel) const {
  auto comps = components(rel, path_);
  const std::string leaf = comps.back();
  comps.pop_back();
  const auto fds = walk(fd(), comps, false, path_);  // throws on a link or a file
  if (fds.empty()) return;                           // made when the file moves in
  struct stat st {};
  if (::fstatat(fds.back().get(), leaf.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISDIR(st.st_mode))
    unusable(path_ / rel, "it is a folder, where satlayout writes a file");
}

bool OutputFolder::remove_file(std::string_view rel) const {
  auto comps = components(rel, path_);
  const std::string leaf = comps.back();
  comps.pop_back();
  std::vector<Fd> fds;
  try {
    fds = walk(fd(), comps, false, path_);
  } catch (const OutputPathError&) {
    return false;  // through a link or a file: not ours to follow
  }
  if (fds.empty()) return false;
  if (::unlinkat(fds.back().get(), leaf.c_str(), 0) != 0) return false;
  // Parents the tool made for its files, now empty (a folder holding anything else stays).
  for (std::size_t k = comps.size(); k-- > 0;)
    if (::unlinkat(fds[k].get(), comps[k].c_str(), AT_REMOVEDIR) != 0) break;
  return true;
}

void OutputFolder::remove_leftovers(std::string_view rel) const {
  Fd dir;
  try {
    dir = rel.empty() ? Fd(::fcntl(fd(), F_DUPFD_CLOEXEC, 0)) : open_folder(rel, false);
  } catch (const OutputPathError&) {
    return;  // a link or a file: nothing of ours inside
  }
  if (!dir) return;
  for (const auto& n : entries_of(dir.get()))
    if (n.rfind(kStagingPrefix, 0) == 0) remove_tree(dir.get(), n, 0);
}

std::string OutputFolder::read_file(std::string_view name) const {
  const Fd f(::openat(fd(), std::string(name).c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC));
  struct stat st {};
  if (!f || ::fstat(f.get(), &st) != 0 || !S_ISREG(st.st_mode)) return {};
  std::string text;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(f.get(), buf, sizeof(buf));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    if (text.size() > kMaxBookkeepingBytes) break;
  }
  return text;
}

void OutputFolder::write_file(std::string_view name, const std::string& contents) const {
  const std::string target(name);
  const std::string temp = target + ".tmp." + random_suffix();
  write_new_file_at(fd(), temp, contents, (path_ / target).string());
  if (::renameat(fd(), temp.c_str(), fd(), target.c_str()) != 0) {
    const int err = errno;
    ::unlinkat(fd(), temp.c_str(), 0);
    const std::string what = fmt::format("cannot write '{}': {}", (path_ / target).string(), std::strerror(err));
    if (is_unusable_path_error(err)) throw OutputPathError(what);
    throw std::runtime_error(what);
  }
}

void OutputFolder::sync() const { ::fsync(fd()); }

void remove_tree_at(int dir_fd, const std::string& name) { remove_tree(dir_fd, name, 0); }

void write_new_file_at(int dir_fd, const std::string& name, const std::string& contents, const std::string& shown) {
  const Fd f(::openat(dir_fd, name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644));
  if (!f) {
    const int err = errno;
    const std::string what = fmt::format("cannot write '{}': {}", shown, std::strerror(err));
    if (is_unusable_path_error(err)) throw OutputPathError(what);
    throw std::runtime_error(what);
  }
  std::size_t done = 0;
  while (done < contents.size()) {
    const ssize_t n = ::write(f.get(), contents.data() + done, contents.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      throw std::runtime_error(fmt::format("cannot write '{}': {}", shown, std::strerror(err)));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(f.get()) != 0) throw std::runtime_error(fmt::format("cannot write '{}': {}", shown, std::strerror(errno)));
}

}  // namespace satlayout
