#pragma once
// The must-show of issue 35 for a written design, from outside the library:
// every demand through `satlayout thrusters allocate CONFIG --torque M
// --method <the spec's> --min-on-time <the spec's> --com k`, at every CoM,
// and its fired error (after the minimum-on-time policy) against the
// tolerance. The demands are derived here, not read from the tool's outputs.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "run_command.hpp"

namespace satlayout::testing {

using Torque = std::array<double, 3>;

// `axes_and_diagonals: m`: +-X, +-Y, +-Z, then the eight cube diagonals (+ before -, x slowest), each of norm m.
inline std::vector<Torque> axes_and_diagonals(double m) {
  std::vector<Torque> out;
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {1.0, -1.0}) {
      Torque v{0, 0, 0};
      v[static_cast<std::size_t>(axis)] = sign * m;
      out.push_back(v);
    }
  const double k = m / std::sqrt(3.0);
  for (double sx : {1.0, -1.0})
    for (double sy : {1.0, -1.0})
      for (double sz : {1.0, -1.0}) out.push_back({sx * k, sy * k, sz * k});
  return out;
}

// The value of `key: value` in the `design:` block of a design file's text
// (a line `design:`, or `  design:` nested in a mission's thruster block;
// first occurrence after it, comment cut), or `fallback`.
inline std::string design_choice(const std::string& text, const std::string& key, const std::string& fallback) {
  const auto block = text.rfind("\ndesign:") != std::string::npos ? text.rfind("\ndesign:") : text.find("\n  design:");
  const auto at = block == std::string::npos ? block : text.find(key + ": ", block);
  if (at == std::string::npos) return fallback;
  const auto start = at + key.size() + 2;
  auto end = text.find_first_of("\n#,}", start);
  std::string v = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
  v.erase(std::remove_if(v.begin(), v.end(), [](char c) { return c == ' ' || c == '"' || c == '\''; }), v.end());
  return v;
}

struct FiredDemandCheck {
  int calls = 0;
  int missed = 0;          //!< fired error above the tolerance
  double worst = 0;        //!< [N*m] largest fired error
  std::string failures;    //!< one line per missed demand (or failed call)
  std::vector<double> fired_error;  //!< [N*m] per call, CoM-major (NaN for a failed call)
};

inline FiredDemandCheck check_fired_demands(const std::filesystem::path& config, const std::vector<Torque>& demands,
                                            const std::string& method, const std::string& policy, int coms,
                                            double tolerance) {
  FiredDemandCheck r;
  for (int com = 0; com < coms; ++com)
    for (const auto& m : demands) {
      char torque[128];
      std::snprintf(torque, sizeof torque, "%.17g,%.17g,%.17g", m[0], m[1], m[2]);
      const auto run = run_satlayout("thrusters allocate '" + config.string() + "' --torque " + torque + " --method " +
                                     method + " --min-on-time " + policy + " --com " + std::to_string(com));
      ++r.calls;
      if (run.exit_code != 0) {
        r.fired_error.push_back(std::nan(""));
        ++r.missed;
        r.failures += "allocate failed: " + run.err + "\n";
        continue;
      }
      const double e = nlohmann::json::parse(run.out)["fired_error"].get<double>();
      r.fired_error.push_back(e);
      r.worst = std::max(r.worst, e);
      if (!(e <= tolerance)) {
        ++r.missed;
        r.failures += "CoM " + std::to_string(com) + " demand " + torque + ": fired error " + std::to_string(e) + "\n";
      }
    }
  return r;
}

}  // namespace satlayout::testing
