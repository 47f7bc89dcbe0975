#include "layout_family.hpp"

#include "satlayout/layout/layout_verifier.hpp"
#include "satlayout/layout/optimizer_settings.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace satlayout::layout_family {
namespace {

using namespace satlayout::layout;
constexpr double kPi = std::numbers::pi;

// splitmix64: the same stream on every platform (std distributions are not).
// The key is mixed first: a state of key * golden would make the streams of
// neighbouring keys copies shifted by one draw (seeds 2 and 3 gave the same
// instance).
class Stream {
 public:
  explicit Stream(std::uint64_t key) : state_(mix(key + 0x1234567ull)) {}
  std::uint64_t next() { return mix(state_ += 0x9E3779B97F4A7C15ull); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53; }
  bool chance(double p) { return uniform(0, 1) < p; }

 private:
  static std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::uint64_t state_;
};

// A part as placed in the known packing, before the shrink.
struct PlacedPart {
  bool cylinder = false;
  double a = 0, b = 0;  // box sides along its own x, y [m]; cylinder: a = radius
  double x = 0, y = 0, angle = 0;
  bool steps90 = false;
  double area() const { return cylinder ? kPi * a * a : a * b; }
};

// Largest box with one side along the bisector in the annular sector
// r1 <= r <= r2, |theta| <= half: inner side at distance d, half-width
// w = d tan(half), outer corners on r2.
PlacedPart box_in_sector(double r1, double r2, double mid, double half) {
  PlacedPart best;
  double best_area = -1;
  const double d_hi = r2 * std::cos(half), d_lo = std::max(r1, 1e-6);
  for (int k = 0; k <= 400 && d_hi > d_lo; ++k) {
    const double d = d_lo + (d_hi - d_lo) * k / 400.0;
    const double w = d * std::tan(half);
    if (w >= r2) continue;
    const double outer = std::sqrt(r2 * r2 - w * w);
    const double len = outer - d;
    if (len <= 0) continue;
    // Aspect at most 1:6: cut the longer side.
    const double radial = std::min(len, 6 * 2 * w), tangential = std::min(2 * w, 6 * len);
    if (radial * tangential > best_area) {
      best_area = radial * tangential;
      const double c = d + 0.5 * radial;
      best.a = radial;
      best.b = tangential;
      best.x = c * std::cos(mid);
      best.y = c * std::sin(mid);
      best.angle = mid;
    }
  }
  return best;
}

// Largest circle in the same sector: centre at distance c on the bisector.
PlacedPart circle_in_sector(double r1, double r2, double mid, double half) {
  PlacedPart best;
  best.cylinder = true;
  for (int k = 0; k <= 400; ++k) {
    const double c = r1 + (r2 - r1) * k / 400.0;
    const double rho = std::min({c * std::sin(std::min(half, kPi / 2)), c - r1, r2 - c});
    if (rho > best.a) {
      best.a = rho;
      best.x = c * std::cos(mid);
      best.y = c * std::sin(mid);
    }
  }
  return best;
}

// One face of the round plate with `count` parts.
std::vector<PlacedPart> pack_disc(Stream& s, int count, double R, double p_cylinder) {
  std::vector<PlacedPart> parts;
  const double cell = kPi * R * R / count;  // mean cell area
  const double r0 = std::min(0.6 * R, std::sqrt(cell / kPi) * s.uniform(0.8, 1.6));
  PlacedPart centre;
  // A central cylinder fills its disc; a box only 2/pi of it.
  if (!s.chance(p_cylinder)) {
    centre.cylinder = true;
    centre.a = r0;
  } else {
    centre.a = centre.b = std::sqrt(2.0) * r0;
    centre.angle = s.uniform(0, kPi / 2);
  }
  parts.push_back(centre);
  const int rest = count - 1;
  const double width = std::sqrt(kPi * (R * R - r0 * r0) / rest);
  int rings = std::max(1, static_cast<int>(std::lround((R - r0) / width)));
  while (rings > 1 && rest < 4 * rings) --rings;
  // Ring edges: equal widths, jittered.
  std::vector<double> edge{r0};
  for (int j = 1; j < rings; ++j) edge.push_back(r0 + (R - r0) * (j + s.uniform(-0.2, 0.2)) / rings);
  edge.push_back(R);
  // Cells per ring in proportion to the ring's area, at least 4.
  std::vector<int> cells(rings, 4);
  int left = rest - 4 * rings;
  std::vector<double> area(rings);
  for (int j = 0; j < rings; ++j) area[j] = edge[j + 1] * edge[j + 1] - edge[j] * edge[j];
  for (; left > 0; --left) {
    int pick = 0;
    double worst = -1;
    for (int j = 0; j < rings; ++j)
      if (area[j] / cells[j] > worst) worst = area[j] / cells[j], pick = j;
    ++cells[pick];
  }
  for (int j = 0; j < rings; ++j) {
    std::vector<double> w(cells[j]);
    double sum = 0;
    for (double& v : w) sum += (v = s.uniform(0.7, 1.3));
    double theta = s.uniform(0, 2 * kPi);
    for (double v : w) {
      const double span = 2 * kPi * v / sum;
      const double mid = theta + 0.5 * span, half = 0.5 * span;
      parts.push_back(s.chance(p_cylinder) ? circle_in_sector(edge[j], edge[j + 1], mid, half)
                                           : box_in_sector(edge[j], edge[j + 1], mid, half));
      theta += span;
    }
  }
  return parts;
}

struct Cell {
  double x0, y0, x1, y1;
  double w() const { return x1 - x0; }
  double h() const { return y1 - y0; }
};

// The deck cut by guillotine cuts into `count` cells (largest cell first).
std::vector<Cell> guillotine(Stream& s, double W, double H, int count) {
  std::vector<Cell> cells{{-W / 2, -H / 2, W / 2, H / 2}};
  while (static_cast<int>(cells.size()) < count) {
    const auto it = std::max_element(cells.begin(), cells.end(),
                                     [](const Cell& a, const Cell& b) { return a.w() * a.h() < b.w() * b.h(); });
    Cell c = *it;
    const double t = s.chance(0.2) ? s.uniform(0.15, 0.3) : s.uniform(0.3, 0.7);
    Cell d = c;
    if (c.w() >= c.h()) {
      c.x1 = d.x0 = c.x0 + t * c.w();
    } else {
      c.y1 = d.y0 = c.y0 + t * c.h();
    }
    *it = c;
    cells.push_back(d);
  }
  return cells;
}

double footprint_area(const Footprint& f) {
  if (const auto* c = std::get_if<Circle>(&f)) return kPi * c->radius * c->radius;
  const auto& r = std::get<Rect>(f);
  return 4 * r.half_size.x() * r.half_size.y();
}

Component make_component(Stream& s, const PlacedPart& p, std::size_t domain, int index) {
  Component c;
  c.name = fmt::format("P{}", index + 1);
  c.domain = domain;
  const double density = s.uniform(300, 1500);  // [kg/m^3]
  if (p.cylinder) {
    c.shape = ComponentShape::cylinder;
    c.radius = p.a;
    c.height = s.uniform(0.1, 0.3);
    c.mass = density * kPi * p.a * p.a * c.height;
  } else {
    c.shape = ComponentShape::box;
    c.size = Eigen::Vector3d(p.a, p.b, s.uniform(0.1, 0.35));
    c.mass = density * c.size.prod();
    c.rotation = p.steps90 ? RotationMode::steps90 : RotationMode::free;
  }
  return c;
}

// The CoM box: centred on the known packing's CoM rounded to the millimetre.
void add_com_box(LayoutSpec& spec, const Pose& known) {
  const VerificationReport report = verify_layout(spec, known);
  const Eigen::Vector3d com = report.mass_properties.com_B;
  spec.com.enabled = true;
  spec.com.expected = Eigen::Vector2d(std::round(com.x() * 1000) / 1000, std::round(com.y() * 1000) / 1000);
  spec.com.tolerance = Eigen::Vector2d(0.003, 0.003);
}

// The parts of a packing, each with the index of its domain.
using Placed = std::vector<std::pair<PlacedPart, std::size_t>>;

// Round plate: both faces cut into a central disc and rings of sectors.
// Returns the available area.
double plate_packing(LayoutSpec& spec, Placed& placed, int n, Stream& s, double p_cylinder) {
  const double R = 0.5;
  double available = 0;
  for (int f = 0; f < 2; ++f) {
    Domain d;
    d.face = f == 0 ? "top" : "bottom";
    d.outline = Circle{Eigen::Vector2d::Zero(), R};
    d.z_B = 0;
    d.normal_sign = f == 0 ? +1 : -1;
    spec.domains.push_back(d);
    available += kPi * R * R;
    const int count = f == 0 ? n / 2 : n - n / 2;
    for (const auto& p : pack_disc(s, count, R, p_cylinder)) placed.emplace_back(p, f);
  }
  spec.objective = Objective{0, 1};
  return available;
}

// Keep-outs of a deck: the squarest cells among the largest, the first a
// circle. Marks them in is_keep_out.
void place_keep_outs(Domain& d, const std::vector<Cell>& cells, int keep_outs, std::vector<bool>& is_keep_out) {
  std::vector<std::size_t> order(cells.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  auto squareness = [&](std::size_t k) {
    const Cell& c = cells[k];
    return std::min(c.w(), c.h()) / std::max(c.w(), c.h()) * c.w() * c.h();
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return squareness(a) > squareness(b); });
  for (int k = 0; k < keep_outs; ++k) {
    const Cell& c = cells[order[k]];
    is_keep_out[order[k]] = true;
    const Eigen::Vector2d centre(0.5 * (c.x0 + c.x1), 0.5 * (c.y0 + c.y1));
    if (k == 0)
      d.keep_outs.push_back(Circle{centre, 0.5 * std::min(c.w(), c.h())});
    else
      d.keep_outs.push_back(Rect{centre, Eigen::Vector2d(0.5 * c.w(), 0.5 * c.h()), 0});
  }
}

// The largest cylinder (a squarish cell, by chance) or box of aspect at most
// 1:6 in a cell; a quarter-turn box lies at 0 or 90 deg.
PlacedPart part_in_cell(const Cell& c, Stream& s, double p_cylinder) {
  PlacedPart p;
  p.x = 0.5 * (c.x0 + c.x1);
  p.y = 0.5 * (c.y0 + c.y1);
  const double lo = std::min(c.w(), c.h()), hi = std::max(c.w(), c.h());
  if (hi < 1.5 * lo && s.chance(p_cylinder)) {
    p.cylinder = true;
    p.a = 0.5 * lo;
    return p;
  }
  const double along = std::min(hi, 6 * lo);
  const bool wide = c.w() >= c.h();
  p.steps90 = s.chance(0.5);
  const bool turned = s.chance(0.5);
  const double sx = wide ? along : lo, sy = wide ? lo : along;
  p.a = turned ? sy : sx;
  p.b = turned ? sx : sy;
  p.angle = turned ? kPi / 2 : 0;
  return p;
}

// Rectangular deck: guillotine cells, keep-outs, a tank below. Returns the
// available area.
double deck_packing(LayoutSpec& spec, Placed& placed, int n, Stream& s, double p_cylinder) {
  const double W = s.uniform(1.0, 1.6), H = s.uniform(0.8, 1.2);
  const int keep_outs = n >= 40 ? 2 : 1;
  std::vector<Cell> cells = guillotine(s, W, H, n + keep_outs);
  Domain d;
  d.face = "deck";
  d.outline = Rect{Eigen::Vector2d::Zero(), Eigen::Vector2d(W / 2, H / 2), 0};
  d.z_B = 0.9;
  d.normal_sign = +1;
  std::vector<bool> is_keep_out(cells.size(), false);
  place_keep_outs(d, cells, keep_outs, is_keep_out);
  double available = W * H;
  for (const auto& k : d.keep_outs) available -= footprint_area(k);
  spec.domains.push_back(d);
  for (std::size_t k = 0; k < cells.size(); ++k)
    if (!is_keep_out[k]) placed.emplace_back(part_in_cell(cells[k], s, p_cylinder), 0);
  Part tank;  // the propellant tank below the deck, a point mass
  tank.name = "tank";
  tank.mass = 150;
  tank.position_B = Eigen::Vector3d(0, 0, 0.3);
  spec.fixed_parts.push_back(tank);
  spec.objective = Objective{1, 0};
  return available;
}

FamilyInstance build(FamilyShape shape, int n, double fill, std::uint64_t seed, Stream& s, double p_cylinder) {
  FamilyInstance inst;
  inst.shape = shape;
  inst.n = n;
  inst.seed = seed;
  Placed placed;
  LayoutSpec& spec = inst.spec;
  const double available = shape == FamilyShape::circ ? plate_packing(spec, placed, n, s, p_cylinder)
                                                      : deck_packing(spec, placed, n, s, p_cylinder);
  spec.description =
      shape == FamilyShape::circ
          ? fmt::format("benchmark family: round plate, both faces, N = {}, fill {:.2f}, seed {}", n, fill, seed)
          : fmt::format("benchmark family: rectangular deck with keep-outs, N = {}, fill {:.2f}, seed {}", n, fill, seed);
  double area = 0;
  for (const auto& [p, dom] : placed) {
    if (!(p.a > 0) || (!p.cylinder && !(p.b > 0))) return inst;  // a cell too thin for a box: try again
    area += p.area();
  }
  inst.max_fill = area / available;
  if (inst.max_fill < fill / 0.98) return inst;  // the caller tries again
  // One shrink factor for every part's sides (area ~ factor^2).
  const double shrink = std::sqrt(fill / inst.max_fill);
  inst.fill = 0;
  for (std::size_t i = 0; i < placed.size(); ++i) {
    PlacedPart p = placed[i].first;
    p.a *= shrink;
    p.b *= shrink;
    inst.fill += p.area() / available;
    spec.components.push_back(make_component(s, p, placed[i].second, static_cast<int>(i)));
    inst.known.insert(inst.known.end(), {p.x, p.y, p.angle});
  }
  add_com_box(spec, inst.known);
  spec.tolerance = 1e-6;
  inst.name = fmt::format("{}-n{:03d}-f{:.2f}-s{}", family_shape_name(shape), n, fill, seed);
  return inst;
}

std::string number(double v) { return fmt::format("{:.17g}", v); }

std::string footprint_yaml(const Footprint& f) {
  if (const auto* c = std::get_if<Circle>(&f))
    return fmt::format("{{shape: circle, radius: {}, center: [{}, {}]}}", number(c->radius), number(c->center.x()),
                       number(c->center.y()));
  const auto& r = std::get<Rect>(f);
  return fmt::format("{{shape: rectangle, size: [{}, {}], center: [{}, {}], rotation_deg: {}}}",
                     number(2 * r.half_size.x()), number(2 * r.half_size.y()), number(r.center.x()),
                     number(r.center.y()), number(r.angle * 180 / kPi));
}

}  // namespace

const char* family_shape_name(FamilyShape shape) { return shape == FamilyShape::circ ? "circ" : "rect"; }

FamilyInstance make_family_instance(FamilyShape shape, int n, double fill, std::uint64_t seed) {
  if (n < 10 || n > 320) throw std::invalid_argument(fmt::format("family: N = {} outside [10, 320]", n));
  if (!(fill >= 0.3 && fill <= 0.8)) throw std::invalid_argument(fmt::format("family: fill {} outside [0.3, 0.8]", fill));
  // One stream per (shape, N, fill, seed); fewer cylinders on later attempts
  // (a cylinder fills at most pi/4 of a square cell).
  Stream s(seed ^ (static_cast<std::uint64_t>(n) << 32) ^ (static_cast<std::uint64_t>(std::lround(fill * 1000)) << 48) ^
           (shape == FamilyShape::rect ? 0xABCDEFull : 0));
  double best = 0;
  for (int attempt = 0; attempt < 200; ++attempt) {
    const double p_cylinder = std::max(0.0, 0.3 - 0.01 * attempt);
    FamilyInstance inst = build(shape, n, fill, seed, s, p_cylinder);
    if (!inst.spec.components.empty()) return inst;
    best = std::max(best, inst.max_fill);
  }
  throw std::invalid_argument(
      fmt::format("family: {} N = {}: no cell packing reaches fill {} (best {:.3f})", family_shape_name(shape), n, fill, best));
}

std::string layout_spec_yaml(const LayoutSpec& spec) {
  std::string y = fmt::format("# Generated by tools/layout_family (built from a known feasible packing).\ndescription: \"{}\"\ndomains:\n", spec.description);
  for (const auto& d : spec.domains) {
    y += fmt::format("  - face: {}\n    z: {}\n    side: {}\n    outline: {}\n", d.face, number(d.z_B),
                     d.normal_sign > 0 ? "above" : "below", footprint_yaml(d.outline));
    if (!d.keep_outs.empty()) {
      y += "    keep_outs:\n";
      for (const auto& k : d.keep_outs) y += "      - " + footprint_yaml(k) + "\n";
    }
  }
  y += "components:\n";
  for (const auto& c : spec.components) {
    const std::string& face = spec.domains.at(c.domain).face;
    if (c.shape == ComponentShape::box)
      y += fmt::format("  - {{name: {}, shape: box, size: [{}, {}, {}], mass: {}, face: {}, rotation: {}}}\n", c.name,
                       number(c.size.x()), number(c.size.y()), number(c.size.z()), number(c.mass), face,
                       enum_name(c.rotation));
    else
      y += fmt::format("  - {{name: {}, shape: cylinder, radius: {}, height: {}, mass: {}, face: {}}}\n", c.name,
                       number(c.radius), number(c.height), number(c.mass), face);
  }
  if (!spec.fixed_parts.empty()) {
    y += "fixed_parts:\n";
    for (const auto& p : spec.fixed_parts)
      y += fmt::format("  - {{name: {}, shape: point, mass: {}, position: [{}, {}, {}]}}\n", p.name, number(p.mass),
                       number(p.position_B.x()), number(p.position_B.y()), number(p.position_B.z()));
  }
  if (spec.com.enabled)
    y += fmt::format("constraints:\n  com: {{expected: [{}, {}], tolerance: [{}, {}]}}\n", number(spec.com.expected.x()),
                     number(spec.com.expected.y()), number(spec.com.tolerance.x()), number(spec.com.tolerance.y()));
  y += fmt::format("objective: {}\n", spec.objective.w_moments > 0 ? "moments" : "products");
  y += fmt::format("optimizer:\n  seed: {}\n  tolerance: {}\n", OptimizerSettings{}.seed, number(spec.tolerance));
  return y;
}

std::string known_pose_text(const FamilyInstance& instance) {
  std::string t = "# name x [m] y [m] angle [rad] of the known feasible packing\n";
  for (std::size_t i = 0; i < instance.spec.components.size(); ++i)
    t += fmt::format("{} {} {} {}\n", instance.spec.components[i].name, number(instance.known[3 * i]),
                     number(instance.known[3 * i + 1]), number(instance.known[3 * i + 2]));
  return t;
}

}  // namespace satlayout::layout_family
