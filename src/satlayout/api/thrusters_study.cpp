#include "satlayout/api/thrusters_study.hpp"

#include "satlayout/api/thrusters_optimize.hpp"
#include "satlayout/core/validation.hpp"
#include "satlayout/io/json_output.hpp"
#include "satlayout/report/thruster_design_report.hpp"
#include "satlayout/report/thruster_design_svg.hpp"
#include "satlayout/thrusters/thruster_config.hpp"

#include <fmt/format.h>

#include <chrono>
#include <stdexcept>

namespace satlayout::api {
namespace {

namespace td = thruster_design;

optimize::StudyOptions study_options(const ThrusterStudyResult& r) {
  optimize::StudyOptions so;
  so.counts = r.counts;
  so.algorithms = r.algorithms;
  so.runs = r.runs;
  so.threads = r.threads;
  return so;
}

}  // namespace

td::DesignSpec ThrusterStudyRequest::resolved_spec() const {
  td::DesignSpec s = spec;
  if (population) s.optimizer.population = *population;
  if (generations) s.optimizer.generations = *generations;
  if (seed) s.optimizer.seed = *seed;
  return s;
}

void ThrusterStudyRequest::validate() const {
  const td::DesignSpec s = resolved_spec();
  Violations v;
  v.absorb([&] { td::validate(s); });
  const bool spec_ok = v.empty();  // the counts are tried on a valid spec only
  v.require_at_least("counts", static_cast<long long>(counts.size()), 1);
  for (std::size_t k = 0; k < counts.size(); ++k) {
    const std::string field = fmt::format("counts[{}]", k);
    if (counts[k] < 1 || counts[k] > thrusters::kMaxThrusters) {
      v.add(field, std::to_string(counts[k]), fmt::format("a thruster count in 1..{}", thrusters::kMaxThrusters));
    } else if (spec_ok) {
      try {
        (void)optimize::spec_for_count(s, counts[k]);
      } catch (const std::invalid_argument& e) {
        v.add(field, std::to_string(counts[k]), e.what());
      }
    }
  }
  v.require_at_least("algorithms", static_cast<long long>(algorithms.size()), 1);
  for (std::size_t k = 0; k < algorithms.size(); ++k)
    v.absorb([&] { require_thruster_algorithm(s, algorithms[k], fmt::format("algorithms[{}]", k)); });
  v.require_at_least("runs", runs, 1);
  if (threads) v.require_at_least("threads", *threads, 1);
  v.throw_if_any();
}

ThrusterStudyResult run_thruster_study(const ThrusterStudyRequest& request, const RunHooks& hooks) {
  request.validate();
  ThrusterStudyResult r;
  r.spec = request.resolved_spec();
  r.counts = request.counts;
  r.algorithms = request.algorithms;
  r.runs = request.runs;
  r.threads = request.threads.value_or(r.spec.optimizer.threads);
  optimize::StudyOptions so = study_options(r);
  so.on_run = [&](std::size_t done, std::size_t total) {
    hooks.report("thrusters study", done, 0, fmt::format("{}/{} runs", done, total));
  };
  so.stop = [&] { return hooks.stop_requested(); };  // the runs under way stop, the finished ones stay
  const auto wall0 = std::chrono::steady_clock::now();
  r.cells = optimize::run_thruster_study(r.spec, so);
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  hooks.finish("thrusters study");
  for (const auto& c : r.cells) r.runs_completed += c.runs.size();
  r.runs_requested = r.counts.size() * r.algorithms.size() * static_cast<std::size_t>(r.runs);
  return r;
}

std::string thruster_study_markdown(const ThrusterStudyResult& r) {
  std::string md = study_markdown(r.spec, study_options(r), r.cells);
  if (r.interrupted())
    md += fmt::format("\n**Interrupted**: {} of {} runs finished; the table holds the finished runs only.\n",
                      r.runs_completed, r.runs_requested);
  return md;
}

std::vector<std::pair<std::string, std::string>> thruster_study_files(const ThrusterStudyResult& r) {
  auto study = study_json(r.spec, study_options(r), r.cells);
  study["interrupted"] = r.interrupted();
  study["runs_completed"] = r.runs_completed;
  study["runs_requested"] = r.runs_requested;
  nlohmann::json timing{{"wall_seconds", r.wall_seconds}, {"threads", r.threads}, {"cells", nlohmann::json::array()}};
  for (const auto& c : r.cells)
    timing["cells"].push_back({{"count", c.count},
                               {"algorithm", c.algorithm},
                               {"cpu_seconds_median", c.cpu_seconds_median},
                               {"cpu_seconds_total", c.cpu_seconds_total}});
  return {{"study.md", thruster_study_markdown(r)},
          {"fig4-fitness.svg", study_fitness_svg(r.cells)},
          // Fig. 3 plots CPU time: like timing.json it differs from run to run.
          {"fig3-time.svg", study_time_svg(r.cells)},
          {"timing.json", dump_checked_json(timing, "the timing")},
          {"study.json", dump_checked_json(study, "the study")}};
}

void write_thruster_study_files(const ThrusterStudyResult& result, OutputSet& out) {
  for (const auto& [name, text] : thruster_study_files(result)) out.add(name, text);
}

}  // namespace satlayout::api
