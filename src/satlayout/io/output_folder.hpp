#pragma once
// The folder a command writes into (`--out DIR`), opened once and held for
// the run (docs/hardening.md, "Output folders"):
// - one run per folder: the first OutputFolder of a folder in a process takes
//   an exclusive flock on DIR/.satlayout-lock without waiting, so a second
//   run (another process) fails at once with OutputPathError naming the
//   folder. OutputFolders of the same folder, or of a folder inside it, in
//   the same process share that lock (the design pipeline's stage folders);
// - nothing inside it is followed: subfolders are opened relative to the
//   folder's descriptor, one component at a time, with O_NOFOLLOW (a
//   symbolic link where a folder is needed is an OutputPathError), and files
//   are removed with unlinkat relative to their parent, so a link is removed
//   itself, never what it points to.
// DIR itself may be a link the user made: it is resolved once, when opened.
// Relative names ("compare/summary.json") are plain names joined by '/'
// (checked by is_set_name); every function here refuses anything else.

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace satlayout {

inline constexpr const char* kLockName = ".satlayout-lock";
inline constexpr const char* kStagingPrefix = ".satlayout-staging-";

// A file of a set: a plain name (not hidden, no '/'), or a relative path of at
// most 8 such names below each other; never "..", never absolute.
bool is_set_name(std::string_view name);

// An owned file descriptor (closed on destruction).
class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd();
  Fd(Fd&& o) noexcept : fd_(o.release()) {}
  Fd& operator=(Fd&& o) noexcept;
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }
  explicit operator bool() const { return fd_ >= 0; }
  int release() {
    const int f = fd_;
    fd_ = -1;
    return f;
  }

 private:
  int fd_ = -1;
};

class OutputFolder {
 public:
  // Opens `dir`, made when missing. Throws OutputPathError when it cannot be
  // made or opened, is not a folder, a component inside an enclosing held
  // folder is a link, or another process holds its lock.
  explicit OutputFolder(const std::filesystem::path& dir);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }
  int fd() const { return fd_.get(); }

  // The folder `rel` inside this one, opened without following links; made
  // (with its parents) when `create`. An empty Fd when it is missing and not
  // made. Throws OutputPathError when a component is a link or not a folder.
  Fd open_folder(std::string_view rel, bool create) const;
  // Throws OutputPathError when a file could not be moved to `rel`: a parent
  // component is a link or a file, or `rel` is a folder.
  void check_target(std::string_view rel) const;
  // Removes the file (or link) `rel` and then its parents left empty (not
  // this folder). Never goes through a link: when a parent component is a
  // link or not a folder, or `rel` is a folder, nothing is removed. Returns
  // whether a file was removed.
  bool remove_file(std::string_view rel) const;
  // Removes the staging folders of killed runs (kStagingPrefix*) in `rel`
  // ("" = this folder), their contents included, without following links.
  void remove_leftovers(std::string_view rel = {}) const;
  // The text of the file `name` of this folder; empty when missing, a link
  // or not a regular file.
  std::string read_file(std::string_view name) const;
  // Writes `name` of this folder whole (a temporary renamed over it).
  void write_file(std::string_view name, const std::string& contents) const;
  // Flushes this folder's entries (after renames).
  void sync() const;
  // A new staging folder (kStagingPrefix + random) in this folder: its name and descriptor.
  std::pair<std::string, Fd> make_staging() const;

 private:
  struct Root;
  static std::vector<std::weak_ptr<Root>>& held_roots();  // of this process, under a mutex
  std::filesystem::path path_;
  Fd fd_;
  std::shared_ptr<Root> root_;  // the lock holder (this folder or an enclosing one)
};

// The folder `rel` below the folder `base`, opened one component at a time
// without following links (made when `create`); `shown` is base's path for
// messages. An empty Fd when missing and not made; OutputPathError on a link
// or a file.
Fd open_folder_at(int base, std::string_view rel, bool create, const std::filesystem::path& shown);

// Removes the folder (or file, or link) `name` of the folder `dir_fd` and
// everything in it, never following a link. Best effort: what cannot be
// removed stays.
void remove_tree_at(int dir_fd, const std::string& name);

// Writes `contents` to the new file `name` of `dir_fd` (O_EXCL, O_NOFOLLOW),
// flushed. `shown` names it in errors.
void write_new_file_at(int dir_fd, const std::string& name, const std::string& contents, const std::string& shown);

}  // namespace satlayout
