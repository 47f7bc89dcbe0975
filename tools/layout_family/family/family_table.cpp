#include "family/family_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <tuple>

namespace satlayout::layout_family {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t k = v.size();
  return k % 2 ? v[k / 2] : 0.5 * (v[k / 2 - 1] + v[k / 2]);
}

// Fields of a CSV line; a field in double quotes may hold commas ("" is a quote).
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t k = 0; k < line.size(); ++k) {
    const char c = line[k];
    if (quoted && c == '"' && k + 1 < line.size() && line[k + 1] == '"') {
      out.back() += '"';
      ++k;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

// The (shape, N, fill) cells in the order they first appear.
std::vector<std::tuple<FamilyShape, int, double>> cells_in_order(const std::vector<FamilyOutcome>& outcomes) {
  std::vector<std::tuple<FamilyShape, int, double>> cells;
  for (const auto& o : outcomes)
    if (std::find(cells.begin(), cells.end(), std::tuple(o.shape, o.n, o.fill)) == cells.end())
      cells.emplace_back(o.shape, o.n, o.fill);
  return cells;
}

}  // namespace

std::string family_csv_header() {
  return "name,shape,n,fill,feasible,objective,known_objective,wall_s,cpu_s,stop,most_violated,resolution\n";
}

std::string family_csv_row(const FamilyOutcome& o) {
  std::string violated;
  for (const char c : o.most_violated) violated += c == '"' ? std::string("\"\"") : std::string(1, c);
  return fmt::format("{},{},{},{:.2f},{},{:.17g},{:.17g},{:.3f},{:.3f},{},\"{}\",{:.6g}\n", o.name,
                     family_shape_name(o.shape), o.n, o.fill, o.feasible ? 1 : 0, o.objective, o.known_objective,
                     o.wall, o.cpu, o.stop, violated, o.resolution);
}

std::vector<FamilyOutcome> read_family_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot be read", path));
  std::string line;
  std::getline(in, line);
  if (const auto header = csv_fields(line); header.size() < 11 || header[0] != "name")
    throw std::runtime_error(fmt::format("{}:1: not a layout_family CSV (its header is '{}')", path, line));
  std::vector<FamilyOutcome> out;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const auto f = csv_fields(line);
    auto bad = [&](const std::string& why) {
      return std::runtime_error(fmt::format("{}:{}: {} in '{}'", path, number, why, line));
    };
    if (f.size() < 11) throw bad(fmt::format("{} fields, expected 11 or 12", f.size()));
    if (f[1] != "circ" && f[1] != "rect") throw bad("shape '" + f[1] + "' is neither circ nor rect");
    if (f[4] != "0" && f[4] != "1") throw bad("feasible '" + f[4] + "' is neither 0 nor 1");
    FamilyOutcome o;
    try {
      o.name = f[0];
      o.shape = f[1] == "circ" ? FamilyShape::circ : FamilyShape::rect;
      o.n = std::stoi(f[2]);
      o.fill = std::stod(f[3]);
      o.feasible = f[4] == "1";
      o.objective = std::stod(f[5]);
      o.known_objective = std::stod(f[6]);
      o.wall = f[7].empty() ? 0 : std::stod(f[7]);
      o.cpu = f[8].empty() ? 0 : std::stod(f[8]);
      o.stop = f[9];
      o.most_violated = f[10];
      o.resolution = f.size() > 11 && !f[11].empty() ? std::stod(f[11]) : 0;
    } catch (const std::logic_error&) {
      throw bad("a number that does not read");
    }
    out.push_back(std::move(o));
  }
  return out;
}

double relative_objective(double objective, double best, double resolution) {
  const double floor = std::max(best, resolution);
  return floor > 0 ? std::max(objective, resolution) / floor - 1 : 0;
}

std::map<std::string, double> best_feasible(const std::vector<std::vector<FamilyOutcome>>& references) {
  std::map<std::string, double> best;
  for (const auto& rows : references)
    for (const auto& o : rows) {
      if (!o.feasible) continue;
      const auto [it, added] = best.emplace(o.name, o.objective);
      if (!added) it->second = std::min(it->second, o.objective);
    }
  return best;
}

std::string family_table(const std::vector<FamilyOutcome>& outcomes, const std::map<std::string, double>& best_known) {
  std::string out =
      "| shape | N | fill | solved | success | median rel. objective | within 1 % | median CPU [s] | median wall [s] |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [shape, n, fill] : cells_in_order(outcomes)) {
    int total = 0, solved = 0;
    std::vector<double> rel, cpu, wall;
    for (const auto& o : outcomes) {
      if (o.shape != shape || o.n != n || o.fill != fill) continue;
      ++total;
      cpu.push_back(o.cpu);
      wall.push_back(o.wall);
      if (!o.feasible) continue;
      ++solved;
      double best = std::min(o.objective, o.known_objective);
      if (const auto it = best_known.find(o.name); it != best_known.end()) best = std::min(best, it->second);
      rel.push_back(relative_objective(o.objective, best, o.resolution));
    }
    const auto within = std::count_if(rel.begin(), rel.end(), [](double x) { return x <= 0.01; });
    out += fmt::format("| {} | {} | {:.2f} | {}/{} | {:.0f} % | {} | {}/{} | {:.2f} | {:.2f} |\n", family_shape_name(shape), n,
                       fill, solved, total, 100.0 * solved / total,
                       rel.empty() ? std::string("–") : fmt::format("{:+.2f} %", 100 * median(rel)), within, solved,
                       median(cpu), median(wall));
  }
  return out;
}

std::string paired_table(const std::vector<std::vector<FamilyOutcome>>& runs,
                         const std::vector<std::vector<FamilyOutcome>>& bases) {
  if (runs.size() != bases.size())
    throw std::invalid_argument(fmt::format("{} run files against {} base files", runs.size(), bases.size()));
  // (run, its base's row or nullptr), pooled over the files.
  std::vector<std::pair<const FamilyOutcome*, const FamilyOutcome*>> rows;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    std::map<std::string, const FamilyOutcome*> by_name;
    for (const auto& o : bases[k]) by_name[o.name] = &o;
    for (const auto& o : runs[k]) {
      const auto it = by_name.find(o.name);
      rows.emplace_back(&o, it == by_name.end() ? nullptr : it->second);
    }
  }
  std::string out =
      "| shape | N | fill | pairs | median change | better / worse | median CPU base → run [s] | median wall base → "
      "run [s] |\n|---|---|---|---|---|---|---|---|\n";
  std::vector<FamilyOutcome> run_rows;
  for (const auto& [o, b] : rows) run_rows.push_back(*o);
  for (const auto& [shape, n, fill] : cells_in_order(run_rows)) {
    int pairs = 0, left_out = 0, better = 0, worse = 0;
    std::vector<double> change, cpu_base, cpu_run, wall_base, wall_run;
    for (const auto& [run_row, base_row] : rows) {
      const FamilyOutcome& o = *run_row;
      if (o.shape != shape || o.n != n || o.fill != fill) continue;
      if (!base_row || !o.feasible || !base_row->feasible) {
        ++left_out;
        continue;
      }
      const FamilyOutcome& b = *base_row;
      ++pairs;
      const double c = relative_objective(o.objective, b.objective, o.resolution);
      change.push_back(c);
      better += c < -0.005;
      worse += c > 0.005;
      cpu_base.push_back(b.cpu);
      cpu_run.push_back(o.cpu);
      wall_base.push_back(b.wall);
      wall_run.push_back(o.wall);
    }
    out += fmt::format("| {} | {} | {:.2f} | {}{} | {} | {} / {} | {:.2f} → {:.2f} | {:.2f} → {:.2f} |\n",
                       family_shape_name(shape), n, fill, pairs,
                       left_out ? fmt::format(" ({} left out)", left_out) : std::string(),
                       change.empty() ? std::string("–") : fmt::format("{:+.2f} %", 100 * median(change)), better, worse,
                       median(cpu_base), median(cpu_run), median(wall_base), median(wall_run));
  }
  return out;
}

}  // namespace satlayout::layout_family
