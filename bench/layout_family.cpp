// The layout benchmark family (bench/family/layout_family.hpp) as a program.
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
#include "satlayout/optimize/layout_runs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace satlayout;
using namespace satlayout::bench;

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

int family_main(int argc, char** argv) {
  if (argc < 2) return usage();
  const std::string mode = argv[1];
  // An option where the directory goes (`generate --help`) is no directory.
  if ((mode == "generate" || mode == "gap") && (argc < 3 || argv[2][0] == '-')) return usage();
  Grid grid;
  std::string dir, csv;
  std::vector<std::string> references;  // --reference, repeatable
  std::string paired;                    // gap --paired BASE.csv
  int runs = 0;  // 0: the problem's auto runs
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
  int i = 2;
  if (mode == "generate" || mode == "gap") {
    dir = argv[i++];  // gap: the run's CSV
  } else if (mode != "run") {
    return usage();
  }
  for (; i < argc; ++i) {
    const std::string key = argv[i];
    if (i + 1 >= argc) return usage();
    const std::string value = argv[++i];
    if (mode == "gap" && key != "--reference" && key != "--paired") return usage();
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
    } else if (key == "--runs") {
      runs = std::stoi(value);
    } else if (key == "--optimizer-seed" && std::stoll(value) > 0) {
      optimizer_seed = std::stoll(value);
    } else if (key == "--budget-scale") {
      budget_scale = std::stod(value);
    } else if (key == "--stall-window") {
      stall_window = std::stoi(value);
    } else if (key == "--stall-tolerance") {
      stall_tolerance = std::stod(value);
    } else if (key == "--dense-move-share") {
      dense_move_share = std::stod(value);
    } else if (key == "--repair-iterations") {
      repair_iterations = std::stoi(value);
    } else if (key == "--refine-evaluations") {
      refine_evaluations = std::stoi(value);
    } else if (key == "--refine-cooling" && std::stod(value) > 0) {
      refine_cooling = std::stod(value);
    } else if (key == "--paired") {
      paired = value;
    } else if (key == "--refine-work") {
      refine_work = std::stod(value);
    } else if (key == "--swap-tries") {
      swap_tries = std::stoi(value);
    } else if (key == "--swap-similar-area") {
      swap_similar_area = std::stod(value);
    } else if (key == "--reject-early") {
      reject_early = std::stod(value);
    } else if (key == "--screen-moves") {
      screen_moves = std::stoi(value);
    } else if (key == "--local-evaluations") {
      local_evaluations = std::stoi(value);
    } else if (key == "--local-solver" && (value == "auto" || value == "nlopt" || value == "lbfgspp")) {
      local_solver = value;
    } else if (key == "--csv") {
      csv = value;
    } else if (key == "--reference") {
      references.push_back(value);
    } else {
      return usage();
    }
  }

  // Best objective per instance from earlier (e.g. 10x budget) CSVs.
  std::map<std::string, double> best_known;
  try {
    std::vector<std::vector<FamilyOutcome>> rows;
    for (const auto& reference : references) rows.push_back(read_family_csv(reference));
    best_known = best_feasible(rows);
    if (mode == "gap") {
      if (!paired.empty() && !references.empty()) return usage();
      // RUN (and BASE) may be comma-separated lists of files: pooled (paired by position).
      auto read_all = [](const std::string& list) {
        std::vector<std::vector<FamilyOutcome>> files;
        for (const auto& path : split(list)) files.push_back(read_family_csv(path));
        return files;
      };
      const auto run_files = read_all(dir);
      if (paired.empty()) {
        std::vector<FamilyOutcome> pooled;
        for (const auto& f : run_files) pooled.insert(pooled.end(), f.begin(), f.end());
        fmt::print("{}", family_table(pooled, best_known));
      } else {
        fmt::print("{}", paired_table(run_files, read_all(paired)));
      }
      return 0;
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "layout_family: {}\n", e.what());
    return 2;
  }

  std::ofstream csv_out;
  if (!csv.empty()) {
    csv_out.open(csv);
    csv_out << family_csv_header();
  }
  std::vector<FamilyOutcome> outcomes;
  for (const auto shape : grid.shapes)
    for (const int n : grid.n)
      for (const double fill : grid.fill)
        for (int seed = grid.first_seed; seed < grid.first_seed + grid.seeds; ++seed) {
          FamilyInstance inst;
          try {
            inst = make_family_instance(shape, n, fill, static_cast<std::uint64_t>(seed));
          } catch (const std::exception& e) {
            fmt::print(stderr, "{}\n", e.what());
            continue;
          }
          if (mode == "generate") {
            std::filesystem::create_directories(dir);
            std::ofstream(std::filesystem::path(dir) / (inst.name + ".yaml")) << layout_spec_yaml(inst.spec);
            std::ofstream(std::filesystem::path(dir) / (inst.name + ".known.txt")) << known_pose_text(inst);
            continue;
          }
          const layout::LayoutSpec& spec = inst.spec;
          layout::OptimizerSettings given;
          if (runs > 0) given.runs = runs;
          if (optimizer_seed > 0) given.seed = static_cast<std::uint64_t>(optimizer_seed);
          given.iterations = static_cast<int>(std::lround(given.iterations * budget_scale));
          // The budget scales the settings the runs would use (auto resolved).
          const auto problem = std::make_shared<const layout::LayoutProblem>(spec);
          layout::LayoutAlgorithmSettings s = layout::resolve(given, *problem);
          s.patience = static_cast<int>(std::lround(s.patience * budget_scale));
          s.stall_window = static_cast<int>(std::lround(s.stall_window * budget_scale));
          if (stall_window >= 0) s.stall_window = stall_window;
          if (stall_tolerance >= 0) s.stall_tolerance = stall_tolerance;
          if (dense_move_share >= 0) s.dense_move_share = dense_move_share;
          if (repair_iterations >= 0) s.repair_iterations = repair_iterations;
          if (screen_moves > 0) s.screen_moves = screen_moves;  // 0: auto, as resolved
          if (local_evaluations > 0) s.local_evaluations = local_evaluations;
          if (refine_evaluations >= 0) s.refine_evaluations = refine_evaluations;
          if (refine_work > 0) s.refine_work = refine_work;
          s.refine_work *= budget_scale;  // budgets like the others
          if (refine_cooling > 0) s.refine_cooling = refine_cooling;
          if (swap_tries >= 0) s.swap_tries = swap_tries;
          s.swap_tries = static_cast<int>(std::lround(s.swap_tries * budget_scale));
          if (swap_similar_area >= 0) s.swap_similar_area = swap_similar_area;
          if (reject_early >= 0) s.reject_early = reject_early;
          if (const auto solver = find_enum<layout::LocalSolver>(local_solver)) s.local_solver = *solver;  // auto: as resolved
          FamilyOutcome o;
          o.name = inst.name;
          o.shape = shape;
          o.n = n;
          o.fill = fill;
          o.known_objective = layout::verify_layout(inst.spec, inst.known).objective;
          o.resolution = layout::moment_resolution_base(inst.spec);
          const auto t0 = std::chrono::steady_clock::now();
          const std::clock_t c0 = std::clock();
          layout::LayoutRunSet set;
          try {
            // As `satlayout layout optimize` does by default: every hardware
            // thread (a run settles its annealing candidates in parallel).
            layout::LayoutRunOptions options;
            options.threads = 0;
            set = layout::run_layouts(problem, s, options);
          } catch (const std::exception& e) {
            fmt::print(stderr, "{}: {}\n", inst.name, e.what());
            return 1;
          }
          o.cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
          o.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          const auto& best = set.best();
          o.feasible = best.report.feasible;
          o.objective = best.report.objective;
          o.most_violated = most_violated(best.report);
          o.stop = std::string(enum_name(best.stop_reason));
          fmt::print(stderr, "{:28s} {:10s} f {:.6g} (known {:.6g}) {:.2f} s wall {:.2f} s cpu {}\n", o.name,
                     o.feasible ? "feasible" : "INFEASIBLE", o.objective, o.known_objective, o.wall, o.cpu,
                     o.most_violated);
          if (csv_out) csv_out << family_csv_row(o) << std::flush;
          outcomes.push_back(o);
        }
  if (mode == "generate") return 0;

  fmt::print("{}", family_table(outcomes, best_known));
  return 0;
}

int main(int argc, char** argv) {
  try {
    return family_main(argc, argv);
  } catch (const std::logic_error& e) {  // std::stoi and std::stod on an option's value
    fmt::print(stderr, "layout_family: an option's value does not read as a number ({})\n", e.what());
    return usage();
  }
}
