#include "satlayout/core/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

namespace satlayout {

bool progress_wanted(bool quiet) { return !quiet && isatty(fileno(stderr)) != 0; }

Progress::Progress(std::string label, std::size_t total, bool enabled)
    : label_(std::move(label)),
      total_(total),
      enabled_(enabled),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_ - std::chrono::seconds(1)) {}

Progress::~Progress() {
  if (enabled_ && !finished_) std::fputs("\n", stderr);
}

void Progress::update(std::size_t done, const std::string& note) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(100) && done != total_) return;
  last_draw_ = now;
  draw(done, note);
}

void Progress::finish(const std::string& note) {
  if (!enabled_ || finished_) return;
  draw(total_, note);
  std::fputs("\n", stderr);
  finished_ = true;
}

void Progress::draw(std::size_t done, const std::string& note) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string line = total_ > 0 ? fmt::format("{}: {}/{}", label_, done, total_) : fmt::format("{}: {}", label_, done);
  line += fmt::format("  {:.1f} s", elapsed);
  if (!note.empty()) line += "  " + note;
  fmt::print(stderr, "\r\x1b[2K{}", line);
  std::fflush(stderr);
}

}  // namespace satlayout
