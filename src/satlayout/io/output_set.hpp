#pragma once
// Output sets (docs/hardening.md): a command that writes several files
// writes them as one set, so a reader never sees files of two runs together.
//
// OutputSet, for a folder (`--out DIR`):
//   1. add() writes each file into a staging folder DIR/.satlayout-staging-*
//      (nothing in DIR changes until commit);
//   2. commit() removes the old main file first (its absence marks the set as
//      incomplete), records old + new names in the manifest, removes the files
//      the tool wrote last time that the new set lacks, renames the new files
//      into place, writes the manifest of the new set, and renames the main
//      file (result.json) last: its presence means the set is complete.
//   The manifest DIR/.satlayout-manifest lists the files the tool wrote; only
//   those are ever removed, never a file the tool did not write.
//   An OutputSet destroyed before commit() (error, signal) removes its staging
//   folder and leaves DIR as it was.
//   DIR is an OutputFolder (io/output_folder.hpp): locked for one run, and
//   nothing inside it followed: a manifest entry below a link is skipped, a
//   link where a new file needs a folder is an OutputPathError (exit 2).
//
// StagedFiles, for files at separate paths (`--out FILE --svg FILE`): each is
// staged as a temporary beside its target, then all are renamed in order,
// the main file last; nothing is renamed unless every file was staged.

#include "satlayout/io/output_folder.hpp"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace satlayout {

inline constexpr const char* kManifestName = ".satlayout-manifest";

class OutputSet {
 public:
  // Creates `dir` when missing and removes the staging folders killed runs
  // left there. `main_file` is the name renamed last. Throws OutputPathError
  // naming the folder when it cannot be used (see OutputFolder).
  OutputSet(std::filesystem::path dir, std::string main_file);
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // Stages one file; `name` is a plain file name (not hidden) or a relative
  // path of such names ("compare/summary.json"): subfolders are made as
  // needed, and removed again with the last stale file in them.
  // Throws std::invalid_argument for a bad name, std::runtime_error on I/O.
  void add(const std::string& name, const std::string& contents);

  // Moves the set into place (see above). The main file must have been added.
  // `before_rename` (tests) is called with each name before it is renamed;
  // an exception from it leaves DIR without a main file, never a mixed set.
  void commit(const std::function<void(const std::string&)>& before_rename = {});

  const std::filesystem::path& dir() const { return dir_; }
  // The names the tool last committed to `dir` (the manifest), sorted.
  static std::vector<std::string> manifest(const std::filesystem::path& dir);
  // Removes the set last committed to `dir`: the main file first, then the
  // files its manifest lists, the manifest, and the subfolders (and `dir`)
  // left empty. Files the tool did not write stay, and so does the lock file
  // of a folder this process does not hold through an enclosing one.
  static void discard(const std::filesystem::path& dir, const std::string& main_file);

 private:
  std::filesystem::path dir_;
  std::string main_file_;
  OutputFolder folder_;
  std::string staging_;  // its name in dir_; empty once removed
  Fd staging_fd_;
  std::vector<std::string> names_;
  bool committed_ = false;
};

class StagedFiles {
 public:
  StagedFiles() = default;
  ~StagedFiles();
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;

  // Writes a temporary beside `path`; files are renamed in the order staged.
  void stage(const std::string& path, const std::string& contents);
  void commit();

 private:
  struct Entry {
    std::string target, temp;
  };
  std::vector<Entry> entries_;
};

}  // namespace satlayout
