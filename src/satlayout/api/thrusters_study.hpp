#pragma once
// Study T's comparison (docs/thruster-design.md): thruster counts x
// algorithms x runs of the same design under equal budgets. What
// `satlayout thrusters study` computes and writes (study.json, study.md,
// fig3-time.svg, fig4-fitness.svg, timing.json).
//
//   api::ThrusterStudyRequest req;
//   req.spec = thruster_design::read_design_spec_file("examples/thrusters/study-t.yaml");
//   req.counts = {4, 6};
//   req.runs = 3;
//   const auto r = api::run_thruster_study(req, hooks);  // hooks.stop: keeps the finished runs
//   r.cells[0].best;                                     // best objective of count 4, de

#include "satlayout/api/run_hooks.hpp"
#include "satlayout/io/output_set.hpp"
#include "satlayout/optimize/thruster_study.hpp"
#include "satlayout/thruster_design/design_spec.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace satlayout::api {

struct ThrusterStudyRequest {
  thruster_design::DesignSpec spec;
  std::vector<int> counts{4, 6, 8, 12};               //!< thruster counts, each 1..kMaxThrusters
  std::vector<std::string> algorithms{"de", "ga"};    //!< each fits the objective
  int runs = 10;                                      //!< per count and algorithm; run k uses seed + k
  std::optional<int> threads;                         //!< runs in parallel; empty: the spec's
  std::optional<int> population, generations;         //!< empty: the spec's
  std::optional<std::uint64_t> seed;                  //!< first seed; empty: the spec's

  thruster_design::DesignSpec resolved_spec() const;  //!< spec with the overrides
  void validate() const;
};

struct ThrusterStudyResult {
  thruster_design::DesignSpec spec;  //!< as run
  std::vector<int> counts;
  std::vector<std::string> algorithms;
  int runs = 0;
  int threads = 1;
  std::vector<optimize::StudyCell> cells;  //!< finished runs only; a cell without any is left out
  std::size_t runs_completed = 0, runs_requested = 0;
  double wall_seconds = 0;  //!< [s] timing.json only

  bool interrupted() const { return runs_completed < runs_requested; }
  bool empty() const { return cells.empty(); }
};

ThrusterStudyResult run_thruster_study(const ThrusterStudyRequest& request, const RunHooks& hooks = {});

// study.md: the table the command prints (with the interruption note).
std::string thruster_study_markdown(const ThrusterStudyResult& result);
// study.md, fig4-fitness.svg, fig3-time.svg, timing.json, study.json: (name, contents).
std::vector<std::pair<std::string, std::string>> thruster_study_files(const ThrusterStudyResult& result);
void write_thruster_study_files(const ThrusterStudyResult& result, OutputSet& out);

}  // namespace satlayout::api
