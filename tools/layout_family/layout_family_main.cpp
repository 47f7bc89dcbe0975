// The layout benchmark family (tools/layout_family/family/layout_family.hpp, README.md) as a program.
//
//   layout_family generate DIR [grid]   writes DIR/<name>.yaml (input of
//                                       `satlayout layout optimize`) and
//                                       DIR/<name>.known.txt (the packing)
//   layout_family run [grid] [--runs R (0: auto)] [--budget-scale K] [--csv FILE]
//                     [--optimizer-seed S] (the files' seed: 1 otherwise)
//                     [--stall-window W] [--stall-tolerance T] [--reference CSV]...
//                     [--dense-move-share S] [--repair-iterations K]
//                     [--local-solver auto|nlopt|lbfgspp]
//                     [--screen-moves K] [--local-evaluations K] (0: auto)
//                     [--refine-evaluations K] [--refine-work W] (0: no refine stage)
//                     [--refine-cooling C]
//                     [--swap-tries K] [--swap-similar-area S] (0: no swap descent)
//                     [--reject-early F] (0: off)
//                                       solves each instance with the
//                                       library (run_layouts, default
//                                       settings but `iterations`,
//                                       `patience`, `stall_window`, `refine_work`
//                                       and `swap_tries` times K)
//                                       and prints the
//                                       table per (shape, N, fill)
//   layout_family gap RUN.csv [--reference CSV]...
//                                       prints the table of a run's --csv
//                                       file again, against other references
//   layout_family gap RUN.csv --paired BASE.csv
//                                       compares a run with a base instance
//                                       by instance (family_table.hpp); RUN
//                                       and BASE may be comma-separated
//                                       lists (one file a seed), pooled
// grid: --shapes circ,rect --n 10,20,40 --fill 0.5,0.7 --seeds 5 [--first-seed 1] (seeds 1..5)
//
// Per instance: feasible (exact verifier), objective, the known packing's
// objective, wall and processor time (the whole process, so every thread).
// "rel" = objective / best known - 1, best known = the lower of the known
// packing's and the run's (and the best of every --reference CSV for that
// instance), both raised to the instance's inertia resolution (2 m L tol,
// the `resolution` column: a products objective's zero optimum is reached
// at round-off, 1e-15 or 1e-12 kg*m^2 alike); "within 1 %" counts the
// solved instances with rel <= 1 %.
#include "family/family_table.hpp"
#include "family/layout_family.hpp"

#include "satlayout/layout/layout_quantities.hpp"
#include "satlayout/layout/layout_verifier.hpp"
#include "satlayout/optimize/layout_algorithm_settings.hpp"
#include "satlayout/optimize/layout_runs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace satlayout;
using namespace satlayout::layout_family;

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

struct Grid {
  std::vector<FamilyShape> shapes{FamilyShape::circ, FamilyShape::rect};
  std::vector<int> n{10, 20, 40};
  std::vector<double> fill{0.5, 0.7, 0.75};
  int seeds = 5;
  int first_seed = 1;  // seeds first_seed .. first_seed + seeds - 1
};

std::string most_violated(const layout::VerificationReport& r) {
  const layout::ConstraintCheck* worst = nullptr;
  for (const auto& c : r.constraints)
    if (!c.satisfied && (!worst || c.margin() < worst->margin())) worst = &c;
  return worst ? fmt::format("{} ({:.3g} {})", worst->name, worst->margin(), worst->unit) : "";
}

int usage() {
  fmt::print(stderr,
             "usage: layout_family generate DIR [--shapes circ,rect] [--n 10,20] [--fill 0.5,0.7] [--seeds K] [--first-seed S]\n"
             "       layout_family run [grid] [--runs R (0: auto)] [--budget-scale K] [--csv FILE] [--reference FILE]...\n"
             "                         [--optimizer-seed S]\n"
             "                         [--stall-window W] [--stall-tolerance T] [--dense-move-share S]\n"
             "                         [--repair-iterations K] [--local-solver auto|nlopt|lbfgspp]\n"
             "                         [--screen-moves K] [--local-evaluations K]  (0: auto)\n"
             "                         [--refine-evaluations K] [--refine-work W]  (0: no refine stage)\n"
             "                         [--refine-cooling C]\n"
             "                         [--swap-tries K] [--swap-similar-area S]  (0: no swap descent)\n"
             "                         [--reject-early F]  (0: off)\n"
             "       layout_family gap RUN.csv [--reference FILE]... | --paired BASE.csv\n");
  return 2;
}

}  // namespace

namespace {

// The command line: the mode, the grid, and the settings a run may override
// (-1 or empty: the default; see usage()).
struct Options {
  std::string mode;
  Grid grid;
  std::string dir, csv;                  // generate: the folder; gap: the run's CSV (list)
  std::vector<std::string> references;  // --reference, repeatable
  std::string paired;                    // gap --paired BASE.csv
  int runs = 0;                  // 0: the problem's auto runs
  long long optimizer_seed = 0;  // 0: the instance's own (1)
  double budget_scale = 1;
  int stall_window = -1;         // -1: the default
  double stall_tolerance = -1;
  double dense_move_share = -1;  // -1: the default
  int repair_iterations = -1;
  int screen_moves = -1;         // -1: the default (auto)
  int local_evaluations = -1;
  int refine_evaluations = -1;   // -1: the default
  double refine_work = -1;
  double refine_cooling = -1;    // -1: the default
  int swap_tries = -1;           // -1: the default
  double swap_similar_area = -1;
  double reject_early = -2;      // -2: the default (-1 is auto)
  std::string local_solver;      // empty: the default
};

// One `--key value` pair into the options; false for a key it does not know.
bool set_grid_option(Grid& grid, const std::string& key, const std::string& value) {
  if (key == "--shapes") {
    grid.shapes.clear();
    for (const auto& s : split(value)) grid.shapes.push_back(s == "rect" ? FamilyShape::rect : FamilyShape::circ);
  } else if (key == "--n") {
    grid.n.clear();
    for (const auto& s : split(value)) grid.n.push_back(std::stoi(s));
  } else if (key == "--fill") {
    grid.fill.clear();
    for (const auto& s : split(value)) grid.fill.push_back(std::stod(s));
  } else if (key == "--seeds") {
    grid.seeds = std::stoi(value);
  } else if (key == "--first-seed") {
    grid.first_seed = std::stoi(value);
  } else {
    return false;
  }
  return true;
}

bool set_option(Options& o, const std::string& key, const std::string& value) {
  if (set_grid_option(o.grid, key, value)) return true;
  if (key == "--runs") o.runs = std::stoi(value);
  else if (key == "--optimizer-seed" && std::stoll(value) > 0) o.optimizer_seed = std::stoll(value);
  else if (key == "--budget-scale") o.budget_scale = std::stod(value);
  else if (key == "--stall-window") o.stall_window = std::stoi(value);
  else if (key == "--stall-tolerance") o.stall_tolerance = std::stod(value);
  else if (key == "--dense-move-share") o.dense_move_share = std::stod(value);
  else if (key == "--repair-iterations") o.repair_iterations = std::stoi(value);
  else if (key == "--refine-evaluations") o.refine_evaluations = std::stoi(value);
  else if (key == "--refine-cooling" && std::stod(value) > 0) o.refine_cooling = std::stod(value);
  else if (key == "--paired") o.paired = value;
  else if (key == "--refine-work") o.refine_work = std::stod(value);
  else if (key == "--swap-tries") o.swap_tries = std::stoi(value);
  else if (key == "--swap-similar-area") o.swap_similar_area = std::stod(value);
  else if (key == "--reject-early") o.reject_early = std::stod(value);
  else if (key == "--screen-moves") o.screen_moves = std::stoi(value);
  else if (key == "--local-evaluations") o.local_evaluations = std::stoi(value);
  else if (key == "--local-solver" && (value == "auto" || value == "nlopt" || value == "lbfgspp")) o.local_solver = value;
  else if (key == "--csv") o.csv = value;
  else if (key == "--reference") o.references.push_back(value);
  else return false;
  return true;
}

// False for a command line usage() refuses.
bool parse(int argc, char** argv, Options& o) {
  if (argc < 2) return false;
  o.mode = argv[1];
  // An option where the directory goes (`generate --help`) is no directory.
  if ((o.mode == "generate" || o.mode == "gap") && (argc < 3 || argv[2][0] == '-')) return false;
  int i = 2;
  if (o.mode == "generate" || o.mode == "gap") {
    o.dir = argv[i++];  // gap: the run's CSV
  } else if (o.mode != "run") {
    return false;
  }
  for (; i < argc; ++i) {
    const std::string key = argv[i];
    if (i + 1 >= argc) return false;
    const std::string value = argv[++i];
    if (o.mode == "gap" && key != "--reference" && key != "--paired") return false;
    if (!set_option(o, key, value)) return false;
  }
  return !(o.mode == "gap" && !o.paired.empty() && !o.references.empty());
}

// `gap`: the table of RUN (a comma-separated list of files, pooled) against
// the references, or paired with BASE (lists paired by position).
void print_gap(const Options& o, const std::map<std::string, double>& best_known) {
  auto read_all = [](const std::string& list) {
    std::vector<std::vector<FamilyOutcome>> files;
    for (const auto& path : split(list)) files.push_back(read_family_csv(path));
    return files;
  };
  const auto run_files = read_all(o.dir);
  if (o.paired.empty()) {
    std::vector<FamilyOutcome> pooled;
    for (const auto& f : run_files) pooled.insert(pooled.end(), f.begin(), f.end());
    fmt::print("{}", family_table(pooled, best_known));
  } else {
    fmt::print("{}", paired_table(run_files, read_all(o.paired)));
  }
}

// The settings the runs of `problem` would use (auto resolved), with the
// budget scale and the overrides applied.
layout::LayoutAlgorithmSettings tuned_settings(const layout::LayoutProblem& problem, const Options& o) {
  const double budget_scale = o.budget_scale;
  layout::OptimizerSettings given;
  if (o.runs > 0) given.runs = o.runs;  // 0: auto
  if (o.optimizer_seed > 0) given.seed = static_cast<std::uint64_t>(o.optimizer_seed);
  given.iterations = static_cast<int>(std::lround(given.iterations * budget_scale));
  layout::LayoutAlgorithmSettings s = layout::resolve(given, problem);
  s.patience = static_cast<int>(std::lround(s.patience * budget_scale));
  s.stall_window = static_cast<int>(std::lround(s.stall_window * budget_scale));
  if (o.stall_window >= 0) s.stall_window = o.stall_window;
  if (o.stall_tolerance >= 0) s.stall_tolerance = o.stall_tolerance;
  if (o.dense_move_share >= 0) s.dense_move_share = o.dense_move_share;
  if (o.repair_iterations >= 0) s.repair_iterations = o.repair_iterations;
  if (o.screen_moves > 0) s.screen_moves = o.screen_moves;  // 0: auto, as resolved
  if (o.local_evaluations > 0) s.local_evaluations = o.local_evaluations;
  if (o.refine_evaluations >= 0) s.refine_evaluations = o.refine_evaluations;
  if (o.refine_work > 0) s.refine_work = o.refine_work;
  s.refine_work *= budget_scale;  // budgets like the others
  if (o.refine_cooling > 0) s.refine_cooling = o.refine_cooling;
  if (o.swap_tries >= 0) s.swap_tries = o.swap_tries;
  s.swap_tries = static_cast<int>(std::lround(s.swap_tries * budget_scale));
  if (o.swap_similar_area >= 0) s.swap_similar_area = o.swap_similar_area;
  if (o.reject_early >= 0) s.reject_early = o.reject_early;
  if (const auto solver = find_enum<layout::LocalSolver>(o.local_solver)) s.local_solver = *solver;  // auto: as resolved
  return s;
}

// One instance solved as `satlayout layout optimize` does by default: every
// hardware thread (a run settles its annealing candidates in parallel).
FamilyOutcome solve(const FamilyInstance& inst, const Options& opts) {
  FamilyOutcome o;
  o.name = inst.name;
  o.shape = inst.shape;
  o.n = inst.n;
  o.known_objective = layout::verify_layout(inst.spec, inst.known).objective;
  o.resolution = layout::moment_resolution_base(inst.spec);
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  layout::LayoutRunOptions options;
  options.threads = 0;
  const auto problem = std::make_shared<const layout::LayoutProblem>(inst.spec);
  const layout::LayoutRunSet set = layout::run_layouts(problem, tuned_settings(*problem, opts), options);
  o.cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  o.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto& best = set.best();
  o.feasible = best.report.feasible;
  o.objective = best.report.objective;
  o.most_violated = most_violated(best.report);
  o.stop = std::string(enum_name(best.stop_reason));
  return o;
}

void write_instance(const std::string& dir, const FamilyInstance& inst) {
  std::filesystem::create_directories(dir);
  std::ofstream(std::filesystem::path(dir) / (inst.name + ".yaml")) << layout_spec_yaml(inst.spec);
  std::ofstream(std::filesystem::path(dir) / (inst.name + ".known.txt")) << known_pose_text(inst);
}

// `generate` and `run` over the grid; an instance the generator refuses is
// named on stderr and skipped.
int over_the_grid(const Options& o, const std::map<std::string, double>& best_known) {
  std::ofstream csv_out;
  if (!o.csv.empty()) {
    csv_out.open(o.csv);
    csv_out << family_csv_header();
  }
  std::vector<FamilyOutcome> outcomes;
  for (const auto shape : o.grid.shapes)
    for (const int n : o.grid.n)
      for (const double fill : o.grid.fill)
        for (int seed = o.grid.first_seed; seed < o.grid.first_seed + o.grid.seeds; ++seed) {
          FamilyInstance inst;
          try {
            inst = make_family_instance(shape, n, fill, static_cast<std::uint64_t>(seed));
          } catch (const std::exception& e) {
            fmt::print(stderr, "{}\n", e.what());
            continue;
          }
          if (o.mode == "generate") {
            write_instance(o.dir, inst);
            continue;
          }
          FamilyOutcome out;
          try {
            out = solve(inst, o);
          } catch (const std::exception& e) {
            fmt::print(stderr, "{}: {}\n", inst.name, e.what());
            return 1;
          }
          out.fill = fill;
          fmt::print(stderr, "{:28s} {:10s} f {:.6g} (known {:.6g}) {:.2f} s wall {:.2f} s cpu {}\n", out.name,
                     out.feasible ? "feasible" : "INFEASIBLE", out.objective, out.known_objective, out.wall, out.cpu,
                     out.most_violated);
          if (csv_out) csv_out << family_csv_row(out) << std::flush;
          outcomes.push_back(out);
        }
  if (o.mode == "run") fmt::print("{}", family_table(outcomes, best_known));
  return 0;
}

}  // namespace

int family_main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) return usage();
  // Best objective per instance from earlier (e.g. 10x budget) CSVs.
  std::map<std::string, double> best_known;
  try {
    std::vector<std::vector<FamilyOutcome>> rows;
    for (const auto& reference : o.references) rows.push_back(read_family_csv(reference));
    best_known = best_feasible(rows);
    if (o.mode == "gap") {
      print_gap(o, best_known);
      return 0;
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "layout_family: {}\n", e.what());
    return 2;
  }
  return over_the_grid(o, best_known);
}

int main(int argc, char** argv) {
  try {
    return family_main(argc, argv);
  } catch (const std::logic_error& e) {  // std::stoi and std::stod on an option's value
    fmt::print(stderr, "layout_family: an option's value does not read as a number ({})\n", e.what());
    return usage();
  }
}
