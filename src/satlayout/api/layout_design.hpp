#pragma once
// Bus configuration design (docs/bus-design.md): launcher + equipment list ->
// bus box, tanks, floors, floor assignment (MILP or PSO), detail layout of
// all floors, the launch and nominal conditions. What `satlayout layout
// design` computes and writes (floor*.svg, bus.svg, summary.md, timing.json,
// result.json).
//
//   api::BusDesignRequest req;
//   req.spec = bus::read_bus_spec_file("examples/layout/geo-comsat.yaml");
//   req.runs = 2;
//   const auto r = api::run_bus_design(req, hooks);     // hooks.stop: keeps the finished runs
//   if (r.configured() && !r.design.empty()) { OutputSet out("out/comsat", "result.json");
//     api::write_bus_design_files(r, out); out.commit(); }
//   r.design.conditions.launch.mass;                     // [kg]

#include "satlayout/api/run_hooks.hpp"
#include "satlayout/bus/bus_spec.hpp"
#include "satlayout/io/output_set.hpp"
#include "satlayout/optimize/bus_design.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace satlayout::api {

struct BusDesignRequest {
  bus::BusSpec spec;
  std::string spec_file;  //!< names the progress stage; may be empty
  std::optional<std::uint64_t> seed;  //!< overrides detail_layout.optimizer.seed; run k uses seed + k
  std::optional<int> runs;            //!< overrides detail_layout.optimizer.runs, [1, 10000]
  int resolved_runs() const;          //!< runs per attempt: the override, else the file's (1 when it has none)
  void validate() const;
};

struct BusDesignResult {
  bus::BusSpec spec;
  // Why no configuration exists (no admissible floor assignment, tanks that
  // do not fit): then `design` is empty. Empty when one was designed.
  std::string infeasible;
  bus::BusDesign design;  //!< design.interrupted: the stop hook ended it; design.empty(): no run finished

  bool configured() const { return infeasible.empty(); }
  bool feasible() const { return configured() && design.feasible; }
  bool interrupted() const { return design.interrupted; }
};

BusDesignResult run_bus_design(const BusDesignRequest& request, const RunHooks& hooks = {});

// floor*.svg, bus.svg, summary.md, timing.json, result.json (marked
// "interrupted" with "runs_requested" when the stop hook ended the design):
// (name, contents); the design must be configured and not empty.
std::vector<std::pair<std::string, std::string>> bus_design_files(const BusDesignResult& result);
void write_bus_design_files(const BusDesignResult& result, OutputSet& out);

}  // namespace satlayout::api
