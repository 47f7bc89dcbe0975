#pragma once
// Opens an HTML file in Debian's headless Chromium as a person's browser
// would, and returns the DOM after load and every console message. Tests use
// it to check that a report renders without errors and shows its sections.

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "run_command.hpp"

namespace satlayout::testing {

struct BrowserPage {
  int exit_code = -1;
  std::string dom;
  std::vector<std::string> console;  // lines Chromium logged as CONSOLE
  std::string log;                   // all of Chromium's stderr, for failure messages
};

inline std::string chromium_path() {
  for (const char* p : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if (std::filesystem::exists(p)) return p;
  return {};
}

// screenshot: if not empty, also writes a PNG of the first screen there.
inline BrowserPage open_in_browser(const std::filesystem::path& html, const std::filesystem::path& screenshot = {}) {
  BrowserPage page;
  const auto browser = chromium_path();
  if (browser.empty()) {
    page.log = "chromium is not installed (scripts/setup.sh installs it)";
    return page;
  }
  const auto dir = temp_dir("browser");
  const auto profile = dir / "profile";
  const auto dom = dir / "dom.html";
  const auto err = dir / "stderr.txt";
  const std::string common = "'" + browser + "' --headless --no-sandbox --disable-gpu --no-first-run " +
                             "--user-data-dir='" + profile.string() + "' --enable-logging=stderr --v=0 ";
  const std::string url = "'file://" + std::filesystem::absolute(html).string() + "'";
  std::string cmd = "timeout 120 " + common + "--dump-dom " + url + " >'" + dom.string() + "' 2>'" + err.string() +
                    "' </dev/null";
  int status = std::system(cmd.c_str());
  page.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  page.dom = read_text(dom);
  page.log = read_text(err);
  if (!screenshot.empty()) {
    cmd = "timeout 120 " + common + "--hide-scrollbars --window-size=1280,900 --screenshot='" + screenshot.string() +
          "' " + url + " >/dev/null 2>>'" + err.string() + "' </dev/null";
    status = std::system(cmd.c_str());
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) page.exit_code = 128;
    page.log = read_text(err);
  }
  std::istringstream lines(page.log);
  for (std::string line; std::getline(lines, line);)
    if (line.find(":CONSOLE") != std::string::npos) page.console.push_back(line);
  std::filesystem::remove_all(dir);
  return page;
}

}  // namespace satlayout::testing
