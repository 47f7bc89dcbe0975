#include "satlayout/report/bus_result_json.hpp"

#include "satlayout/report/bus_reference.hpp"
#include "satlayout/report/layout_result_json.hpp"
#include "satlayout/report/mass_json.hpp"

#include <algorithm>
#include <cmath>

namespace satlayout::bus {
namespace {

nlohmann::json modal_json(const ModalResult& m) {
  return {{"frequency", m.frequency_hz}, {"required", m.required_hz}, {"satisfied", m.satisfied}, {"unit", "Hz"}};
}

}  // namespace

nlohmann::json input_json(const std::string& text) {
  constexpr std::size_t kPiece = 4000;  // below the YAML reader's 4096-byte values
  auto lines = nlohmann::json::array();
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t line_end = std::min(text.find('\n', start), text.size() - 1) + 1;
    std::size_t end = std::min(line_end, start + kPiece);
    while (end < line_end && end > start + 1 && (static_cast<unsigned char>(text[end]) & 0xc0) == 0x80) --end;
    lines.push_back(text.substr(start, end - start));
    start = end;
  }
  return lines;
}

std::optional<std::string> input_text(const nlohmann::json& j) {
  if (!j.is_array()) return std::nullopt;
  std::string text;
  for (const auto& line : j) {
    if (!line.is_string()) return std::nullopt;
    text += line.get<std::string>();
  }
  return text;
}

nlohmann::json assignment_json(const AssignmentProblem& p, const Assignment& a) {
  nlohmann::json j;
  j["method"] = a.method;
  if (a.floor_of.empty()) return j;
  j["objective"] = a.objective;
  j["objective_unit"] = "m (|z_m - z_e|)";
  j["proven_optimal"] = a.proven_optimal;
  j["bound"] = a.bound;
  j["nodes_or_evaluations"] = a.nodes;
  j["com_z"] = p.com_z(a.floor_of);
  auto units = nlohmann::json::array();
  for (std::size_t i = 0; i < p.units.size(); ++i)
    units.push_back({{"unit", p.units[i].name},
                     {"floor", a.floor_of[i] + 1},
                     {"pinned", p.units[i].pinned >= 0},
                     {"z", p.unit_z(i, static_cast<std::size_t>(a.floor_of[i]))}});
  j["units"] = units;
  const auto s = p.used_area(a.floor_of);
  auto floors = nlohmann::json::array();
  for (std::size_t f = 0; f < p.floors.size(); ++f)
    floors.push_back({{"floor", f + 1},
                      {"used_area", s[f]},
                      {"admitted_area", p.floors[f].gamma * p.floors[f].area},
                      {"gamma", p.floors[f].gamma},
                      {"fill", s[f] / p.floors[f].area}});
  j["floors"] = floors;
  return j;
}

nlohmann::json configuration_json(const BusConfiguration& c) {
  nlohmann::json conf;
  conf["bus_size"] = to_json(c.size);
  conf["floor_outline"] = {c.floor_outline.x(), c.floor_outline.y()};
  conf["central_cylinder_radius"] = c.cylinder_radius;
  conf["fairing_square_side"] = c.square_side;
  conf["tank_stack_top"] = c.stack_height;
  auto floors = nlohmann::json::array();
  for (const auto& f : c.floors)
    floors.push_back({{"floor", f.number},
                      {"plate_z", f.plate_z},
                      {"face_z", f.face_z},
                      {"clear_height", f.clear_height},
                      {"area", f.area},
                      {"spacing_set_by", f.governed_by}});
  conf["floors"] = floors;
  auto tanks = nlohmann::json::array();
  for (const auto& t : c.tanks)
    tanks.push_back({{"name", t.tank.name},
                     {"radius", t.tank.radius},
                     {"length", t.length},
                     {"center_z", t.center_z},
                     {"volume", t.tank.volume},
                     {"propellant_mass", t.tank.propellant_mass},
                     {"shell_mass", t.tank.shell_mass}});
  conf["tanks"] = tanks;
  auto numbers = nlohmann::json::array();
  for (const auto& n : c.numbers)
    numbers.push_back({{"name", n.name}, {"value", n.value}, {"unit", n.unit}, {"rule", n.rule}});
  conf["derived"] = numbers;
  return conf;
}

nlohmann::json mass_budget_json(const MassBudget& m) {
  return {{"structure", m.structure},     {"equipment", m.equipment}, {"other", m.other},
          {"solar_arrays", m.arrays},     {"tank_shells", m.tank_shells}, {"dry", m.dry},
          {"propellant", m.propellant},   {"wet", m.wet},             {"capacity", m.capacity},
          {"margin", m.margin},           {"required_margin", m.required_margin},
          {"satisfied", m.margin >= m.required_margin}};
}

nlohmann::json modal_estimate_json(const Conditions& k) {
  return {{"lateral", modal_json(k.lateral)},
          {"axial", modal_json(k.axial)},
          {"model", "central cylinder as a thin-walled cantilever clamped at z = 0, launch-condition "
                    "masses lumped at their CoM heights, Rayleigh quotient with the 1 g static "
                    "deflection (docs/bus-design.md)"}};
}

namespace {

nlohmann::json attempts_json(const BusDesign& d) {
  auto attempts = nlohmann::json::array();
  for (const auto& a : d.attempts) {
    auto floor_of = nlohmann::json::array();
    for (int f : a.assignment.floor_of) floor_of.push_back(f + 1);
    attempts.push_back({{"gamma", a.gamma},
                        {"floor_of_units", floor_of},
                        {"objective", a.assignment.objective},
                        {"feasible_runs", a.feasible_runs},
                        {"tightened_floors", a.tightened}});
  }
  return attempts;
}

nlohmann::json detail_runs_json(const BusDesign& d) {
  auto runs = nlohmann::json::array();
  for (const auto& r : d.runs)
    runs.push_back({{"seed", r.seed},
                    {"feasible", r.report.feasible},
                    {"objective", r.report.objective},
                    {"annealing_steps", r.annealing_steps},
                    {"local_evaluations", r.local_evaluations},
                    {"deepest_overlap", r.report.deepest_overlap}});
  return runs;
}

}  // namespace

// Study L's value beside each term only for study L's satellite.
nlohmann::json conditions_json(const Conditions& k, bool with_study_l) {
  auto stab = nlohmann::json::array();
  for (std::size_t i = 0; i < k.stability.size(); ++i) {
    nlohmann::json term{{"name", k.stability[i].name},
                        {"value", k.stability[i].value},
                        {"limit", k.stability[i].limit},
                        {"sense", "<="},
                        {"satisfied", k.stability[i].satisfied}};
    if (with_study_l) term["study_l"] = study_l::kStability[i];
    stab.push_back(term);
  }
  return {{"launch", {{"description", "tanks full, arrays stowed"}, {"mass_properties", to_json(k.launch)}}},
          {"nominal", {{"description", "tanks empty, arrays deployed"}, {"mass_properties", to_json(k.nominal)}}},
          {"com_migration", to_json(k.com_migration_B)},
          {"stability", stab},
          {"stability_region", "B (study L eq. 17, docs/layout.md)"}};
}

nlohmann::json bus_design_json(const BusSpec& spec, const BusDesign& d) {
  nlohmann::json j;
  j["format"] = kBusDesignFormat;
  // The input the design was made from: `layout check` recomputes every
  // claim of this section from it (report/layout_result_check).
  j["input"] = input_json(spec.input_text);
  j["configuration"] = configuration_json(d.config);
  j["mass_budget"] = mass_budget_json(d.config.budget);
  j["modal_estimate"] = modal_estimate_json(d.conditions);
  nlohmann::json primary = assignment_json(d.problem, d.assignment);
  primary["expected_com_z"] = spec.primary.expected_com_z;
  primary["gamma0"] = spec.primary.gamma0;
  primary["alternative"] = assignment_json(d.problem, d.alternative);
  j["primary_layout"] = primary;
  j["attempts"] = attempts_json(d);
  j["stop_reason"] = d.stop_reason;
  j["detail_runs"] = detail_runs_json(d);
  j["detail_statistics"] = {{"runs", d.statistics.runs},
                            {"feasible_runs", d.statistics.feasible},
                            {"success_rate", d.statistics.success_rate},
                            {"best_run_seed", d.best().seed}};
  j["conditions"] = conditions_json(d.conditions, spec.reference == ReferenceStudy::study_l);
  return j;
}

nlohmann::json bus_result_json(const BusSpec& spec, const BusDesign& d) {
  nlohmann::json j = layout::layout_result_json(d.layout, d.layout_settings, d.best().pose, d.best().report);
  j["design"] = bus_design_json(spec, d);
  return j;
}

nlohmann::json bus_timing_json(const BusDesign& d) {
  auto runs = nlohmann::json::array();
  for (const auto& r : d.runs) runs.push_back({{"seed", r.seed}, {"seconds", r.seconds}, {"cpu_seconds", r.cpu_seconds}});
  return {{"primary_layout_seconds", d.primary_seconds},
          {"primary_layout_method", d.assignment.method},
          {"alternative_seconds", d.alternative_seconds},
          {"alternative_method", d.alternative.method},
          {"detail_layout_seconds", d.detail_seconds},
          {"detail_runs", runs},
          {"median_seconds", d.statistics.median_seconds},
          {"median_cpu_seconds", d.statistics.median_cpu_seconds},
          {"mean_seconds", d.statistics.mean_seconds},
          {"unit", "s"}};
}

}  // namespace satlayout::bus
