#include "satlayout/design/pipeline.hpp"

#include "satlayout/attitude/maneuver_reader.hpp"
#include "satlayout/attitude/simulation.hpp"
#include "satlayout/bus/bus_conditions.hpp"
#include "satlayout/bus/bus_spec_reader.hpp"
#include "satlayout/core/error.hpp"
#include "satlayout/core/progress.hpp"
#include "satlayout/design/design_report.hpp"
#include "satlayout/design/stage_cache.hpp"
#include "satlayout/io/json_output.hpp"
#include "satlayout/io/output_set.hpp"
#include "satlayout/io/spec_node.hpp"
#include "satlayout/optimize/bus_design.hpp"
#include "satlayout/optimize/thruster_optimizer.hpp"
#include "satlayout/report/attitude_report.hpp"
#include "satlayout/report/attitude_svg.hpp"
#include "satlayout/report/bus_result_json.hpp"
#include "satlayout/report/bus_summary_md.hpp"
#include "satlayout/report/bus_svg.hpp"
#include "satlayout/report/layout_run_files.hpp"
#include "satlayout/report/thruster_design_report.hpp"
#include "satlayout/report/thruster_design_svg.hpp"
#include "satlayout/report/thruster_report.hpp"
#include "satlayout/report/thruster_svg.hpp"
#include "satlayout/report/thruster_yaml.hpp"
#include "satlayout/thruster_design/design_reader.hpp"
#include "satlayout/thrusters/thruster_analysis.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace satlayout::design {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kInput = "input.yaml";
constexpr const char* kStageRecord = "stage.json";

// Thrown at a safe point inside a stage when DesignOptions::stop asks to
// stop: the stage is not recorded (its outputs are not complete).
struct StageInterrupted {};

void make_dir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw UsageError(fmt::format("--out: cannot create the folder {} ({})", dir.string(), ec.message()));
}

// Numbers in generated YAML: shortest round-trip form, so a re-read gives the same doubles.
std::string num(double v) { return fmt::format("{}", v); }

YAML::Node vec_node(const Eigen::Vector3d& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  n.SetStyle(YAML::EmitterStyle::Flow);
  for (int k = 0; k < 3; ++k) n.push_back(num(v[k]));
  return n;
}

std::string emit(const YAML::Node& n, const std::string& header) {
  YAML::Emitter e;
  e << n;
  return header + e.c_str() + "\n";
}

json vec_json(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }
Eigen::Vector3d json_vec(const json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

json mass_json(const MassProperties& m) {
  json I = json::array();
  for (int r = 0; r < 3; ++r) I.push_back(vec_json(m.inertia_C.row(r).transpose()));
  return {{"mass", m.mass}, {"com", vec_json(m.com_B)}, {"inertia", I}};
}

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

Requirement requirement(std::string stage, std::string name, double value, std::string relation, double limit,
                        std::string unit) {
  Requirement r{std::move(stage), std::move(name), value, limit, 0, relation, std::move(unit), false};
  r.margin = relation == ">=" || relation == ">" ? value - limit : limit - value;
  r.satisfied = relation == ">" || relation == "<" ? r.margin > 0 : r.margin >= 0;
  return r;
}

class Pipeline {
 public:
  Pipeline(const Mission& m, const DesignOptions& o)
      : mission_(m), options_(o), out_(o.out_dir), seed_(o.seed.value_or(m.seed)) {}

  DesignOutcome run() {
    // One run per folder (a second one fails at once), held to the end; the
    // stage folders are reached from it without following links (io/output_folder).
    const OutputFolder folder(out_);
    for (const char* stage : {"bus", "thrusters", "analyze", "simulate"})
      folder.remove_leftovers(std::string("stages/") + stage);  // of a killed run, also where this one reuses the stage
    make_dir(out_ / "stages");
    try {
      for (const auto& stage : {&Pipeline::bus_stage, &Pipeline::thruster_stage, &Pipeline::analyze_stage,
                                &Pipeline::simulate_stage}) {
        if (stop_requested()) throw StageInterrupted{};
        (this->*stage)();
      }
    } catch (const StageInterrupted&) {
      outcome_.interrupted = true;
      // The stages not finished by this run: their folders (another run's
      // outputs, keyed on inputs this run has changed) would sit beside this
      // run's design.json, a mixed set; remove them (only files the tool wrote).
      for (const char* stage : {"bus", "thrusters", "analyze", "simulate"})
        if (std::none_of(outcome_.stages.begin(), outcome_.stages.end(),
                         [&](const StageRun& s) { return s.name == stage; }))
          OutputSet::discard(stage_dir(stage), kStageRecord);
    }
    return finish();
  }

 private:
  const Mission& mission_;
  DesignOptions options_;
  fs::path out_;
  std::uint64_t seed_;
  DesignOutcome outcome_;
  json bus_, thrusters_, analyze_, simulate_;
  json timing_ = json::object();
  json detail_timing_ = json::object();  // only for timing.json: never in a reproducible file

  bool report_invalidated_ = false;

  fs::path stage_dir(const std::string& stage) const { return out_ / "stages" / stage; }
  bool stop_requested() const { return options_.stop && options_.stop(); }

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
  std::string rel(const fs::path& p) const { return fs::relative(p, out_).generic_string(); }

  // Reuse or compute. A computed stage is one output set of its folder
  // (io/output_set): compute adds its outputs to `set` and returns their
  // names and its data; the inputs (`inputs`: name -> text) are added too,
  // and stage.json, renamed last, records them all.
  json cached(const std::string& stage, int index, const std::string& key, const std::string& command,
              const std::vector<std::pair<std::string, std::string>>& inputs,
              const std::function<std::pair<std::vector<std::string>, json>(OutputSet&)>& compute) {
    const fs::path dir = stage_dir(stage);
    const auto t0 = std::chrono::steady_clock::now();
    StageRun run{stage, key, false, rel(dir / kInput), command, 0};
    json data;
    if (auto hit = reusable_stage(dir, key)) {
      data = *hit;
      run.reused = true;
      Progress p(fmt::format("stage {}/4 {}", index, stage), 0, progress_wanted(options_.quiet));
      p.finish("unchanged, reused");
    } else {
      OutputSet set(dir, kStageRecord);
      std::pair<std::vector<std::string>, json> result;
      try {
        result = compute(set);
      } catch (const StageError&) {
        // The error names the stage's input file: leave the inputs there to
        // read and re-run, without a stage.json (never a cache entry), in
        // place of the folder's old set; the out folder reads as incomplete.
        invalidate_report();
        OutputSet::discard(dir, kStageRecord);
        OutputSet inputs_only(dir, kInput);  // a set too, so the next run removes these
        for (const auto& [name, text] : inputs) inputs_only.add(name, text);
        inputs_only.commit();
        throw;
      }
      auto& [files, computed] = result;
      for (const auto& [name, text] : inputs) {
        set.add(name, text);
        files.push_back(name);
      }
      set.add(kStageRecord, stage_record_text(stage, key, files, computed));
      invalidate_report();
      set.commit();
      // Read back what was recorded: a reused and a recomputed stage feed the same data.
      data = *reusable_stage(dir, key);
    }
    run.wall_seconds = seconds_since(t0);
    timing_[stage] = {{"wall_seconds", run.wall_seconds}, {"reused", run.reused}};
    outcome_.stages.push_back(run);
    return data;
  }


  // --- stage 1: bus configuration, layout, mass properties along the CoM path
  void bus_stage() {
    const std::string stage = "bus";
    YAML::Node spec_yaml = YAML::Load(mission_.bus.yaml);
    YAML::Node opt = spec_yaml["detail_layout"]["optimizer"];
    opt["seed"] = std::to_string(seed_);
    opt["runs"] = std::to_string(mission_.bus_runs);
    if (mission_.bus_iterations > 0) opt["iterations"] = std::to_string(mission_.bus_iterations);
    const std::string text = (
        emit(spec_yaml, fmt::format("# Bus design input generated by satlayout design from {} (seed, runs and "
                                           "budget from the mission).\n# Re-run alone: satlayout layout design {} --out .\n",
                                           mission_.bus.origin, kInput)));
    const fs::path dir = stage_dir(stage);
    const fs::path input = dir / kInput;
    const std::string key =
        stage_key(stage, {text, fmt::format("com_points {}", mission_.com_points)}, seed_, options_.tool_version, {});
    bus_ = cached(stage, 1, key, fmt::format("satlayout layout design {} --out {}", rel(input), rel(dir)),
                  {{kInput, text}}, [&](OutputSet& set) {
                    return in_stage(stage, input, [&] { return compute_bus(text, input, set); });
                  });
    bus_["key"] = key;
  }

  std::pair<std::vector<std::string>, json> compute_bus(const std::string& text, const fs::path& input, OutputSet& set) {
    // Named by its path in the out folder: the outputs quote it, and must not depend on where the out folder is.
    const bus::BusSpec spec = bus::read_bus_spec_text(text, rel(input));
    bus::BusDesignOptions opt;
    opt.seed = spec.settings.seed;
    opt.runs = spec.settings.runs.value_or(0);
    const std::size_t per_run = static_cast<std::size_t>(std::max(1, spec.settings.iterations));
    Progress progress("stage 1/4 bus", static_cast<std::size_t>(opt.runs) * per_run, progress_wanted(options_.quiet));
    opt.progress = [&](int attempt, int run, int step, double merit) {
      progress.update(static_cast<std::size_t>(run) * per_run + static_cast<std::size_t>(step),
                      fmt::format("attempt {}, run {}/{}, merit {:.6g}", attempt + 1, run + 1, opt.runs, merit));
      return !stop_requested();  // false ends the layout run at this annealing step
    };
    const bus::BusDesign d = bus::design_bus(spec, opt);
    if (stop_requested()) throw StageInterrupted{};  // runs cut short: not a result to keep
    progress.finish(fmt::format("{}/{} runs feasible", d.statistics.feasible, d.statistics.runs));

    std::vector<std::string> files{"result.json", "bus.svg", "summary.md"};
    set.add("result.json", dump_checked_json(bus::bus_result_json(spec, d), "the bus result"));
    set.add("bus.svg", bus::bus_three_view_svg(spec, d));
    set.add("summary.md", bus::bus_summary_markdown(spec, d));
    std::vector<std::string> names;
    for (const auto& [name, svg] : layout::layout_plans(layout::LayoutProblem(d.layout), d.best().pose, d.best().report)) {
      set.add("plans/" + name, svg);
      names.push_back(name);
    }
    json plan_files = json::array();
    std::sort(names.begin(), names.end());
    for (const auto& n : names) {
      files.push_back("plans/" + n);
      plan_files.push_back("plans/" + n);
    }

    // The CoM path: the launch point (tanks full, arrays stowed), then the
    // orbit points (arrays deployed) at fill 1 .. 0 in equal steps.
    json path = json::array();
    const auto& pose = d.best().pose;
    const auto add_point = [&](const std::string& label, double fill, bool deployed) {
      const auto mp = compute_mass_properties(bus::parts_at_fill(spec, d.config, d.layout, pose, fill, deployed));
      json p = mass_json(mp);
      p["label"] = label;
      p["fill"] = fill;
      p["arrays"] = deployed ? "deployed" : "stowed";
      path.push_back(p);
    };
    add_point("launch", 1.0, false);
    for (int k = 0; k < mission_.com_points; ++k) {
      const double fill = 1.0 - static_cast<double>(k) / (mission_.com_points - 1);
      add_point(k + 1 == mission_.com_points ? "end of life" : fmt::format("orbit, fill {:.3g}", fill), fill, true);
    }
    const auto& c = d.config;
    const auto& k = d.conditions;
    json stability = json::array();
    for (const auto& s : k.stability) stability.push_back({{"name", s.name}, {"value", s.value}, {"limit", s.limit}});
    json data{{"size", vec_json(c.size)},
              {"floors", c.floors.size()},
              {"wet_mass", c.budget.wet},
              {"capacity", c.budget.capacity},
              {"margin", c.budget.margin},
              {"required_margin", c.budget.required_margin},
              {"lateral_hz", k.lateral.frequency_hz},
              {"lateral_min_hz", k.lateral.required_hz},
              {"axial_hz", k.axial.frequency_hz},
              {"axial_min_hz", k.axial.required_hz},
              {"feasible", d.feasible},
              {"feasible_runs", d.statistics.feasible},
              {"runs", d.statistics.runs},
              {"assignment_method", d.assignment.method},
              {"stability", stability},
              {"plans", plan_files},
              {"path", path}};
    detail_timing_["bus"] = {{"primary_seconds", d.primary_seconds}, {"detail_seconds", d.detail_seconds}};
    return {files, data};
  }

  // --- stage 2: thruster configuration about every CoM of the path
  void thruster_stage() {
    const std::string stage = "thrusters";
    YAML::Node t = YAML::Load(mission_.thrusters.yaml);
    YAML::Node body;
    body["size"] = vec_node(json_vec(bus_["size"]));
    body["frame_origin"] = "interface_centre";
    t["body"] = body;
    YAML::Node coms(YAML::NodeType::Sequence);
    for (const auto& p : bus_["path"]) coms.push_back(vec_node(json_vec(p["com"])));
    t["com"] = coms;
    t["design"]["optimizer"]["seed"] = std::to_string(seed_);
    const std::string text = (
        emit(t, fmt::format("# Thruster design input generated by satlayout design: the mission's thruster block "
                                   "({}),\n# the body box of the bus and every CoM of its CoM path (bus frame).\n"
                                   "# Re-run alone: satlayout thrusters optimize {} --out .\n",
                                   mission_.thrusters.origin, kInput)));
    const fs::path dir = stage_dir(stage);
    const fs::path input = dir / kInput;
    const std::string key = stage_key(stage, {text}, seed_, options_.tool_version, {bus_["key"]});
    thrusters_ = cached(stage, 2, key, fmt::format("satlayout thrusters optimize {} --out {}", rel(input), rel(dir)),
                        {{kInput, text}}, [&](OutputSet& set) {
                          return in_stage(stage, input, [&] { return compute_thrusters(text, input, dir, set); });
                        });
    thrusters_["key"] = key;
  }

  std::pair<std::vector<std::string>, json> compute_thrusters(const std::string& text, const fs::path& input,
                                                              const fs::path& dir, OutputSet& set) {
    namespace td = thruster_design;
    const td::DesignSpec spec = td::read_design_spec(load_spec_text(text, rel(input)));
    td::validate(spec);
    if (spec.objective != td::Objective::fuel)
      throw InputError(SourceLocation{input.string(), 0, 0, "design.objective"}, std::string(enum_name(spec.objective)),
                       "the design pipeline optimises the `fuel` objective about every CoM of the path");
    const td::ThrusterDesignProblem problem(spec);
    auto opts = optimize::optimizer_options_from(spec);
    Progress progress("stage 2/4 thrusters", static_cast<std::size_t>(spec.optimizer.generations),
                      progress_wanted(options_.quiet));
    opts.on_generation = [&](int gen, double best) {
      progress.update(static_cast<std::size_t>(gen), fmt::format("best {:.6g}", best));
    };
    opts.stop = [this] { return stop_requested(); };  // checked between generations
    const auto run = optimize::optimize_thrusters(problem, opts);
    progress.finish(fmt::format("best {:.6g}", run.best.objectives.front()));
    if (run.interrupted) throw StageInterrupted{};
    thrusters::ThrusterConfig best = problem.encoding().decode(run.best_x);
    best.name = mission_.name + "-thrusters";
    best.source = fmt::format("satlayout design, algorithm {}, seed {}", run.algorithm, run.seed);
    const std::string best_text =
        thruster_config_yaml(best, {"Thruster configuration designed by satlayout design.",
                                    "A thruster file: satlayout thrusters analyze reads it unchanged."});
    set.add("best.yaml", best_text);
    // Judge what is written, as a reviewer re-reading the file would.
    const auto reread = thrusters::read_thruster_config(load_spec_text(best_text, (dir / "best.yaml").string()));
    const auto check = td::evaluate_design(spec, reread, true);
    set.add("result.json", dump_checked_json(optimization_result_json(spec, problem, run, best, nullptr, nullptr),
                                             "the thruster design result"));
    set.add("convergence.svg", convergence_svg(run));
    json constraints = json::array();
    for (const auto& c : check.constraints) {
      constraints.push_back({{"name", c.name},
                             {"com", c.com},
                             {"relation", c.relation},
                             {"value", c.value},
                             {"limit", c.limit},
                             {"unit", c.unit},
                             {"satisfied", c.satisfied}});
      if (std::isfinite(c.commanded_value)) constraints.back()["commanded_value"] = c.commanded_value;  // beside a fired error
    }
    double max_demand = 0;
    for (const auto& m : spec.demands) max_demand = std::max(max_demand, m.norm());
    json data{{"thrusters", best.thrusters.size()},
              {"objective", run.best.objectives.front()},
              {"total_on_time", check.total_on_time},
              {"e_min", check.e_min},
              {"feasible", check.feasible},
              {"evaluations", run.evaluations},
              {"generations", run.generations},
              {"population", run.population},
              {"algorithm", run.algorithm},
              {"max_demand", max_demand},
              {"constraints", constraints}};
    detail_timing_["thrusters"] = {{"wall_seconds", run.wall_seconds}, {"cpu_seconds", run.cpu_seconds}};
    return {{"best.yaml", "result.json", "convergence.svg"}, data};
  }

  thrusters::ThrusterConfig best_config() const {
    return thrusters::read_thruster_config_file((stage_dir("thrusters") / "best.yaml").string());
  }

  // --- stage 3: capability at both ends of the CoM path, from the written file
  void analyze_stage() {
    const std::string stage = "analyze";
    const fs::path dir = stage_dir(stage);
    const fs::path input = dir / kInput;
    auto config = in_stage(stage, stage_dir("thrusters") / "best.yaml", [&] { return best_config(); });
    const auto& path = bus_["path"];
    config.com_B = {json_vec(path.front()["com"]), json_vec(path.back()["com"])};
    config.mass_properties.reset();
    const std::string text =
        thruster_config_yaml(config, {"The designed thrusters about both ends of the CoM path (launch, end of life).",
                                      "Re-run alone: satlayout thrusters analyze input.yaml --format table"});
    const std::string key = stage_key(stage, {text}, seed_, options_.tool_version, {thrusters_["key"]});
    analyze_ = cached(stage, 3, key, fmt::format("satlayout thrusters analyze {} --format table", rel(input)),
                      {{kInput, text}}, [&](OutputSet& set) {
      return in_stage(stage, input, [&] {
        const auto c = thrusters::read_thruster_config(load_spec_text(text, input.string()));
        const auto analyses = thrusters::analyze(c);
        set.add("analysis.json", dump_checked_json(analysis_to_json(c, analyses), "the analysis"));
        set.add("analysis.txt", analysis_table(c, analyses));
        set.add("launch.svg", thruster_config_svg(c, analyses.front()));
        set.add("end-of-life.svg", thruster_config_svg(c, analyses.back()));
        json ends = json::array();
        for (std::size_t k = 0; k < analyses.size(); ++k) {
          const auto& a = analyses[k];
          json max_t = json::array();
          for (double v : a.capability.max_torque) max_t.push_back(v);
          ends.push_back({{"label", k == 0 ? "launch" : "end of life"},
                          {"com", vec_json(a.com_B)},
                          {"positive_spanning", a.capability.positive_spanning},
                          {"capability_radius", a.capability.capability_radius},
                          {"max_torque", max_t},
                          {"e_min_worst", a.e_min_worst},
                          {"e_min_worst_thruster", a.e_min_worst_thruster}});
        }
        return std::pair<std::vector<std::string>, json>{
            {"analysis.json", "analysis.txt", "launch.svg", "end-of-life.svg"}, json{{"ends", ends}}};
      });
    });
    analyze_["key"] = key;
  }

  // --- stage 4: closed loop at both ends with each condition's mass, CoM, inertia
  void simulate_stage() {
    const std::string stage = "simulate";
    const fs::path dir = stage_dir(stage);
    const auto base = in_stage(stage, stage_dir("thrusters") / "best.yaml", [&] { return best_config(); });
    struct Case {
      std::string name, end, maneuver;
      fs::path config_file, maneuver_file;
    };
    std::vector<Case> cases;
    std::vector<std::string> texts;
    std::vector<std::pair<std::string, std::string>> inputs;  // the stage folder's input files: name -> text
    const auto& path = bus_["path"];
    for (const auto* end : {&path.front(), &path.back()}) {
      const std::string end_name = (*end)["label"] == "launch" ? "launch" : "end-of-life";
      thrusters::ThrusterConfig c = base;
      c.com_B = {json_vec((*end)["com"])};
      c.mass_properties.reset();
      std::string cfg = thruster_config_yaml(c, {fmt::format("The designed thrusters with the {} mass properties.", end_name)});
      YAML::Node mp;
      mp["mass"] = num((*end)["mass"].get<double>());
      mp["com"] = vec_node(json_vec((*end)["com"]));
      YAML::Node I(YAML::NodeType::Sequence);
      for (const auto& row : (*end)["inertia"]) I.push_back(vec_node(json_vec(row)));
      mp["inertia"] = I;
      YAML::Node block;
      block["mass_properties"] = mp;
      cfg += emit(block, "");
      const fs::path cfg_file = dir / fmt::format("{}.yaml", end_name);
      inputs.emplace_back(cfg_file.filename().string(), cfg);
      texts.push_back(cfg);
      for (const auto& m : mission_.maneuvers) {
        const fs::path man_file = dir / fmt::format("maneuver-{}.yaml", m.name);
        if (end == &path.front()) inputs.emplace_back(man_file.filename().string(), m.source.yaml);
        cases.push_back({end_name + "-" + m.name, end_name, m.name, cfg_file, man_file});
      }
    }
    for (const auto& m : mission_.maneuvers) texts.push_back(m.source.yaml);
    // The stage input: the list of runs (thruster file + manoeuvre file each).
    YAML::Node runs(YAML::NodeType::Sequence);
    for (const auto& c : cases) {
      YAML::Node r;
      r["name"] = c.name;
      r["config"] = c.config_file.filename().string();
      r["maneuver"] = c.maneuver_file.filename().string();
      r["command"] = fmt::format("satlayout thrusters simulate {} {} --out {}", c.config_file.filename().string(),
                                 c.maneuver_file.filename().string(), c.name);
      runs.push_back(r);
    }
    YAML::Node in;
    in["runs"] = runs;
    const std::string text =
        emit(in, "# The closed-loop runs of satlayout design; each re-runs alone with its command (in this folder).\n");
    texts.push_back(text);
    inputs.emplace_back(kInput, text);
    const auto input_text = [&](const fs::path& file) -> const std::string& {
      for (const auto& [name, t] : inputs)
        if (name == file.filename().string()) return t;
      throw std::logic_error("simulate stage: no input " + file.string());
    };
    const std::string key = stage_key(stage, texts, seed_, options_.tool_version, {thrusters_["key"]});
    const std::string command = cases.empty() ? "" : fmt::format("cd {} && {}", rel(dir), runs[0]["command"].as<std::string>());
    simulate_ = cached(stage, 4, key, command, inputs, [&](OutputSet& set) {
      std::vector<std::string> files;
      json results = json::array();
      Progress progress("stage 4/4 simulate", cases.size(), progress_wanted(options_.quiet));
      for (std::size_t k = 0; k < cases.size(); ++k) {
        const auto& c = cases[k];
        progress.update(k, c.name);
        in_stage("simulate", c.config_file, [&] {
          const auto config =
              thrusters::read_thruster_config(load_spec_text(input_text(c.config_file), c.config_file.string()));
          const auto maneuver =
              attitude::read_maneuver(load_spec_text(input_text(c.maneuver_file), c.maneuver_file.string()));
          maneuver.validate(config);
          const auto plant = attitude::nominal_plant(config, maneuver);
          attitude::SimulationOptions so;
          so.should_stop = [this] { return stop_requested(); };  // checked every control period
          const auto r = attitude::simulate(config, maneuver, plant, so);
          if (r.stopped) throw StageInterrupted{};
          const std::string what = fmt::format("{} at {}", c.maneuver, c.end);
          const attitude::RunLabel label{c.config_file.filename().string(), c.maneuver_file.filename().string()};
          const std::string run_dir = c.name + "/";
          set.add(run_dir + "summary.json",
                  dump_checked_json(attitude::summary_to_json(config, maneuver, r, label), "the simulation summary"));
          set.add(run_dir + "error.svg", attitude::error_svg(config, r, "Pointing error: " + what));
          set.add(run_dir + "rates.svg", attitude::rates_svg(r, "Body rates: " + what));
          set.add(run_dir + "firing.svg", attitude::firing_svg(config, r, "Firing timeline: " + what));
          for (const char* f : {"summary.json", "error.svg", "rates.svg", "firing.svg"}) files.push_back(c.name + "/" + f);
          results.push_back({{"name", c.name},
                             {"end", c.end},
                             {"maneuver", c.maneuver},
                             {"fuel", r.fuel},
                             {"total_on_time", r.total_on_time},
                             {"pulses", r.pulses},
                             {"max_error", r.max_error},
                             {"max_error_after_settling", r.max_error_after_settling ? json(*r.max_error_after_settling) : json()},
                             {"settling_time", r.settling_time ? json(*r.settling_time) : json()},
                             {"final_error", r.final_error}});
          return 0;
        });
      }
      progress.finish(fmt::format("{} runs", cases.size()));
      return std::pair<std::vector<std::string>, json>{files, json{{"runs", results}}};
    });
  }

  void collect_requirements() {
    auto& q = outcome_.requirements;
    const auto& b = bus_;
    q.push_back(requirement("bus", "launch mass margin", b["margin"], ">=", b["required_margin"], "-"));
    q.push_back(requirement("bus", "first lateral frequency (launch)", b["lateral_hz"], ">", b["lateral_min_hz"], "Hz"));
    q.push_back(requirement("bus", "first axial frequency (launch)", b["axial_hz"], ">", b["axial_min_hz"], "Hz"));
    q.push_back(requirement("bus", "exactly feasible detail-layout runs", b["feasible_runs"], ">=", 1, "runs"));
    for (const auto& s : b["stability"])
      q.push_back(requirement("bus", fmt::format("stability {} (end of life)", s["name"].get<std::string>()), s["value"], "<=",
                              s["limit"], "kg*m^2"));
    const auto& labels = b["path"];
    for (const auto& c : thrusters_["constraints"]) {
      const int com = c["com"];
      std::string name = c["name"];
      if (com >= 0) name += fmt::format(" (CoM {}: {})", com, labels[static_cast<std::size_t>(com)]["label"].get<std::string>());
      q.push_back(requirement("thrusters", name, c["value"], c["relation"], c["limit"], c["unit"]));
      if (c.contains("commanded_value")) q.back().commanded = c["commanded_value"];
    }
    for (const auto& e : analyze_["ends"]) {
      const std::string at = e["label"];
      q.push_back(requirement("analyze", "positive spanning (" + at + ")", e["positive_spanning"].get<bool>() ? 1 : 0,
                              ">=", 1, "1 = yes"));
      q.push_back(requirement("analyze", "capability radius >= largest demand (" + at + ")", e["capability_radius"], ">=",
                              thrusters_["max_demand"], "N*m"));
    }
    for (const auto& r : simulate_["runs"]) {
      const auto& v = r["max_error_after_settling"];
      // A run that never settles fails: infinite error against the budget.
      const double value = v.is_null() ? std::numeric_limits<double>::infinity() : v.get<double>();
      q.push_back(requirement("simulate", "max pointing error after settling, " + r["name"].get<std::string>(), value,
                              "<=", mission_.pointing_requirement, "rad"));
    }
    outcome_.failed = static_cast<int>(std::count_if(q.begin(), q.end(), [](const Requirement& r) { return !r.satisfied; }));
  }

  DesignOutcome finish() {
    // The requirements span every stage: judged only when all ran.
    if (!outcome_.interrupted) collect_requirements();
    json req = json::array();
    for (const auto& r : outcome_.requirements) {
      req.push_back({{"stage", r.stage},
                     {"name", r.name},
                     {"value", std::isfinite(r.value) ? json(r.value) : json("never settled")},
                     {"relation", r.relation},
                     {"limit", r.limit},
                     {"margin", std::isfinite(r.margin) ? json(r.margin) : json()},
                     {"unit", r.unit},
                     {"verdict", r.satisfied ? "pass" : "fail"}});
      if (std::isfinite(r.commanded)) req.back()["commanded_value"] = r.commanded;
    }
    json stages = json::array();
    for (const auto& s : outcome_.stages)
      stages.push_back({{"name", s.name}, {"key", s.key}, {"input", s.input}, {"command", s.command}});
    json d{{"mission", mission_.name},
           {"mission_file", fs::path(mission_.file).filename().string()},
           {"seed", seed_},
           {"tool_version", options_.tool_version},
           {"stages", stages},
           {"bus", bus_},
           {"thrusters", thrusters_},
           {"analyze", analyze_},
           {"simulate", simulate_},
           {"pointing_requirement", mission_.pointing_requirement},
           {"requirements", req},
           {"failed_requirements", outcome_.interrupted ? json() : json(outcome_.failed)},
           // SIGINT/SIGTERM: `stages` lists the stages finished (and kept); requirements are not judged.
           {"interrupted", outcome_.interrupted}};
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

DesignOutcome run_design(const Mission& mission, const DesignOptions& options) {
  validate(mission);
  return Pipeline(mission, options).run();
}

}  // namespace satlayout::design
