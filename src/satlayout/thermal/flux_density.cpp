#include "satlayout/thermal/flux_density.hpp"

#include "satlayout/core/rotation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

namespace satlayout::thermal {
namespace {

using Polygon = std::vector<Eigen::Vector2d>;
constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr double kAngleTolerance = 1e-9;  // [rad]

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Keeps the part of `poly` on the side n·x <= limit (Sutherland–Hodgman).
Polygon clip(const Polygon& poly, const Eigen::Vector2d& n, double limit) {
  Polygon out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& p = poly[i];
    const Eigen::Vector2d& q = poly[(i + 1) % poly.size()];
    const double dp = n.dot(p) - limit, dq = n.dot(q) - limit;
    if (dp <= 0) out.push_back(p);
    if ((dp < 0 && dq > 0) || (dp > 0 && dq < 0)) out.push_back(p + (q - p) * (dp / (dp - dq)));
  }
  return out;
}

// Drops repeated corners (edges shorter than eps) so that every edge has a direction.
Polygon without_short_edges(const Polygon& poly, double eps) {
  Polygon out;
  for (const auto& p : poly)
    if (out.empty() || (p - out.back()).norm() > eps) out.push_back(p);
  while (out.size() > 1 && (out.front() - out.back()).norm() <= eps) out.pop_back();
  return out.size() >= 3 ? out : Polygon{};
}

struct Spread {
  Polygon polygon;
  double density = 0;  // [W/m^2]
  int source = 0;
};

double tolerance(const FluxPanel& panel) { return 1e-9 * std::max(panel.size.norm(), 1e-3); }

std::vector<Spread> spreads(const FluxPanel& panel, const std::vector<FluxSource>& sources) {
  std::vector<Spread> out;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    if (!(sources[i].power > 0)) continue;
    Polygon poly = spread_polygon(panel, sources[i]);
    const double area = polygon_area(poly);
    if (poly.empty() || !(area > 0)) continue;
    out.push_back({std::move(poly), sources[i].power / area, static_cast<int>(i)});
  }
  return out;
}

// The smallest signed distance of p to the polygon's edges (positive inside).
double inside_distance(const Polygon& poly, const Eigen::Vector2d& p) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Eigen::Vector2d e = poly[(k + 1) % poly.size()] - poly[k];
    d = std::min(d, cross(e, p - poly[k]) / e.norm());
  }
  return d;
}

// An open arc of directions [start, start + width) [rad].
struct Arc {
  double start = 0, width = 0;
  double weight = 0;
  int spread = 0;
};

// The directions from p (on the polygon's boundary) that enter the polygon:
// the intersection of the inward half-circles of the edges through p.
std::optional<Arc> entering_arc(const Polygon& poly, const Eigen::Vector2d& p, double eps) {
  std::optional<Arc> arc;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Eigen::Vector2d e = poly[(k + 1) % poly.size()] - poly[k];
    if (std::abs(cross(e, p - poly[k]) / e.norm()) > eps) continue;
    const double start = std::atan2(e.y(), e.x());  // the inside is the half-circle left of e
    if (!arc) {
      arc = Arc{start, std::numbers::pi};
      continue;
    }
    // Intersect [arc.start, +width) with [start, +pi): at most one piece, both widths <= pi.
    double rel = std::remainder(start - arc->start, kTwoPi);  // in [-pi, pi]
    const double lo = std::max(0.0, rel), hi = std::min(arc->width, rel + std::numbers::pi);
    if (hi - lo <= kAngleTolerance) return std::nullopt;
    *arc = Arc{arc->start + lo, hi - lo};
  }
  return arc;
}

// The largest sum of weights of arcs holding one direction (just past an arc's start).
double best_direction(const std::vector<Arc>& arcs, std::vector<int>& holders) {
  double best = 0;
  for (const Arc& at : arcs) {
    double sum = 0;
    std::vector<int> in;
    for (const Arc& a : arcs) {
      const double rel = std::fmod(std::fmod(at.start - a.start, kTwoPi) + kTwoPi, kTwoPi);
      if (rel < a.width - kAngleTolerance || rel > kTwoPi - kAngleTolerance) {
        sum += a.weight;
        in.push_back(a.spread);
      }
    }
    if (sum > best) {
      best = sum;
      holders = std::move(in);
    }
  }
  return best;
}

// The largest density in the regions around point p, and the spreads covering it.
double density_near(const std::vector<Spread>& all, const Eigen::Vector2d& p, double eps, std::vector<int>& holders) {
  double base = 0;
  std::vector<int> inside;
  std::vector<Arc> arcs;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const double d = inside_distance(all[i].polygon, p);
    if (d > eps) {
      base += all[i].density;
      inside.push_back(static_cast<int>(i));
    } else if (d >= -eps) {
      if (auto arc = entering_arc(all[i].polygon, p, eps)) {
        arc->weight = all[i].density;
        arc->spread = static_cast<int>(i);
        arcs.push_back(*arc);
      }
    }
  }
  std::vector<int> around;
  const double extra = best_direction(arcs, around);
  holders = inside;
  holders.insert(holders.end(), around.begin(), around.end());
  return base + extra;
}

// Corners of every spread and the crossings of every pair of edges.
std::vector<Eigen::Vector2d> candidate_points(const std::vector<Spread>& all) {
  std::vector<Eigen::Vector2d> out;
  for (const auto& s : all) out.insert(out.end(), s.polygon.begin(), s.polygon.end());
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t j = i + 1; j < all.size(); ++j) {
      const Polygon& a = all[i].polygon;
      const Polygon& b = all[j].polygon;
      for (std::size_t k = 0; k < a.size(); ++k) {
        const Eigen::Vector2d p = a[k], r = a[(k + 1) % a.size()] - a[k];
        for (std::size_t m = 0; m < b.size(); ++m) {
          const Eigen::Vector2d q = b[m], s = b[(m + 1) % b.size()] - b[m];
          const double denom = cross(r, s);
          if (std::abs(denom) <= 1e-14 * r.norm() * s.norm()) continue;  // parallel: corners cover it
          const double t = cross(q - p, s) / denom, u = cross(q - p, r) / denom;
          if (t >= 0 && t <= 1 && u >= 0 && u <= 1) out.push_back(p + t * r);
        }
      }
    }
  return out;
}

}  // namespace

std::vector<Eigen::Vector2d> spread_polygon(const FluxPanel& panel, const FluxSource& s) {
  const Eigen::Matrix2d rot = rotation_2d(s.angle);
  const Eigen::Vector2d half = s.size / 2 + Eigen::Vector2d::Constant(panel.spreading_radius);
  Polygon poly;
  for (const auto& corner : {Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, -1), Eigen::Vector2d(1, 1),
                             Eigen::Vector2d(-1, 1)})
    poly.push_back(s.center + rot * corner.cwiseProduct(half));
  const Eigen::Vector2d edge = panel.size / 2;
  poly = clip(poly, Eigen::Vector2d::UnitX(), edge.x());
  if (!poly.empty()) poly = clip(poly, -Eigen::Vector2d::UnitX(), edge.x());
  if (!poly.empty()) poly = clip(poly, Eigen::Vector2d::UnitY(), edge.y());
  if (!poly.empty()) poly = clip(poly, -Eigen::Vector2d::UnitY(), edge.y());
  return without_short_edges(poly, tolerance(panel));
}

double polygon_area(const std::vector<Eigen::Vector2d>& polygon) {
  double twice = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) twice += cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  return twice / 2;
}

double footprint_flux_density(const FluxSource& s) { return s.power / s.size.prod(); }

double flux_density_at(const FluxPanel& panel, const std::vector<FluxSource>& sources, const Eigen::Vector2d& point) {
  const double eps = tolerance(panel);
  double q = 0;
  for (const auto& s : spreads(panel, sources))
    if (inside_distance(s.polygon, point) >= -eps) q += s.density;
  return q;
}

FluxPeak max_flux_density(const FluxPanel& panel, const std::vector<FluxSource>& sources) {
  const auto all = spreads(panel, sources);
  const double eps = tolerance(panel);
  FluxPeak peak;
  for (const auto& p : candidate_points(all)) {
    std::vector<int> holders;
    const double q = density_near(all, p, eps, holders);
    if (q > peak.density) {
      peak.density = q;
      peak.where = p;
      peak.sources.clear();
      for (const int h : holders) peak.sources.push_back(all[h].source);
    }
  }
  std::sort(peak.sources.begin(), peak.sources.end());
  return peak;
}

}  // namespace satlayout::thermal
