#include "satlayout/thruster_design/design_reader.hpp"

#include "satlayout/thrusters/thruster_reader.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <numbers>
#include <set>

namespace satlayout::thruster_design {
namespace {

Face parse_face(const SpecNode& n) {
  const std::string f = n.choice({"+x", "-x", "+y", "-y", "+z", "-z"});
  for (Face face : kAllFaces)
    if (to_string(face) == f) return face;
  n.fail("unknown face");
}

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
  n.allow_keys({"axes_and_diagonals", "torques"});
  if (const auto m = n.find("axes_and_diagonals")) {
    const double mag = m->quantity(dim::torque);
    if (!(mag > 0)) m->fail("must be a positive torque (N*m)");
    s.demands = axes_and_diagonals(mag);
  }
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
  n.allow_keys({"algorithm", "population", "generations", "seed", "threads", "polish", "polish_evaluations"});
  if (const auto a = n.find("algorithm")) o.algorithm = a->choice({"de", "ga", "sade", "pso", "cmaes", "nsga2"});
  auto int_in = [&](std::string_view key, long long lo, long long hi, int& out) {
    if (const auto v = n.find(key)) {
      const long long x = v->integer();
      if (x < lo || x > hi) v->fail(fmt::format("must be an integer in {}..{}", lo, hi));
      out = static_cast<int>(x);
    }
  };
  int_in("population", 5, 100000, o.population);
  int_in("generations", 1, 1000000, o.generations);
  int_in("threads", 1, 256, o.threads);
  int_in("polish_evaluations", 1, 10000000, o.polish_evaluations);
  if (const auto v = n.find("seed")) {
    const long long x = v->integer();
    if (x < 0) v->fail("must be a non-negative integer");
    o.seed = static_cast<std::uint64_t>(x);
  }
  o.polish = n.boolean_or("polish", o.polish);
}

}  // namespace

DesignSpec read_design_spec(const SpecNode& root) {
  if (!root.is_map()) root.fail("a thruster design file must be a map");
  root.allow_keys({"name", "source", "body", "com", "control", "plume_half_angle", "thruster_defaults", "appendages",
                   "design"});
  DesignSpec s;
  s.file = root.file();
  s.base = thrusters::read_shared_blocks(root);
  s.thruster_template = thrusters::read_default_thruster(root);

  const auto d = root.at("design");
  d.allow_keys({"thrusters", "faces", "thruster_faces", "edge_margin", "max_exhaust_angle", "symmetry", "initial",
                "reference", "demands", "objective", "study_weights", "constraints", "com_aggregate", "allocation",
                "min_on_time", "optimizer"});
  {
    const auto c = d.at("thrusters");
    const long long n = c.integer();
    if (n < 1 || n > thrusters::kMaxThrusters) c.fail(fmt::format("must be an integer in 1..{}", thrusters::kMaxThrusters));
    s.count = static_cast<int>(n);
  }
  if (const auto sym = d.find("symmetry")) {
    const std::string v = sym->choice({"none", "x", "y", "z"});
    s.symmetry = v == "x" ? Symmetry::x : v == "y" ? Symmetry::y : v == "z" ? Symmetry::z : Symmetry::none;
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
    if (!(s.edge_margin >= 0 && 2 * s.edge_margin < s.base.body_size.minCoeff()))
      m->fail("must be >= 0 and less than half the shortest body edge (m)");
  }
  if (const auto a = d.find("max_exhaust_angle")) {
    s.max_exhaust_angle = a->quantity(dim::angle);
    if (!(s.max_exhaust_angle >= 0 && s.max_exhaust_angle <= 0.5 * std::numbers::pi + 1e-12))
      a->fail("must be in [0, 90] deg");
  }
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
  if (const auto o = d.find("objective")) {
    const std::string v = o->choice({"study", "fuel", "pareto"});
    s.objective = v == "study" ? Objective::study : v == "fuel" ? Objective::fuel : Objective::pareto;
  }
  if (const auto w = d.find("study_weights")) {
    w->allow_keys({"k1", "k2", "k3"});
    if (const auto k = w->find("k1")) s.weights.k1 = k->number();
    if (const auto k = w->find("k2")) s.weights.k2 = k->number();
    if (const auto k = w->find("k3")) s.weights.k3 = k->number();
  }
  if (const auto c = d.find("constraints")) {
    c->allow_keys({"demand_tolerance", "pointing_budget", "positive_spanning", "single_failure_tolerant"});
    if (c->has("demand_tolerance")) s.constraints.demand_tolerance = c->non_negative("demand_tolerance", dim::torque);
    if (c->has("pointing_budget")) s.constraints.pointing_budget = c->positive("pointing_budget", dim::angle);
    s.constraints.positive_spanning = c->boolean_or("positive_spanning", s.constraints.positive_spanning);
    s.constraints.single_failure_tolerant = c->boolean_or("single_failure_tolerant", s.constraints.single_failure_tolerant);
  }
  if (const auto a = d.find("com_aggregate"))
    s.com_aggregate = a->choice({"worst", "mean"}) == "worst" ? ComAggregate::worst : ComAggregate::mean;
  if (const auto a = d.find("allocation"))
    s.allocation = thrusters::parse_allocation_method(a->choice({"pinv", "redistributed", "lp"}));
  if (const auto p = d.find("min_on_time"))
    s.min_on_time = thrusters::parse_min_on_time_policy(p->choice({"drop", "round_up", "carry", "reallocate"}));
  if (const auto o = d.find("optimizer")) read_optimizer(*o, s.optimizer);
  const auto opt = d.find("optimizer");
  const bool algorithm_given = opt && opt->has("algorithm");
  if (s.objective == Objective::pareto && !algorithm_given) s.optimizer.algorithm = "nsga2";
  if (algorithm_given && (s.optimizer.algorithm == "nsga2") != (s.objective == Objective::pareto))
    opt->at("algorithm").fail("nsga2 is the algorithm of the `pareto` objective, and `pareto` needs nsga2");
  validate(s);
  return s;
}

DesignSpec read_design_spec_file(const std::string& path) { return read_design_spec(load_spec_file(path)); }

}  // namespace satlayout::thruster_design
