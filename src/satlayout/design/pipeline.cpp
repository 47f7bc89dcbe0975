#include "satlayout/design/pipeline.hpp"

#include "satlayout/api/layout_design.hpp"
#include "satlayout/api/thrusters_analyze.hpp"
#include "satlayout/api/thrusters_optimize.hpp"
#include "satlayout/api/thrusters_simulate.hpp"
#include "satlayout/attitude/maneuver_reader.hpp"
#include "satlayout/bus/bus_spec_reader.hpp"
#include "satlayout/core/error.hpp"
#include "satlayout/design/com_path.hpp"
#include "satlayout/design/design_report.hpp"
#include "satlayout/design/stage_cache.hpp"
#include "satlayout/design/stage_inputs.hpp"
#include "satlayout/io/json_output.hpp"
#include "satlayout/io/output_folder.hpp"
#include "satlayout/io/output_set.hpp"
#include "satlayout/io/spec_node.hpp"
#include "satlayout/thruster_design/design_reader.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>

namespace satlayout::design {
namespace {

namespace fs = std::filesystem;
namespace td = thruster_design;
using nlohmann::json;
using Files = std::vector<std::pair<std::string, std::string>>;

constexpr const char* kInput = "input.yaml";
constexpr const char* kStageRecord = "stage.json";
const std::vector<std::string> kStages = {"bus", "thrusters", "analyze", "simulate"};

// Thrown at a safe point inside a stage when the stop hook asks to stop:
// the stage is not recorded (its outputs are not complete).
struct StageInterrupted {};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Runs one stage: error messages name the stage and its input file.
template <class F>
auto in_stage(const std::string& stage, const fs::path& input, F&& f) {
  try {
    return f();
  } catch (const StageError&) {
    throw;
  } catch (const StageInterrupted&) {
    throw;
  } catch (const std::exception& e) {
    throw StageError(stage, input.string(), e.what());
  }
}

// The files a stage adds to its folder's output set, with their names for stage.json.
struct StageFiles {
  OutputSet& set;
  std::vector<std::string> names;
  void add(const Files& files) {
    for (const auto& [name, text] : files) {
      set.add(name, text);
      names.push_back(name);
    }
  }
};

template <class T>
json optional_json(const std::optional<T>& v) {
  return v ? json(*v) : json();
}

class Pipeline {
 public:
  Pipeline(const Mission& m, const DesignOptions& o, const api::RunHooks& hooks)
      : mission_(m), options_(o), hooks_(hooks), out_(o.out_dir), seed_(o.seed.value_or(m.seed)) {}

  DesignOutcome run() {
    // One run per folder (a second one fails at once), held to the end; the
    // stage folders are reached from it without following links (io/output_folder).
    const OutputFolder folder(out_);
    for (const char* stage : {"bus", "thrusters", "analyze", "simulate"})
      folder.remove_leftovers(std::string("stages/") + stage);  // of a killed run, also where this one reuses the stage
    (void)folder.open_folder("stages", true);
    try {
      for (const auto& stage : {&Pipeline::bus_stage, &Pipeline::thruster_stage, &Pipeline::analyze_stage,
                                &Pipeline::simulate_stage}) {
        if (hooks_.stop_requested()) throw StageInterrupted{};
        (this->*stage)();
      }
    } catch (const StageInterrupted&) {
      outcome_.interrupted = true;
      // The stages not finished by this run: their folders (another run's
      // outputs, keyed on inputs this run has changed) would sit beside this
      // run's design.json, a mixed set; remove them (only files the tool wrote).
      for (const auto& stage : kStages)
        if (std::none_of(outcome_.stages.begin(), outcome_.stages.end(),
                         [&](const StageRun& s) { return s.name == stage; }))
          OutputSet::discard(stage_dir(stage), kStageRecord);
    }
    return finish();
  }

 private:
  const Mission& mission_;
  DesignOptions options_;
  const api::RunHooks& hooks_;
  fs::path out_;
  std::uint64_t seed_;
  DesignOutcome outcome_;
  std::optional<BusStageData> bus_;
  std::optional<ThrusterStageData> thrusters_;
  std::optional<AnalyzeStageData> analyze_;
  std::optional<SimulateStageData> simulate_;
  std::map<std::string, std::string> keys_;
  json timing_ = json::object();
  json detail_timing_ = json::object();  // only for timing.json: never in a reproducible file
  bool report_invalidated_ = false;

  fs::path stage_dir(const std::string& stage) const { return out_ / "stages" / stage; }
  std::string rel(const fs::path& p) const { return fs::relative(p, out_).generic_string(); }
  std::string rel_dir(const std::string& stage) const { return "stages/" + stage; }
  static std::string progress_stage(int index, const std::string& stage) {
    return fmt::format("stage {}/4 {}", index, stage);
  }
  // A result cut short by the stop hook is not a stage to keep.
  void keep_unless(bool interrupted) const {
    if (interrupted) throw StageInterrupted{};
  }

  // Before the first stage folder changes: no design.json, so the folder
  // reads as incomplete until this run's set is in place (io/output_set).
  void invalidate_report() {
    if (report_invalidated_) return;
    report_invalidated_ = true;
    const auto ours = OutputSet::manifest(out_);
    if (std::find(ours.begin(), ours.end(), "design.json") != ours.end()) {
      std::error_code ec;
      fs::remove(out_ / "design.json", ec);
    }
  }

  // The stage's inputs written without a stage.json (never a cache entry),
  // in place of the folder's old set, after an error that names them: to
  // read and re-run. The out folder reads as incomplete.
  void keep_inputs_only(const fs::path& dir, const StageInput& input) {
    invalidate_report();
    OutputSet::discard(dir, kStageRecord);
    OutputSet inputs_only(dir, kInput);  // a set too, so the next run removes these
    for (const auto& f : input.files) inputs_only.add(f.name, f.text);
    inputs_only.commit();
  }

  // The typed data of a reusable record with `key`, or nullopt (`note`:
  // why a record with this key was not usable).
  template <class Data>
  std::optional<Data> reusable(const fs::path& dir, const std::string& key, std::string& note) const {
    const auto data = reusable_stage(dir, key, &note);
    if (!data) return std::nullopt;
    try {
      return stage_data_from_json<Data>(*data);
    } catch (const std::exception& e) {
      note = fmt::format("stage.json data rejected ({})", e.what());
      return std::nullopt;
    }
  }

  // Reuse or compute. A computed stage is one output set of its folder
  // (io/output_set): `compute` adds its outputs and returns its data; the
  // inputs are added too, and stage.json, renamed last, records them all.
  template <class Data>
  Data cached(const std::string& stage, int index, const std::string& key, const StageInput& input,
              const std::function<Data(StageFiles&)>& compute) {
    const fs::path dir = stage_dir(stage);
    const auto t0 = std::chrono::steady_clock::now();
    StageRun run{stage, key, false, rel(dir / kInput), input.command, 0, {}};
    keys_[stage] = key;
    std::optional<Data> data = reusable<Data>(dir, key, run.cache_note);
    if (data) {
      run.reused = true;
      hooks_.finish(progress_stage(index, stage), "unchanged, reused");
    } else {
      data = compute_stage(stage, dir, key, input, compute);
    }
    run.wall_seconds = seconds_since(t0);
    timing_[stage] = {{"wall_seconds", run.wall_seconds}, {"reused", run.reused}};
    outcome_.stages.push_back(run);
    return *data;
  }

  template <class Data>
  Data compute_stage(const std::string& stage, const fs::path& dir, const std::string& key, const StageInput& input,
                     const std::function<Data(StageFiles&)>& compute) {
    OutputSet set(dir, kStageRecord);
    StageFiles files{set, {}};
    Data data;
    try {
      data = compute(files);
    } catch (const StageError&) {
      keep_inputs_only(dir, input);
      throw;
    }
    std::vector<std::string> inputs;
    for (const auto& f : input.files) {
      files.add({{f.name, f.text}});
      inputs.push_back(f.name);
    }
    set.add(kStageRecord, stage_record_text(stage, key, files.names, inputs, json(data)));
    invalidate_report();
    set.commit();
    // Read back what was recorded: a reused and a recomputed stage feed the same data.
    std::string note;
    auto back = reusable<Data>(dir, key, note);
    if (!back) throw std::logic_error(fmt::format("stage {}: the record just written is not reusable: {}", stage, note));
    return *back;
  }

  // --- stage 1: bus configuration, layout, mass properties along the CoM path
  void bus_stage() {
    const std::string stage = "bus";
    const StageInput input = bus_stage_input(mission_, seed_, rel_dir(stage));
    const std::string key = stage_key(stage, {input.text_of(kInput), fmt::format("com_points {}", mission_.com_points)},
                                      seed_, options_.tool_version, {});
    const fs::path file = stage_dir(stage) / kInput;
    bus_ = cached<BusStageData>(stage, 1, key, input, [&](StageFiles& files) {
      return in_stage(stage, file, [&] { return compute_bus(input.text_of(kInput), rel(file), files); });
    });
  }

  BusStageData compute_bus(const std::string& text, const std::string& input, StageFiles& files) {
    api::BusDesignRequest req;
    // Named by its path in the out folder: the outputs quote it, and must not depend on where the out folder is.
    req.spec = bus::read_bus_spec_text(text, input);  // keeps the text: result.json carries it
    req.spec_file = input;
    const auto r = api::run_bus_design(req, api::nested_hooks(hooks_, progress_stage(1, "bus")));
    if (!r.configured()) throw std::runtime_error(r.infeasible);
    keep_unless(r.interrupted());
    const auto& d = r.design;
    hooks_.finish(progress_stage(1, "bus"), fmt::format("{}/{} runs feasible", d.statistics.feasible, d.statistics.runs));
    files.add(api::bus_design_files(r));
    detail_timing_["bus"] = {{"primary_seconds", d.primary_seconds}, {"detail_seconds", d.detail_seconds}};
    return bus_data(r, files.names);
  }

  BusStageData bus_data(const api::BusDesignResult& r, const std::vector<std::string>& files) const {
    const auto& d = r.design;
    const auto& c = d.config;
    const auto& k = d.conditions;
    BusStageData b;
    b.size = {c.size.x(), c.size.y(), c.size.z()};
    b.floors = static_cast<int>(c.floors.size());
    b.wet_mass = c.budget.wet;
    b.capacity = c.budget.capacity;
    b.margin = c.budget.margin;
    b.required_margin = c.budget.required_margin;
    b.lateral_hz = k.lateral.frequency_hz;
    b.lateral_min_hz = k.lateral.required_hz;
    b.axial_hz = k.axial.frequency_hz;
    b.axial_min_hz = k.axial.required_hz;
    b.feasible = d.feasible;
    b.feasible_runs = d.statistics.feasible;
    b.runs = d.statistics.runs;
    b.assignment_method = d.assignment.method;
    for (const auto& s : k.stability) b.stability.push_back({s.name, s.value, s.limit});
    for (const auto& f : files)
      if (f.rfind("floor", 0) == 0 && f.size() > 4 && f.substr(f.size() - 4) == ".svg") b.plans.push_back(f);
    std::sort(b.plans.begin(), b.plans.end());
    b.path = com_path(r.spec, d, mission_.com_points);
    return b;
  }

  // --- stage 2: thruster configuration about every CoM of the path
  void thruster_stage() {
    const std::string stage = "thrusters";
    const StageInput input = thruster_stage_input(mission_, *bus_, seed_, rel_dir(stage));
    const std::string key = stage_key(stage, {input.text_of(kInput)}, seed_, options_.tool_version, {keys_["bus"]});
    const fs::path file = stage_dir(stage) / kInput;
    thrusters_ = cached<ThrusterStageData>(stage, 2, key, input, [&](StageFiles& files) {
      return in_stage(stage, file, [&] { return compute_thrusters(input.text_of(kInput), file, files); });
    });
  }

  ThrusterStageData compute_thrusters(const std::string& text, const fs::path& file, StageFiles& files) {
    api::ThrusterOptimizeRequest req;
    req.spec = td::read_design_spec(load_spec_text(text, rel(file)));
    if (req.spec.objective != td::Objective::fuel)
      throw InputError(SourceLocation{file.string(), 0, 0, "design.objective"},
                       std::string(enum_name(req.spec.objective)),
                       "the design pipeline optimises the `fuel` objective about every CoM of the path");
    const auto r = api::run_thruster_optimize(req, api::nested_hooks(hooks_, progress_stage(2, "thrusters")));
    keep_unless(r.interrupted());
    hooks_.finish(progress_stage(2, "thrusters"), fmt::format("best {:.6g}", r.run.best.objectives.front()));
    files.add(api::thruster_optimize_files(r));
    detail_timing_["thrusters"] = {{"wall_seconds", r.run.wall_seconds}, {"cpu_seconds", r.run.cpu_seconds}};
    return thruster_data(r);
  }

  static ThrusterStageData thruster_data(const api::ThrusterOptimizeResult& r) {
    const auto& check = r.recheck;  // judged on what is written, as a reviewer re-reading best.yaml would
    ThrusterStageData t;
    t.thrusters = static_cast<int>(r.best.thrusters.size());
    t.objective = r.run.best.objectives.front();
    t.total_on_time = check.total_on_time;
    t.e_min = check.e_min;
    t.feasible = check.feasible;
    t.evaluations = r.run.evaluations;
    t.generations = r.run.generations;
    t.population = r.run.population;
    t.algorithm = r.run.algorithm;
    for (const auto& m : r.spec.demands) t.max_demand = std::max(t.max_demand, m.norm());
    for (const auto& c : check.constraints)
      t.constraints.push_back({c.name, c.com, c.relation, c.value, c.limit, c.unit, c.satisfied,
                               std::isfinite(c.commanded_value) ? std::optional(c.commanded_value) : std::nullopt});
    return t;
  }

  thrusters::ThrusterConfig best_config(const std::string& stage) const {
    const fs::path best = stage_dir("thrusters") / "best.yaml";
    return in_stage(stage, best, [&] { return thrusters::read_thruster_config_file(best.string()); });
  }

  // --- stage 3: capability at both ends of the CoM path, from the written file
  void analyze_stage() {
    const std::string stage = "analyze";
    const StageInput input = analyze_stage_input(best_config(stage), *bus_, rel_dir(stage));
    const std::string key = stage_key(stage, {input.text_of(kInput)}, seed_, options_.tool_version, {keys_["thrusters"]});
    const fs::path file = stage_dir(stage) / kInput;
    analyze_ = cached<AnalyzeStageData>(stage, 3, key, input, [&](StageFiles& files) {
      return in_stage(stage, file, [&] { return compute_analyze(input.text_of(kInput), file, files); });
    });
  }

  AnalyzeStageData compute_analyze(const std::string& text, const fs::path& file, StageFiles& files) {
    api::ThrusterAnalysisRequest req{thrusters::read_thruster_config(load_spec_text(text, rel(file))), rel(file)};
    const auto r = api::run_thruster_analysis(req);
    // The files of the recorded command: --out analysis.json --svg launch.svg --svg end-of-life.svg.
    files.add(api::thruster_analysis_files(r, {"analysis.json", false, {"launch.svg", "end-of-life.svg"}}));
    hooks_.finish(progress_stage(3, "analyze"), "launch and end of life");
    AnalyzeStageData a;
    for (std::size_t k = 0; k < r.analyses.size(); ++k) {
      const auto& c = r.analyses[k];
      a.ends.push_back({k == 0 ? "launch" : "end of life", {c.com_B.x(), c.com_B.y(), c.com_B.z()},
                        c.capability.positive_spanning, c.capability.capability_radius, c.capability.max_torque,
                        c.e_min_worst, c.e_min_worst_thruster});
    }
    return a;
  }

  // --- stage 4: closed loop at both ends with each condition's mass, CoM, inertia
  void simulate_stage() {
    const std::string stage = "simulate";
    const StageInput input = simulate_stage_input(mission_, best_config(stage), *bus_, rel_dir(stage));
    std::vector<std::string> texts;
    for (const auto& f : input.files) texts.push_back(f.text);
    const std::string key = stage_key(stage, texts, seed_, options_.tool_version, {keys_["thrusters"]});
    simulate_ = cached<SimulateStageData>(stage, 4, key, input, [&](StageFiles& files) {
      SimulateStageData s;
      for (const auto& c : input.cases)
        s.runs.push_back(in_stage(stage, stage_dir(stage) / c.config_file, [&] { return simulate_case(input, c, files); }));
      return s;
    });
  }

  SimulatedCase simulate_case(const StageInput& input, const SimulationCase& c, StageFiles& files) {
    const fs::path dir = stage_dir("simulate");
    api::SimulateRequest req;
    req.config_file = rel(dir / c.config_file);
    req.maneuver_file = rel(dir / c.maneuver_file);
    req.config = thrusters::read_thruster_config(load_spec_text(input.text_of(c.config_file), req.config_file));
    req.maneuver = attitude::read_maneuver(load_spec_text(input.text_of(c.maneuver_file), req.maneuver_file));
    const std::string progress = progress_stage(4, "simulate " + c.name);
    const auto r = api::run_simulation(req, api::nested_hooks(hooks_, progress));
    keep_unless(r.interrupted);
    hooks_.finish(progress);
    files.add(api::simulation_files(r, c.name + "/"));
    const auto& m = r.main.result;
    return {c.name, c.end, c.maneuver, m.fuel, m.total_on_time, m.pulses, m.max_error, m.max_error_after_settling,
            m.settling_time, m.final_error};
  }

  json stage_json(const std::string& stage) const {
    json j;
    if (stage == "bus" && bus_) j = *bus_;
    if (stage == "thrusters" && thrusters_) j = *thrusters_;
    if (stage == "analyze" && analyze_) j = *analyze_;
    if (stage == "simulate" && simulate_) j = *simulate_;
    if (!j.is_null()) j["key"] = keys_.at(stage);
    return j;
  }

  json design_json() const {
    json stages = json::array();
    for (const auto& s : outcome_.stages) {
      json e{{"name", s.name}, {"key", s.key}, {"input", s.input}, {"command", s.command}};
      if (!s.cache_note.empty()) e["cache_note"] = s.cache_note;
      stages.push_back(e);
    }
    json d{{"mission", mission_.name},
           {"mission_file", fs::path(mission_.file).filename().string()},
           {"seed", seed_},
           {"tool_version", options_.tool_version},
           {"stages", stages},
           {"pointing_requirement", mission_.pointing_requirement},
           {"requirements", requirements_json(outcome_.requirements)},
           {"failed_requirements", outcome_.interrupted ? json() : json(outcome_.failed)},
           // SIGINT/SIGTERM: `stages` lists the stages finished (and kept); requirements are not judged.
           {"interrupted", outcome_.interrupted}};
    for (const auto& stage : kStages) d[stage] = stage_json(stage);
    return d;
  }

  DesignOutcome finish() {
    // The requirements span every stage: judged only when all ran.
    if (!outcome_.interrupted) {
      outcome_.requirements =
          collect_requirements(*bus_, *thrusters_, *analyze_, *simulate_, mission_.pointing_requirement);
      outcome_.failed = static_cast<int>(std::count_if(outcome_.requirements.begin(), outcome_.requirements.end(),
                                                       [](const Requirement& r) { return !r.satisfied; }));
    }
    const json d = design_json();
    // One output set of the out folder (io/output_set): design.json renamed last.
    OutputSet set(out_, "design.json");
    if (!outcome_.interrupted) {  // the report shows every stage: only for a finished design
      std::vector<bool> reused;
      for (const auto& s : outcome_.stages) reused.push_back(s.reused);
      set.add("report.html", design_report_html(d, reused, out_));
      outcome_.report_file = (out_ / "report.html").string();
    }
    json t{{"stages", timing_}};
    t["computed"] = detail_timing_;
    set.add("timing.json", dump_checked_json(t, "the timing"));
    set.add("design.json", dump_checked_json(d, "the design"));
    set.commit();
    outcome_.design_file = (out_ / "design.json").string();
    return outcome_;
  }
};

}  // namespace

StageError::StageError(std::string stage, std::string file, const std::string& what)
    : std::runtime_error(fmt::format("stage {} ({}): {}", stage, file, what)), stage_(std::move(stage)), file_(std::move(file)) {}

DesignOutcome run_design(const Mission& mission, const DesignOptions& options, const api::RunHooks& hooks) {
  validate(mission);
  return Pipeline(mission, options, hooks).run();
}

}  // namespace satlayout::design
