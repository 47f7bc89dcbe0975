#include "satlayout/thruster_design/design_reader.hpp"

#include "satlayout/io/spec_locate.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <numbers>
#include <set>

namespace satlayout::thruster_design {
namespace {

// `any`, one face or a non-empty list of faces.
FieldType face_choice_type() {
  return fields::one_of({fields::choice({"any"}), fields::choice_of<Face>(),
                         fields::list(fields::choice_of<Face>())
                             .items(1, std::nullopt, "must be `any`, a face (+x ... -z) or a non-empty list of faces")});
}

const MapDef& demands_fields() {
  static const MapDef def{
      "demands",
      "the torque demands the configuration must meet",
      {opt("axes_and_diagonals", fields::quantity(dim::torque).above(0, "must be a positive torque (N*m)"),
           "a torque [N*m] along the 6 axes and 8 diagonals"),
       opt("torques", fields::list(fields::vec3(dim::torque))
                          .items(1, std::nullopt, "must be a non-empty list of torques [Tx, Ty, Tz]"),
           "torque demands [Tx, Ty, Tz] [N*m], none zero")}};
  return def;
}

const MapDef& study_weights_fields() {
  static const MapDef def{"study_weights",
                          "study T's eq. 18 weights K1, K2, K3; default its Table 7 preset",
                          {opt("k1", fields::number(), "K1 (per N*m of summed demand error)"),
                           opt("k2", fields::number(), "K2"), opt("k3", fields::number(), "K3")}};
  return def;
}

const MapDef& design_constraints_fields() {
  static const MapDef def{
      "design_constraints",
      "what a feasible configuration meets",
      {opt("demand_tolerance", fields::quantity(dim::torque).non_negative(), "largest demand error [N*m]"),
       opt("pointing_budget", fields::quantity(dim::angle).positive(), "pointing budget [rad; \"0.1 deg\"]"),
       opt("positive_spanning", fields::boolean(), "the torques span every direction"),
       opt("single_failure_tolerant", fields::boolean(), "and still do with any one thruster failed")}};
  return def;
}

const MapDef& design_optimizer_fields() {
  const auto in = [](long long lo, long long hi) {
    return fields::integer().in(static_cast<double>(lo), static_cast<double>(hi),
                                fmt::format("must be an integer in {}..{}", lo, hi));
  };
  static const MapDef def{
      "design_optimizer",
      "the thruster optimiser's settings (pagmo)",
      {opt("algorithm", fields::choice({"de", "ga", "sade", "pso", "cmaes", "nsga2"}), "algorithm; nsga2 for pareto"),
       opt("population", in(5, 100000), "population size"),
       opt("generations", in(1, 1000000), "generations"),
       opt("seed", fields::integer().at_least(0, "must be a non-negative integer"), "random seed"),
       opt("threads", in(1, 256), "threads (islands)"),
       opt("polish", fields::boolean(), "polish the best with a local solver"),
       opt("polish_evaluations", in(1, 10000000), "evaluations of the polish")}};
  return def;
}

const MapDef& design_block_fields() {
  static const MapDef def{
      "design",
      "what to design: thruster count, faces, demands, objective, constraints",
      {req("thrusters",
           fields::integer().in(1, thrusters::kMaxThrusters,
                                fmt::format("must be an integer in 1..{}", thrusters::kMaxThrusters)),
           "number of thrusters"),
       opt("faces", face_choice_type(), "faces every thruster may sit on: any, a face or a list; default any"),
       opt("thruster_faces", fields::list(face_choice_type()), "one face choice per thruster (or mirror pair)"),
       opt("edge_margin",
           fields::quantity(dim::length).at_least(0, "must be >= 0 and less than half the shortest body edge (m)"),
           "distance from every face edge [m]"),
       opt("max_exhaust_angle",
           fields::quantity(dim::angle).in(0, 0.5 * std::numbers::pi + 1e-12, "must be in [0, 90] deg"),
           "largest angle exhaust - face normal [rad; \"60 deg\"]"),
       opt("symmetry", fields::choice_of<Symmetry>(), "mirror pairs through the plane normal to this axis"),
       opt("initial", fields::list(fields::text()), "seed configurations (thruster files), relative to this file"),
       opt("reference", fields::text(), "a reference configuration to compare with, relative to this file"),
       req("demands", fields::map(demands_fields()), "the torque demands"),
       opt("objective", fields::choice_of<Objective>(), "study (eq. 18), fuel or pareto; default study"),
       opt("study_weights", fields::map(study_weights_fields()), "weights of the study objective"),
       opt("constraints", fields::map(design_constraints_fields()), "feasibility"),
       opt("com_aggregate", fields::choice_of<ComAggregate>(), "objective over the CoMs: worst or mean"),
       opt("allocation", fields::choice_of<thrusters::AllocationMethod>(), "allocation method"),
       opt("min_on_time", fields::choice_of<thrusters::MinOnTimePolicy>(), "minimum-on-time policy"),
       opt("optimizer", fields::map(design_optimizer_fields()), "optimiser settings")}};
  return def;
}

Face parse_face(const SpecNode& n) { return n.choice_of<Face>(); }

// `any`, one face, or a list of faces.
std::vector<Face> read_face_choice(const SpecNode& n) {
  if (n.is_scalar()) {
    if (n.text() == "any") return {kAllFaces.begin(), kAllFaces.end()};
    return {parse_face(n)};
  }
  if (!n.is_sequence() || n.size() == 0) n.fail("must be `any`, a face (+x ... -z) or a non-empty list of faces");
  std::vector<Face> out;
  std::set<Face> seen;
  for (const auto& item : n.items()) {
    const Face f = parse_face(item);
    if (!seen.insert(f).second) item.fail("face listed twice");
    out.push_back(f);
  }
  return out;
}

std::string resolve(const std::string& design_file, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return path;
  return (std::filesystem::path(design_file).parent_path() / p).lexically_normal().string();
}

void read_demands(const SpecNode& n, DesignSpec& s) {
  n.allow_keys(demands_fields());
  if (const auto m = n.find("axes_and_diagonals")) s.demands = axes_and_diagonals(m->quantity(dim::torque));
  if (const auto list = n.find("torques")) {
    if (!list->is_sequence() || list->size() == 0) list->fail("must be a non-empty list of torques [Tx, Ty, Tz]");
    for (const auto& t : list->items()) {
      const Eigen::Vector3d v = t.vec3(dim::torque);
      if (!(v.norm() > 0)) t.fail("a demand must not be zero");
      s.demands.push_back(v);
    }
  }
  if (s.demands.empty()) n.fail("give `axes_and_diagonals` (a torque) and/or `torques` (a list)");
}

void read_optimizer(const SpecNode& n, OptimizerSettings& o) {
  n.allow_keys(design_optimizer_fields());
  if (const auto a = n.find("algorithm")) o.algorithm = a->choice({"de", "ga", "sade", "pso", "cmaes", "nsga2"});
  // Their bounds are the declared ones (design_optimizer_fields), enforced where read.
  const auto integer = [&](std::string_view key, auto& out) {
    if (const auto v = n.find(key)) out = static_cast<std::remove_reference_t<decltype(out)>>(v->integer());
  };
  integer("population", o.population);
  integer("generations", o.generations);
  integer("threads", o.threads);
  integer("polish_evaluations", o.polish_evaluations);
  integer("seed", o.seed);
  o.polish = n.boolean_or("polish", o.polish);
}

}  // namespace

const MapDef& design_file_fields() {
  static const MapDef def{"thruster_design_file", "a thruster design file (satlayout thrusters optimize, study)", [] {
                            auto f = thrusters::shared_block_fields();
                            f.push_back(thrusters::thruster_defaults_field(true));
                            f.push_back(req("design", fields::map(design_block_fields()), "what to design"));
                            return f;
                          }()};
  return def;
}

DesignSpec read_design_spec(const SpecNode& file_root) {
  const SpecNode root = file_root.typed(design_file_fields());
  if (!root.is_map()) root.fail("a thruster design file must be a map");
  root.allow_keys(design_file_fields());
  DesignSpec s;
  s.file = root.file();
  s.base = thrusters::read_shared_blocks(root);
  s.thruster_template = thrusters::read_default_thruster(root);

  const auto d = root.at("design");
  d.allow_keys(design_block_fields());
  s.count = static_cast<int>(d.at("thrusters").integer());  // in 1..kMaxThrusters: the declared bound
  if (const auto sym = d.find("symmetry")) {
    s.symmetry = sym->choice_of<Symmetry>();
    if (s.symmetry != Symmetry::none && s.count % 2 != 0)
      sym->fail(fmt::format("mirror pairs need an even design.thrusters (it is {})", s.count));
  }
  const std::vector<Face> all_faces = d.has("faces") ? read_face_choice(d.at("faces"))
                                                     : std::vector<Face>(kAllFaces.begin(), kAllFaces.end());
  if (const auto per = d.find("thruster_faces")) {
    if (d.has("faces")) per->fail("give either `faces` (all thrusters) or `thruster_faces` (one entry each), not both");
    if (!per->is_sequence() || static_cast<int>(per->size()) != s.free_thrusters())
      per->fail(fmt::format("must list {} entries (one per {})", s.free_thrusters(),
                            s.symmetry == Symmetry::none ? "thruster" : "mirror pair"));
    for (const auto& item : per->items()) s.faces.push_back(read_face_choice(item));
  } else {
    s.faces.assign(static_cast<std::size_t>(s.free_thrusters()), all_faces);
  }
  if (const auto m = d.find("edge_margin")) {
    s.edge_margin = m->quantity(dim::length);
    if (!(2 * s.edge_margin < s.base.body_size.minCoeff()))
      m->fail("must be >= 0 and less than half the shortest body edge (m)");
  }
  if (const auto a = d.find("max_exhaust_angle")) s.max_exhaust_angle = a->quantity(dim::angle);
  if (const auto init = d.find("initial")) {
    if (!init->is_sequence()) init->fail("must be a list of thruster configuration files");
    for (const auto& item : init->items()) {
      const std::string path = resolve(s.file, item.string());
      if (!std::filesystem::exists(path)) item.fail(fmt::format("file not found ({})", path));
      s.initial_files.push_back(path);
      s.initial.push_back(thrusters::read_thruster_config_file(path));
      if (static_cast<int>(s.initial.back().thrusters.size()) != s.count)
        item.fail(fmt::format("a seed needs design.thrusters = {} thrusters, this one has {}", s.count,
                              s.initial.back().thrusters.size()));
    }
  }
  if (const auto ref = d.find("reference")) {
    const std::string path = resolve(s.file, ref->string());
    if (!std::filesystem::exists(path)) ref->fail(fmt::format("file not found ({})", path));
    s.reference_file = path;
    s.reference = thrusters::read_thruster_config_file(path);
  }
  read_demands(d.at("demands"), s);
  if (const auto o = d.find("objective")) s.objective = o->choice_of<Objective>();
  if (const auto w = d.find("study_weights")) {
    w->allow_keys(study_weights_fields());
    if (const auto k = w->find("k1")) s.weights.k1 = k->number();
    if (const auto k = w->find("k2")) s.weights.k2 = k->number();
    if (const auto k = w->find("k3")) s.weights.k3 = k->number();
  }
  if (const auto c = d.find("constraints")) {
    c->allow_keys(design_constraints_fields());
    if (c->has("demand_tolerance")) s.constraints.demand_tolerance = c->non_negative("demand_tolerance", dim::torque);
    if (c->has("pointing_budget")) s.constraints.pointing_budget = c->positive("pointing_budget", dim::angle);
    s.constraints.positive_spanning = c->boolean_or("positive_spanning", s.constraints.positive_spanning);
    s.constraints.single_failure_tolerant = c->boolean_or("single_failure_tolerant", s.constraints.single_failure_tolerant);
  }
  if (const auto a = d.find("com_aggregate")) s.com_aggregate = a->choice_of<ComAggregate>();
  if (const auto a = d.find("allocation")) s.allocation = a->choice_of<thrusters::AllocationMethod>();
  if (const auto p = d.find("min_on_time")) s.min_on_time = p->choice_of<thrusters::MinOnTimePolicy>();
  if (const auto o = d.find("optimizer")) read_optimizer(*o, s.optimizer);
  const auto opt = d.find("optimizer");
  const bool algorithm_given = opt && opt->has("algorithm");
  if (s.objective == Objective::pareto && !algorithm_given) s.optimizer.algorithm = "nsga2";
  if (algorithm_given && (s.optimizer.algorithm == "nsga2") != (s.objective == Objective::pareto))
    opt->at("algorithm").fail("nsga2 is the algorithm of the `pareto` objective, and `pareto` needs nsga2");
  check_at_source(root, [&] { validate(s); });
  return s;
}

DesignSpec read_design_spec_file(const std::string& path) { return read_design_spec(load_spec_file(path)); }

}  // namespace satlayout::thruster_design
