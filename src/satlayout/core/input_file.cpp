#include "satlayout/core/input_file.hpp"

#include "satlayout/core/error.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace satlayout {
namespace {

[[noreturn]] void refuse(const std::string& path, const std::string& rule) {
  throw InputError(SourceLocation{path, 0, 0, ""}, "", rule);
}

class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

std::string read_input_file(const std::string& path, std::size_t max_bytes) {
  // O_NONBLOCK: opening a FIFO with no writer must not wait; the type check
  // below refuses it anyway.
  const FileDescriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
  if (fd.get() < 0) refuse(path, fmt::format("cannot open the file for reading ({})", std::strerror(errno)));
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) refuse(path, fmt::format("cannot inspect the file ({})", std::strerror(errno)));
  if (S_ISDIR(st.st_mode)) refuse(path, "is a folder, not a file");
  if (!S_ISREG(st.st_mode)) refuse(path, "must be a regular file (not a device, FIFO or socket)");
  if (static_cast<unsigned long long>(st.st_size) > max_bytes)
    refuse(path, fmt::format("the file is larger than the limit of {} bytes", max_bytes));
  std::string text;
  text.resize(static_cast<std::size_t>(st.st_size));
  std::size_t used = 0;
  // Read at most max_bytes + 1, so a file that grows while read is caught too.
  for (;;) {
    if (used == text.size()) {
      if (text.size() > max_bytes) break;
      text.resize(std::min(max_bytes + 1, std::max<std::size_t>(text.size() * 2, 4096)));
    }
    const ssize_t n = ::read(fd.get(), text.data() + used, text.size() - used);
    if (n < 0) {
      if (errno == EINTR) continue;
      refuse(path, fmt::format("cannot read the file ({})", std::strerror(errno)));
    }
    if (n == 0) break;
    used += static_cast<std::size_t>(n);
  }
  if (used > max_bytes) refuse(path, fmt::format("the file is larger than the limit of {} bytes", max_bytes));
  text.resize(used);
  return text;
}

}  // namespace satlayout
