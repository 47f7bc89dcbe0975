#include "satlayout/report/bus_summary_md.hpp"

#include "satlayout/report/bus_reference.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <numbers>

namespace satlayout::bus {
namespace {

std::string g(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : "-"; }
std::string mm(double v) { return fmt::format("{:.2f}", 1e3 * v); }

// Study L's Table 8 (SPEC §3.5).
const std::map<std::string, int> kTable8 = {
    {"PRP1", 1},  {"PRP2", 1},  {"PLR", 2},   {"PLT", 2},  {"PWB1", 2},  {"PWB2", 2},  {"PWC", 2},  {"ACGR1", 2},
    {"ACMW4", 2}, {"OBDH", 3},  {"TCRT", 3},  {"TCRR", 3}, {"TCI", 3},   {"ACGR2", 3}, {"ACMW1", 3}, {"ACMW2", 3},
    {"ACMW3", 3}};
// Tables 13 and 14 (mm), by constraint name.
const std::map<std::string, double> kDistances = {
    {"near TCRT - TCI", 207.13},   {"near TCRT - OBDH", 511.64}, {"near TCRR - OBDH", 515.55},
    {"near wall PLT +y", 105},     {"near wall PLR -y", 105},    {"near wall PWB1 +y", 153.5},
    {"near wall PWB2 -y", 153.5},  {"far PLR - PLT", 1348.28},   {"far TCRT - TCRR", 977.11}};

void mass_table(std::string& s, const MassProperties& mp, const std::array<double, 3>& moments,
                const std::array<double, 3>& com, const std::array<double, 3>* products) {
  s += "| quantity | this design | study L |\n|---|---|---|\n";
  s += fmt::format("| mass [kg] | {:.3f} | - |\n", mp.mass);
  const char* axes[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k)
    s += fmt::format("| I{}{} [kg·m²] | {:.3f} | {} |\n", axes[k], axes[k], mp.inertia_C(k, k), g(moments[k]));
  const double pr[] = {mp.products.xy, mp.products.yz, mp.products.xz};
  const char* pn[] = {"Ixy", "Iyz", "Ixz"};
  for (int k = 0; k < 3; ++k)
    s += fmt::format("| {} [kg·m²] | {:.3e} | {} |\n", pn[k], pr[k], products ? g((*products)[k]) : "~1e-6");
  s += fmt::format("| Σ\\|products\\| [kg·m²] | {:.3e} | - |\n",
                   std::abs(mp.products.xy) + std::abs(mp.products.yz) + std::abs(mp.products.xz));
  for (int k = 0; k < 3; ++k)
    s += fmt::format("| CoM {} [mm] | {:.3f} | {:.3f} |\n", axes[k], 1e3 * mp.com_B[k], 1e3 * com[k]);
}

}  // namespace

std::string bus_summary_markdown(const BusSpec& spec, const BusDesign& d) {
  const auto& c = d.config;
  std::string s;
  s += fmt::format("# Bus design: {}\n\nSource: `{}`. Launcher: {}. SI units unless a column says otherwise; products "
                   "of inertia in the positive-sum convention (Ixy = Σ m x y about the CoM).\n\n",
                   spec.description, spec.source, spec.launcher.name);
  s += fmt::format("Verdict: detail layout **{}** ({} of {} runs exactly feasible in the last attempt, {} attempt(s)).\n\n",
                   d.feasible ? "exactly feasible" : "NOT feasible", d.statistics.feasible, d.statistics.runs,
                   d.attempts.size());

  s += "## Configuration design (SPEC §3.1)\n\n| number | value | unit | rule | study L |\n|---|---|---|---|---|\n";
  for (const auto& n : c.numbers) {
    std::string ref = "-";
    if (n.name == "bus size x") ref = g(study_l::kBusSize[0]);
    if (n.name == "bus size y") ref = g(study_l::kBusSize[1]);
    if (n.name == "bus height") ref = g(study_l::kBusSize[2]);
    if (n.name == "floor 2 height") ref = g(study_l::kFloorHeights[0]);
    if (n.name == "floor 3 height") ref = g(study_l::kFloorHeights[1]);
    if (n.name == "fairing largest square section") ref = "2.143";
    s += fmt::format("| {} | {} | {} | {} | {} |\n", n.name, g(n.value), n.unit.empty() ? "-" : n.unit, n.rule, ref);
  }
  const auto& m = c.budget;
  s += fmt::format("\n**Mass budget.** structure {:.1f}, units {:.1f}, other {:.1f}, arrays {:.1f}, tank shells {:.1f} "
                   "→ dry {:.1f} kg; propellant {:.1f} → wet {:.1f} kg against {:.0f} kg to GTO: margin {:.1f} % "
                   "(required {:.1f} %) — {}.\n\n",
                   m.structure, m.equipment, m.other, m.arrays, m.tank_shells, m.dry, m.propellant, m.wet, m.capacity,
                   100 * m.margin, 100 * m.required_margin, m.margin >= m.required_margin ? "met" : "NOT met");
  const auto& k = d.conditions;
  s += "**First modes (analytic, launch condition).**\n\n| mode | estimate [Hz] | required [Hz] | verdict | study L (FE) |\n|---|---|---|---|---|\n";
  s += fmt::format("| lateral | {:.2f} | > {:.1f} | {} | {} |\n", k.lateral.frequency_hz, k.lateral.required_hz,
                   k.lateral.satisfied ? "met" : "NOT met", g(study_l::kFirstModeHz));
  s += fmt::format("| axial | {:.2f} | > {:.1f} | {} | - |\n\n", k.axial.frequency_hz, k.axial.required_hz,
                   k.axial.satisfied ? "met" : "NOT met");

  s += "## Primary layout (Table 8)\n\n";
  s += fmt::format("Objective |z_m − z_e| with z_e = {} m: **{}** ({}; {}), bound {}. Alternative: {} gives {}.\n\n",
                   g(spec.primary.expected_com_z), g(d.assignment.objective),
                   d.assignment.method, d.assignment.proven_optimal ? "proven optimum" : "no optimality proof",
                   g(d.assignment.bound), d.alternative.method,
                   d.alternative.floor_of.empty() ? "no assignment" : g(d.alternative.objective));
  s += "| unit | floor | pinned | study L (Table 8) |\n|---|---|---|---|\n";
  for (std::size_t i = 0; i < d.problem.units.size(); ++i) {
    const auto it = kTable8.find(d.problem.units[i].name);
    s += fmt::format("| {} | {} | {} | {} |\n", d.problem.units[i].name, d.assignment.floor_of[i] + 1,
                     d.problem.units[i].pinned >= 0 ? "yes" : "no", it == kTable8.end() ? "-" : std::to_string(it->second));
  }
  const auto used = d.problem.used_area(d.assignment.floor_of);
  s += "\n| floor | S_j [m²] | γ_j | γ_j S_floor [m²] |\n|---|---|---|---|\n";
  for (std::size_t j = 0; j < used.size(); ++j)
    s += fmt::format("| {} | {:.4f} | {:.3f} | {:.4f} |\n", j + 1, used[j], d.problem.floors[j].gamma,
                     d.problem.floors[j].gamma * d.problem.floors[j].area);

  const auto& ls = d.layout;
  const auto& best = d.best();
  s += "\n## Detail layout (Table 10: positions, CoM in B)\n\n| unit | floor | x [mm] | y [mm] | z [mm] | rotation [deg] "
       "| study L x, y [mm], α [deg] |\n|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < ls.components.size(); ++i) {
    std::string ref = "-";
    for (const auto& p : study_l::kTable10)
      if (p.unit == ls.components[i].name) ref = fmt::format("{:.2f}, {:.2f}, {:.1f}", p.x_mm, p.y_mm, p.angle_deg);
    s += fmt::format("| {} | {} | {} | {} | {} | {:.0f} | {} |\n", ls.components[i].name,
                     ls.domains[ls.components[i].domain].face, mm(best.pose[3 * i]), mm(best.pose[3 * i + 1]),
                     mm(layout::component_z(ls, i)),
                     std::remainder(best.pose[3 * i + 2], 2 * std::numbers::pi) * 180 / std::numbers::pi, ref);
  }
  s += "\nStudy L's boxes turn freely (α); here boxes turn by quarter turns so their sides stay parallel to the walls.\n";

  s += "\n## Nominal condition, tanks empty, arrays deployed (Table 11)\n\n";
  mass_table(s, k.nominal, study_l::kNominalMoments, study_l::kNominalCom, nullptr);
  s += "\n## Launch condition, tanks full, arrays stowed (Table 12)\n\n";
  mass_table(s, k.launch, study_l::kLaunchMoments, study_l::kLaunchCom, &study_l::kLaunchProducts);
  s += fmt::format("\nCoM migration nominal − launch: ({:.2f}, {:.2f}, {:.2f}) mm (study L: {:.2f} mm along Z).\n",
                   1e3 * k.com_migration_B.x(), 1e3 * k.com_migration_B.y(), 1e3 * k.com_migration_B.z(),
                   1e3 * study_l::kComMigrationZ);

  s += "\n## Distance rules (Tables 13 and 14) and every other constraint\n\n"
       "| constraint | value | sense | limit | unit | ok | study L value |\n|---|---|---|---|---|---|---|\n";
  for (const auto& con : best.report.constraints) {
    if (con.name.rfind("separation", 0) == 0 || con.name.rfind("inside", 0) == 0 || con.name.rfind("keep-out", 0) == 0)
      continue;  // geometric checks: summarised below
    const auto it = kDistances.find(con.name);
    const bool metres = con.unit == "m";
    std::string name = con.name;
    for (std::size_t at = name.find('|'); at != std::string::npos; at = name.find('|', at + 2)) name.replace(at, 1, "\\|");
    s += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", name, metres ? mm(con.value) : g(con.value),
                     con.at_most ? "≤" : "≥", metres ? mm(con.limit) : g(con.limit), metres ? "mm" : con.unit,
                     con.satisfied ? "yes" : "NO", it == kDistances.end() ? "-" : g(it->second));
  }
  int geometric = 0, geometric_ok = 0;
  for (const auto& con : best.report.constraints)
    if (con.name.rfind("separation", 0) == 0 || con.name.rfind("inside", 0) == 0 || con.name.rfind("keep-out", 0) == 0) {
      ++geometric;
      geometric_ok += con.satisfied ? 1 : 0;
    }
  s += fmt::format("\nExact geometry: {}/{} separation, containment and keep-out checks hold; deepest overlap {} m.\n",
                   geometric_ok, geometric, g(best.report.deepest_overlap));

  s += "\n## Stability inequalities, nominal condition, region B (Table 15)\n\n| term | value | limit | verdict | study L |\n|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < k.stability.size(); ++i)
    s += fmt::format("| {} | {:.4f} | ≤ 0 | {} | {:.4f} |\n", k.stability[i].name, k.stability[i].value,
                     k.stability[i].satisfied ? "holds" : "violated", study_l::kStability[i]);
  s += "\nStudy L's g7 is printed with the opposite sign of its eq. 15 (docs/layout.md); its g11 is violated, "
       "acceptable for a three-axis-stabilised satellite.\n";

  s += "\n## Runs (Table 9)\n\n| seed | feasible | Σ\\|products\\| [kg·m²] | annealing steps |\n|---|---|---|---|\n";
  for (const auto& r : d.runs)
    s += fmt::format("| {} | {} | {:.3e} | {} |\n", r.seed, r.report.feasible ? "yes" : "no", r.report.objective,
                     r.annealing_steps);
  s += fmt::format("\nSuccess rate {}/{} (study L: {:.0f} % over 10 runs, mean {:.2f} s a run). Wall times: timing.json.\n",
                   d.statistics.feasible, d.statistics.runs, 100 * study_l::kSuccessRate, study_l::kMeanRunSeconds);
  return s;
}

}  // namespace satlayout::bus
