#include "satlayout/design/design_report.hpp"

#include "satlayout/io/html_document.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace satlayout::design {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string svg_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string g(double v) { return fmt::format("{:.6g}", v); }
std::string mm(const json& v) {
  return fmt::format("({:.1f}, {:.1f}, {:.1f})", 1e3 * v[0].get<double>(), 1e3 * v[1].get<double>(), 1e3 * v[2].get<double>());
}
std::string deg(double rad) { return fmt::format("{:.4g} deg", rad * 180 / 3.141592653589793); }

}  // namespace

std::string design_report_html(const json& d, const std::vector<bool>& reused, const fs::path& out) {
  const fs::path st = out / "stages";
  // Sections: summary, requirements, stages, bus, mass, thrusters, capability, simulation.
  HtmlDocument doc(fmt::format("satlayout design: {}", d["mission"].get<std::string>()));
  const int failed = d["failed_requirements"];
  const auto& req = d["requirements"];

  doc.begin_section("summary", "Summary");
  doc.verdict_line(failed == 0 ? Verdict::pass : Verdict::fail,
                   failed == 0 ? fmt::format("All {} requirements met.", req.size())
                               : fmt::format("{} of {} requirements not met (see Requirements).", failed, req.size()));
  const auto& b = d["bus"];
  const auto& t = d["thrusters"];
  doc.paragraph(fmt::format(
      "Mission {} ({}), seed {}, satlayout {}. Bus {:.0f} x {:.0f} x {:.0f} mm, {} floors, wet mass {:.1f} kg; "
      "{} thrusters optimised ({} objective `fuel`, worst over {} CoMs): total on-time {} s.",
      d["mission"].get<std::string>(), d["mission_file"].get<std::string>(), d["seed"].get<std::uint64_t>(),
      d["tool_version"].get<std::string>(), 1e3 * b["size"][0].get<double>(), 1e3 * b["size"][1].get<double>(),
      1e3 * b["size"][2].get<double>(), b["floors"].get<int>(), b["wet_mass"].get<double>(), t["thrusters"].get<int>(),
      t["algorithm"].get<std::string>(), b["path"].size(), g(t["total_on_time"])));
  int n_reused = 0;
  for (bool r : reused) n_reused += r ? 1 : 0;
  doc.note(fmt::format("{} of {} stages reused from the cache of this out folder (their inputs had not changed).",
                       n_reused, reused.size()));
  doc.end_section();

  doc.begin_section("requirements", "Requirements");
  HtmlTable rt{{"stage", "requirement", "value", "limit", "margin", "unit", "verdict"}, {}, {}};
  for (const auto& r : req) {
    const bool pass = r["verdict"] == "pass";
    std::string value = r["value"].is_string() ? r["value"].get<std::string>() : g(r["value"]);
    if (r.contains("commanded_value")) value += " (commanded " + g(r["commanded_value"]) + ")";
    rt.rows.push_back({r["stage"], r["name"], value,
                       r["relation"].get<std::string>() + " " + g(r["limit"]),
                       r["margin"].is_null() ? "-" : g(r["margin"]), r["unit"], pass ? "pass" : "fail"});
    rt.verdicts.push_back(pass ? Verdict::pass : Verdict::fail);
  }
  doc.table(rt, "Every requirement with its value, limit, margin (positive = met with room) and verdict; a thruster "
                "demand's value is the error of the pulses fired, the commanded (allocated) error beside it.");
  doc.end_section();

  doc.begin_section("stages", "Stages and the cache");
  HtmlTable ct{{"stage", "cache", "key", "input", "re-run alone"}, {}, {}};
  for (std::size_t k = 0; k < d["stages"].size(); ++k) {
    const auto& s = d["stages"][k];
    const bool r = k < reused.size() && reused[k];
    ct.rows.push_back({s["name"], r ? "reused (input unchanged)" : "computed", s["key"], s["input"], s["command"]});
    ct.verdicts.push_back(Verdict::info);
  }
  doc.table(ct, "Paths relative to the out folder, commands run from it; the key hashes the stage input, seed, tool version and upstream keys.");
  doc.end_section();

  doc.begin_section("bus", "Bus configuration and layout");
  doc.paragraph(fmt::format("Primary layout by {}; {}/{} detail-layout runs exactly feasible. Launch mass margin {:.2f} % "
                            "(required {:.2f} %); first modes {:.2f} Hz lateral, {:.2f} Hz axial.",
                            b["assignment_method"].get<std::string>(), b["feasible_runs"].get<int>(), b["runs"].get<int>(),
                            100 * b["margin"].get<double>(), 100 * b["required_margin"].get<double>(),
                            b["lateral_hz"].get<double>(), b["axial_hz"].get<double>()));
  doc.figure(svg_file(st / "bus" / "bus.svg"), "Bus three-view (stages/bus/bus.svg).");
  for (const auto& p : b["plans"])
    doc.figure(svg_file(st / "bus" / p.get<std::string>()), "Floor plan " + p.get<std::string>() + ".");
  doc.end_section();

  doc.begin_section("mass", "Mass properties along the CoM path");
  HtmlTable mt{{"point", "fill", "arrays", "mass [kg]", "CoM [mm]", "Ixx [kg*m^2]", "Iyy [kg*m^2]", "Izz [kg*m^2]"}, {}, {}};
  for (const auto& p : b["path"])
    mt.rows.push_back({p["label"], g(p["fill"]), p["arrays"], fmt::format("{:.2f}", p["mass"].get<double>()), mm(p["com"]),
                       g(p["inertia"][0][0]), g(p["inertia"][1][1]), g(p["inertia"][2][2])});
  doc.table(mt, "Bus frame (origin at the launcher-interface centre). The thrusters are optimised about every point.");
  doc.end_section();

  doc.begin_section("thrusters", "Thruster configuration");
  doc.paragraph(fmt::format("{} generations of {} (population {}), {} evaluations; objective {}; e_min {}.",
                            t["generations"].get<int>(), t["algorithm"].get<std::string>(), t["population"].get<int>(),
                            t["evaluations"].get<long long>(), g(t["objective"]), deg(t["e_min"])));
  doc.figure(svg_file(st / "analyze" / "launch.svg"), "Thrusters on the bus box with plume cones, about the launch CoM.");
  doc.figure(svg_file(st / "thrusters" / "convergence.svg"), "Convergence of the optimiser.");
  doc.end_section();

  doc.begin_section("capability", "Capability at both ends of the CoM path");
  HtmlTable at{{"end", "CoM [mm]", "positive spanning", "capability radius [N*m]", "worst e_min", "by"}, {}, {}};
  for (const auto& e : d["analyze"]["ends"]) {
    at.rows.push_back({e["label"], mm(e["com"]), e["positive_spanning"].get<bool>() ? "yes" : "no", g(e["capability_radius"]),
                       deg(e["e_min_worst"]), e["e_min_worst_thruster"]});
    at.verdicts.push_back(e["positive_spanning"].get<bool>() ? Verdict::pass : Verdict::fail);
  }
  doc.table(at, "From stages/analyze/input.yaml (satlayout thrusters analyze).");
  doc.figure(svg_file(st / "analyze" / "end-of-life.svg"), "Thrusters about the end-of-life CoM.");
  doc.end_section();

  doc.begin_section("simulation", "Closed-loop simulation");
  HtmlTable sm{{"run", "fuel [g]", "on-time [s]", "pulses", "settling [s]", "max error after settling", "final error"}, {}, {}};
  const double budget = d["pointing_requirement"];
  for (const auto& r : d["simulate"]["runs"]) {
    const auto& m = r["max_error_after_settling"];
    sm.rows.push_back({r["name"], g(1e3 * r["fuel"].get<double>()), g(r["total_on_time"]), std::to_string(r["pulses"].get<long long>()),
                       r["settling_time"].is_null() ? "never" : g(r["settling_time"]), m.is_null() ? "never settled" : deg(m),
                       deg(r["final_error"])});
    sm.verdicts.push_back(!m.is_null() && m.get<double>() <= budget ? Verdict::pass : Verdict::fail);
  }
  doc.table(sm, fmt::format("Pointing requirement after settling: {}.", deg(budget)));
  for (const auto& r : d["simulate"]["runs"]) {
    const fs::path dir = st / "simulate" / r["name"].get<std::string>();
    doc.figure(svg_file(dir / "error.svg"), "Pointing error, " + r["name"].get<std::string>() + ".");
    doc.figure(svg_file(dir / "firing.svg"), "Firing timeline, " + r["name"].get<std::string>() + ".");
  }
  doc.end_section();
  return doc.str();
}

}  // namespace satlayout::design
