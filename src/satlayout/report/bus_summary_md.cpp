#include "satlayout/report/bus_summary_md.hpp"

#include "satlayout/report/bus_reference.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace satlayout::bus {
namespace {

std::string g(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : "-"; }
std::string mm(double v) { return fmt::format("{:.2f}", 1e3 * v); }

using Cells = std::vector<std::string>;

// The markdown being written. For study L's satellite (`reference: study_l`)
// tables get a column of its published values and headings its table
// numbers; for any other satellite neither.
struct Summary {
  std::string s;
  bool study_l = false;

  void table(const Cells& names) {
    row(names);
    s += "|";
    for (std::size_t i = 0; i < names.size(); ++i) s += "---|";
    s += "\n";
  }
  void table(Cells names, const std::string& study_heading) {
    if (study_l) names.push_back(study_heading);
    table(names);
  }
  void row(const Cells& cells) {
    s += "|";
    for (const auto& c : cells) s += " " + c + " |";
    s += "\n";
  }
  void row(Cells cells, const std::string& study_cell) {
    if (study_l) cells.push_back(study_cell);
    row(cells);
  }
  // "## title (tables)" for study L's satellite, "## title" otherwise.
  void heading(const std::string& title, const std::string& tables) {
    s += study_l ? fmt::format("## {} ({})\n\n", title, tables) : fmt::format("## {}\n\n", title);
  }
};

int study_floor(const std::string& unit) {
  for (const auto& u : study_l::kTable8)
    if (u.unit == unit) return u.floor;
  return 0;
}

std::string study_distance(const std::string& constraint) {
  for (const auto& d : study_l::kTables13And14)
    if (d.constraint == constraint) return g(d.mm);
  return "-";
}

std::string study_position(const std::string& unit) {
  for (const auto& p : study_l::kTable10)
    if (p.unit == unit) return fmt::format("{:.2f}, {:.2f}, {:.1f}", p.x_mm, p.y_mm, p.angle_deg);
  return "-";
}

// Study L's value of a derived configuration number, "-" where it gives none.
std::string study_number(const std::string& name) {
  if (name == "bus size x") return g(study_l::kBusSize[0]);
  if (name == "bus size y") return g(study_l::kBusSize[1]);
  if (name == "bus height") return g(study_l::kBusSize[2]);
  if (name == "floor 2 height") return g(study_l::kFloorHeights[0]);
  if (name == "floor 3 height") return g(study_l::kFloorHeights[1]);
  if (name == "fairing largest square section") return fmt::format("{:.3f}", study_l::kFairingSquareSide);
  return "-";
}

void configuration_section(Summary& out, const BusDesign& d) {
  const auto& c = d.config;
  out.s += "## Configuration design (SPEC §3.1)\n\n";
  out.table({"number", "value", "unit", "rule"}, "study L");
  for (const auto& n : c.numbers)
    out.row({n.name, g(n.value), n.unit.empty() ? "-" : n.unit, n.rule}, study_number(n.name));
  const auto& m = c.budget;
  out.s += fmt::format("\n**Mass budget.** structure {:.1f}, units {:.1f}, other {:.1f}, arrays {:.1f}, tank shells {:.1f} "
                       "→ dry {:.1f} kg; propellant {:.1f} → wet {:.1f} kg against {:.0f} kg to GTO: margin {:.1f} % "
                       "(required {:.1f} %) — {}.\n\n",
                       m.structure, m.equipment, m.other, m.arrays, m.tank_shells, m.dry, m.propellant, m.wet,
                       m.capacity, 100 * m.margin, 100 * m.required_margin,
                       m.margin >= m.required_margin ? "met" : "NOT met");
  const auto& k = d.conditions;
  out.s += "**First modes (analytic, launch condition).**\n\n";
  out.table({"mode", "estimate [Hz]", "required [Hz]", "verdict"}, "study L (FE)");
  out.row({"lateral", fmt::format("{:.2f}", k.lateral.frequency_hz), fmt::format("> {:.1f}", k.lateral.required_hz),
           k.lateral.satisfied ? "met" : "NOT met"},
          g(study_l::kFirstModeHz));
  out.row({"axial", fmt::format("{:.2f}", k.axial.frequency_hz), fmt::format("> {:.1f}", k.axial.required_hz),
           k.axial.satisfied ? "met" : "NOT met"},
          "-");
  out.s += "\n";
}

void primary_layout_section(Summary& out, const BusSpec& spec, const BusDesign& d) {
  out.heading("Primary layout", "Table 8");
  out.s += fmt::format("Objective |z_m − z_e| with z_e = {} m: **{}** ({}; {}), bound {}. Alternative: {} gives {}.\n\n",
                       g(spec.primary.expected_com_z), g(d.assignment.objective), d.assignment.method,
                       d.assignment.proven_optimal ? "proven optimum" : "no optimality proof", g(d.assignment.bound),
                       d.alternative.method, d.alternative.floor_of.empty() ? "no assignment" : g(d.alternative.objective));
  out.table({"unit", "floor", "pinned"}, "study L (Table 8)");
  for (std::size_t i = 0; i < d.problem.units.size(); ++i) {
    const auto& u = d.problem.units[i];
    const int floor = study_floor(u.name);
    out.row({u.name, std::to_string(d.assignment.floor_of[i] + 1), u.pinned >= 0 ? "yes" : "no"},
            floor == 0 ? "-" : std::to_string(floor));
  }
  const auto used = d.problem.used_area(d.assignment.floor_of);
  out.s += "\n";
  out.table({"floor", "S_j [m²]", "γ_j", "γ_j S_floor [m²]"});
  for (std::size_t j = 0; j < used.size(); ++j)
    out.row({std::to_string(j + 1), fmt::format("{:.4f}", used[j]), fmt::format("{:.3f}", d.problem.floors[j].gamma),
             fmt::format("{:.4f}", d.problem.floors[j].gamma * d.problem.floors[j].area)});
}

void detail_layout_section(Summary& out, const BusDesign& d) {
  const auto& ls = d.layout;
  const auto& best = d.best();
  out.s += out.study_l ? "\n## Detail layout (Table 10: positions, CoM in B)\n\n" : "\n## Detail layout (positions, CoM in B)\n\n";
  out.table({"unit", "floor", "x [mm]", "y [mm]", "z [mm]", "rotation [deg]"}, "study L x, y [mm], α [deg]");
  for (std::size_t i = 0; i < ls.components.size(); ++i) {
    const auto& comp = ls.components[i];
    const double turn = std::remainder(best.pose[3 * i + 2], 2 * std::numbers::pi) * 180 / std::numbers::pi;
    out.row({comp.name, ls.domains[comp.domain].face, mm(best.pose[3 * i]), mm(best.pose[3 * i + 1]),
             mm(layout::component_z(ls, i)), fmt::format("{:.0f}", turn)},
            study_position(comp.name));
  }
  out.s += out.study_l ? "\nStudy L's boxes turn freely (α); here boxes turn by quarter turns so their sides stay "
                         "parallel to the walls.\n"
                       : "\nBoxes turn by quarter turns so their sides stay parallel to the walls.\n";
}

void mass_table(Summary& out, const MassProperties& mp, const std::array<double, 3>& moments,
                const std::array<double, 3>& com, const std::array<double, 3>* products) {
  out.table({"quantity", out.study_l ? "this design" : "value"}, "study L");
  out.row({"mass [kg]", fmt::format("{:.3f}", mp.mass)}, "-");
  const char* axes[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k)
    out.row({fmt::format("I{}{} [kg·m²]", axes[k], axes[k]), fmt::format("{:.3f}", mp.inertia_C(k, k))}, g(moments[k]));
  const double pr[] = {mp.products.xy, mp.products.yz, mp.products.xz};
  const char* pn[] = {"Ixy", "Iyz", "Ixz"};
  for (int k = 0; k < 3; ++k)
    out.row({fmt::format("{} [kg·m²]", pn[k]), fmt::format("{:.3e}", pr[k])}, products ? g((*products)[k]) : "~1e-6");
  out.row({"Σ\\|products\\| [kg·m²]",
           fmt::format("{:.3e}", std::abs(mp.products.xy) + std::abs(mp.products.yz) + std::abs(mp.products.xz))},
          "-");
  for (int k = 0; k < 3; ++k)
    out.row({fmt::format("CoM {} [mm]", axes[k]), fmt::format("{:.3f}", 1e3 * mp.com_B[k])}, fmt::format("{:.3f}", 1e3 * com[k]));
}

void conditions_section(Summary& out, const BusDesign& d) {
  const auto& k = d.conditions;
  out.s += "\n";
  out.heading("Nominal condition, tanks empty, arrays deployed", "Table 11");
  mass_table(out, k.nominal, study_l::kNominalMoments, study_l::kNominalCom, nullptr);
  out.s += "\n";
  out.heading("Launch condition, tanks full, arrays stowed", "Table 12");
  mass_table(out, k.launch, study_l::kLaunchMoments, study_l::kLaunchCom, &study_l::kLaunchProducts);
  out.s += fmt::format("\nCoM migration nominal − launch: ({:.2f}, {:.2f}, {:.2f}) mm", 1e3 * k.com_migration_B.x(),
                       1e3 * k.com_migration_B.y(), 1e3 * k.com_migration_B.z());
  out.s += out.study_l ? fmt::format(" (study L: {:.2f} mm along Z).\n", 1e3 * study_l::kComMigrationZ) : ".\n";
}

bool geometric(const layout::ConstraintCheck& con) {
  return con.name.rfind("separation", 0) == 0 || con.name.rfind("inside", 0) == 0 || con.name.rfind("keep-out", 0) == 0;
}

void constraints_section(Summary& out, const BusDesign& d) {
  const auto& best = d.best();
  out.s += out.study_l ? "\n## Distance rules (Tables 13 and 14) and every other constraint\n\n"
                       : "\n## Distance rules and every other constraint\n\n";
  out.table({"constraint", "value", "sense", "limit", "unit", "ok"}, "study L value");
  int geometric_checks = 0, geometric_ok = 0;
  for (const auto& con : best.report.constraints) {
    if (geometric(con)) {  // summarised below
      ++geometric_checks;
      geometric_ok += con.satisfied ? 1 : 0;
      continue;
    }
    const bool metres = con.unit == "m";
    std::string name = con.name;
    for (std::size_t at = name.find('|'); at != std::string::npos; at = name.find('|', at + 2)) name.replace(at, 1, "\\|");
    out.row({name, metres ? mm(con.value) : g(con.value), con.at_most ? "≤" : "≥", metres ? mm(con.limit) : g(con.limit),
             metres ? "mm" : con.unit, con.satisfied ? "yes" : "NO"},
            study_distance(con.name));
  }
  out.s += fmt::format("\nExact geometry: {}/{} separation, containment and keep-out checks hold; deepest overlap {} m.\n",
                       geometric_ok, geometric_checks, g(best.report.deepest_overlap));
}

void stability_section(Summary& out, const BusDesign& d) {
  const auto& k = d.conditions;
  out.s += "\n";
  out.heading("Stability inequalities, nominal condition, region B", "Table 15");
  out.table({"term", "value", "limit", "verdict"}, "study L");
  for (std::size_t i = 0; i < k.stability.size(); ++i)
    out.row({k.stability[i].name, fmt::format("{:.4f}", k.stability[i].value), "≤ 0",
             k.stability[i].satisfied ? "holds" : "violated"},
            fmt::format("{:.4f}", study_l::kStability[i]));
  if (out.study_l)
    out.s += "\nStudy L's g7 is printed with the opposite sign of its eq. 15 (docs/layout.md); its g11 is violated, "
             "acceptable for a three-axis-stabilised satellite.\n";
}

void runs_section(Summary& out, const BusDesign& d) {
  out.s += "\n";
  out.heading("Runs", "Table 9");
  out.table({"seed", "feasible", "Σ\\|products\\| [kg·m²]", "annealing steps"});
  for (const auto& r : d.runs)
    out.row({std::to_string(r.seed), r.report.feasible ? "yes" : "no", fmt::format("{:.3e}", r.report.objective),
             std::to_string(r.annealing_steps)});
  out.s += fmt::format("\nSuccess rate {}/{}", d.statistics.feasible, d.statistics.runs);
  if (out.study_l)
    out.s += fmt::format(" (study L: {:.0f} % over 10 runs, mean {:.2f} s a run)", 100 * study_l::kSuccessRate,
                         study_l::kMeanRunSeconds);
  out.s += ". Wall times: timing.json.\n";
}

}  // namespace

std::string bus_summary_markdown(const BusSpec& spec, const BusDesign& d) {
  Summary out;
  out.study_l = spec.reference == ReferenceStudy::study_l;
  out.s += fmt::format("# Bus design: {}\n\nSource: `{}`. Launcher: {}. SI units unless a column says otherwise; "
                       "products of inertia in the positive-sum convention (Ixy = Σ m x y about the CoM).\n\n",
                       spec.description, spec.source, spec.launcher.name);
  out.s += fmt::format("Verdict: detail layout **{}** ({} of {} runs exactly feasible in the last attempt, {} attempt(s)).\n\n",
                       d.feasible ? "exactly feasible" : "NOT feasible", d.statistics.feasible, d.statistics.runs,
                       d.attempts.size());
  configuration_section(out, d);
  primary_layout_section(out, spec, d);
  detail_layout_section(out, d);
  conditions_section(out, d);
  constraints_section(out, d);
  stability_section(out, d);
  runs_section(out, d);
  return out.s;
}

}  // namespace satlayout::bus
