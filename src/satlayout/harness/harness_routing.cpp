#include "satlayout/harness/harness_routing.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace satlayout::harness {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double sign(double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }

// A route through given portals, as affine maps of each crossing parameter:
// on the face the run arrives from (entry) and on the face it goes on (exit).
struct Chain {
  std::vector<int> face;  // face[j]: the face of leg j (k + 1 legs)
  std::vector<const Portal*> portal;
  std::vector<Eigen::Vector2d> entry0, entry1, exit0, exit1;  // entry(t) = entry0 + t entry1 on face[j], ...
  Eigen::Vector2d from_local, to_local;
  double from_height = 0, to_height = 0;

  int crossings() const { return static_cast<int>(portal.size()); }
  // The start and end of leg j (face coordinates of face[j]).
  Eigen::Vector2d leg_start(int j, const std::vector<double>& t) const {
    return j == 0 ? from_local : Eigen::Vector2d(exit0[j - 1] + t[j - 1] * exit1[j - 1]);
  }
  Eigen::Vector2d leg_end(int j, const std::vector<double>& t) const {
    return j == crossings() ? to_local : Eigen::Vector2d(entry0[j] + t[j] * entry1[j]);
  }
};

Chain make_chain(const HarnessGeometry& g, const ConnectorPoint& from, const ConnectorPoint& to,
                 const std::vector<int>& portals) {
  Chain c;
  c.face.push_back(from.face);
  for (const int p : portals) {
    if (p < 0 || p >= static_cast<int>(g.portals.size()))
      throw HarnessRoutingError(fmt::format("harness route: portal index {} out of range", p));
    const Portal& portal = g.portals[p];
    const int here = c.face.back();
    if (!portal.touches(here))
      throw HarnessRoutingError(fmt::format("harness route: portal {} does not touch face {}", portal.name,
                                            g.faces[here].name));
    const int next = portal.other(here);
    const RoutingFace &fh = g.faces[here], &fn = g.faces[next];
    c.portal.push_back(&portal);
    c.entry0.push_back(fh.local(portal.at(here, 0)));
    c.entry1.push_back(fh.local(portal.at(here, 1)) - c.entry0.back());
    c.exit0.push_back(fn.local(portal.at(next, 0)));
    c.exit1.push_back(fn.local(portal.at(next, 1)) - c.exit0.back());
    c.face.push_back(next);
  }
  if (c.face.back() != to.face)
    throw HarnessRoutingError(fmt::format("harness route: the portals end on face {}, the connector is on face {}",
                                          g.faces[c.face.back()].name, g.faces[to.face].name));
  c.from_local = g.faces[from.face].local(from.point_B);
  c.to_local = g.faces[to.face].local(to.point_B);
  c.from_height = g.faces[from.face].height(from.point_B);
  c.to_height = g.faces[to.face].height(to.point_B);
  return c;
}

double manhattan(const Eigen::Vector2d& d) { return std::abs(d.x()) + std::abs(d.y()); }

void add_unique(std::vector<double>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end(), [](double a, double b) { return std::abs(a - b) <= 1e-12; }), v.end());
}

// What pins a candidate crossing: a constant (a portal's end), a connector's
// coordinate, or the point of another candidate; and, from that, its
// derivative in both connector points (the crossing moves with what pins it).
constexpr int kConstant = -1, kFrom = -2, kTo = -3;
struct Candidate {
  double t = 0;
  Eigen::Vector3d d_from = Eigen::Vector3d::Zero(), d_to = Eigen::Vector3d::Zero();
};
struct FacePoint {
  Eigen::Vector2d local;
  int pin = kConstant;  // kFrom, kTo, kConstant, or the list index of the portal whose candidate it is
  int candidate = -1;
};

std::vector<double> parameters(const std::vector<Candidate>& c) {
  std::vector<double> t;
  for (const auto& x : c) t.push_back(x.t);
  return t;
}

// The candidate crossing parameters of each of `portals` (see the header),
// from the connectors and the portals' ends, propagated `rounds` times; in
// the order found (an index stays valid), without repeats.
std::vector<std::vector<Candidate>> candidate_parameters(const HarnessGeometry& g, const ConnectorPoint& from,
                                                         const ConnectorPoint& to, const std::vector<int>& portals,
                                                         int rounds) {
  std::vector<std::vector<FacePoint>> points(g.faces.size());
  points[from.face].push_back({g.faces[from.face].local(from.point_B), kFrom});
  points[to.face].push_back({g.faces[to.face].local(to.point_B), kTo});
  const auto add_points = [&](int k, int candidate, double t) {
    const Portal& p = g.portals[portals[k]];
    for (const int f : {p.face_a, p.face_b}) points[f].push_back({g.faces[f].local(p.at(f, t)), k, candidate});
  };
  std::vector<std::vector<Candidate>> out(portals.size(), std::vector<Candidate>{{0.0}, {1.0}});
  for (std::size_t k = 0; k < portals.size(); ++k) add_points(static_cast<int>(k), -1, 0), add_points(static_cast<int>(k), -1, 1);
  std::vector<std::size_t> spread(portals.size(), 2);  // out[k][0, spread_k) are points already
  for (int round = 0; round < rounds; ++round) {
    for (std::size_t k = 0; k < portals.size(); ++k) {
      const Portal& p = g.portals[portals[k]];
      for (const int f : {p.face_a, p.face_b}) {
        const RoutingFace& face = g.faces[f];
        const Eigen::Vector2d p0 = face.local(p.at(f, 0)), d = face.local(p.at(f, 1)) - p0;
        for (const auto& q : points[f])
          for (int axis = 0; axis < 2; ++axis) {
            if (std::abs(d[axis]) <= 1e-12 || q.pin == static_cast<int>(k)) continue;
            const double t = (q.local[axis] - p0[axis]) / d[axis];
            if (!(t > 0 && t < 1)) continue;
            if (std::any_of(out[k].begin(), out[k].end(), [&](const Candidate& c) { return std::abs(c.t - t) <= 1e-12; }))
              continue;
            Candidate c{t};
            const Eigen::Vector3d e = axis == 0 ? face.u_B : face.v_B;
            if (q.pin == kFrom) c.d_from = e / d[axis];
            if (q.pin == kTo) c.d_to = e / d[axis];
            if (q.pin >= 0 && q.candidate >= 0) {  // moves with the candidate it was projected from
              const Portal& src = g.portals[portals[q.pin]];
              const double rate = (face.local(src.at(f, 1)) - face.local(src.at(f, 0)))[axis] / d[axis];
              c.d_from = rate * out[q.pin][q.candidate].d_from;
              c.d_to = rate * out[q.pin][q.candidate].d_to;
            }
            out[k].push_back(c);
          }
      }
    }
    if (round + 1 == rounds) break;
    for (std::size_t k = 0; k < portals.size(); ++k) {
      for (std::size_t m = spread[k]; m < out[k].size(); ++m) add_points(static_cast<int>(k), static_cast<int>(m), out[k][m].t);
      spread[k] = out[k].size();
    }
  }
  return out;
}

// The exact shortest crossings of a chain over the candidates (dynamic programme).
std::vector<int> best_crossings(const Chain& c, const std::vector<std::vector<double>>& candidates, double* length) {
  const int k = c.crossings();
  const double drops = std::abs(c.from_height) + std::abs(c.to_height);
  if (k == 0) {
    *length = drops + manhattan(c.from_local - c.to_local);
    return {};
  }
  std::vector<std::vector<double>> best(k);
  std::vector<std::vector<int>> back(k);
  for (int j = 0; j < k; ++j) {
    const auto& cand = candidates[j];
    best[j].assign(cand.size(), kInf);
    back[j].assign(cand.size(), -1);
    for (std::size_t m = 0; m < cand.size(); ++m) {
      const Eigen::Vector2d end = c.entry0[j] + cand[m] * c.entry1[j];
      const double crossing = c.portal[j]->crossing_length(cand[m]);
      if (j == 0) {
        best[0][m] = manhattan(c.from_local - end) + crossing;
        continue;
      }
      for (std::size_t q = 0; q < candidates[j - 1].size(); ++q) {
        const Eigen::Vector2d start = c.exit0[j - 1] + candidates[j - 1][q] * c.exit1[j - 1];
        const double v = best[j - 1][q] + manhattan(start - end) + crossing;
        if (v < best[j][m]) best[j][m] = v, back[j][m] = static_cast<int>(q);
      }
    }
  }
  double total = kInf;
  int at = -1;
  for (std::size_t q = 0; q < candidates[k - 1].size(); ++q) {
    const Eigen::Vector2d start = c.exit0[k - 1] + candidates[k - 1][q] * c.exit1[k - 1];
    const double v = best[k - 1][q] + manhattan(start - c.to_local);
    if (v < total) total = v, at = static_cast<int>(q);
  }
  std::vector<int> chosen(k);
  for (int j = k - 1; j >= 0; --j) {
    chosen[j] = at;
    at = back[j][at];
  }
  *length = total + drops;
  return chosen;
}

// ∂/∂p of |height| + |Δu| + |Δv| of a point p on `face` with Δ = local(p) − other.
Eigen::Vector3d end_slope(const RoutingFace& face, double height, const Eigen::Vector2d& delta,
                          double (*slope)(double, double), double smoothing) {
  return slope(height, smoothing) * face.u_B.cross(face.v_B) + slope(delta.x(), smoothing) * face.u_B +
         slope(delta.y(), smoothing) * face.v_B;
}

}  // namespace

namespace {

double smooth_abs(double x, double d) { return std::sqrt(x * x + d * d) - d; }
double smooth_slope(double x, double d) { return x / std::sqrt(x * x + d * d); }
double smooth_curvature(double x, double d) {
  const double r = x * x + d * d;
  return d * d / (r * std::sqrt(r));
}

double smooth_total(const Chain& c, const std::vector<double>& t, double d) {
  double sum = smooth_abs(c.from_height, d) + smooth_abs(c.to_height, d);
  for (int j = 0; j <= c.crossings(); ++j) {
    const Eigen::Vector2d delta = c.leg_start(j, t) - c.leg_end(j, t);
    sum += smooth_abs(delta.x(), d) + smooth_abs(delta.y(), d);
  }
  for (int j = 0; j < c.crossings(); ++j) sum += c.portal[j]->crossing_length(t[j]);
  return sum;
}

// The slope and curvature of the smooth length in t_j (its two legs and its crossing).
void coordinate_terms(const Chain& c, const std::vector<double>& t, int j, double d, double& slope, double& curv) {
  slope = curv = 0;
  const Eigen::Vector2d before = c.leg_start(j, t) - c.leg_end(j, t), after = c.leg_start(j + 1, t) - c.leg_end(j + 1, t);
  for (int a = 0; a < 2; ++a) {
    slope += -smooth_slope(before[a], d) * c.entry1[j][a] + smooth_slope(after[a], d) * c.exit1[j][a];
    curv += smooth_curvature(before[a], d) * c.entry1[j][a] * c.entry1[j][a] +
            smooth_curvature(after[a], d) * c.exit1[j][a] * c.exit1[j][a];
  }
  const Portal& p = *c.portal[j];
  const Eigen::Vector3d w0 = p.a0_B - p.b0_B, w1 = (p.a1_B - p.a0_B) - (p.b1_B - p.b0_B);
  const Eigen::Vector3d w = w0 + t[j] * w1;
  if (const double n = w.norm(); n > 1e-15) {
    slope += w.dot(w1) / n;
    curv += (w1.squaredNorm() - std::pow(w.dot(w1) / n, 2)) / n;
  }
}

// Minimises the smooth length over t_j in [0, 1] (safeguarded Newton on its slope).
void minimise_coordinate(const Chain& c, std::vector<double>& t, int j, double d) {
  double slope = 0, curv = 0;
  t[j] = 0;
  coordinate_terms(c, t, j, d, slope, curv);
  if (slope >= 0) return;
  t[j] = 1;
  coordinate_terms(c, t, j, d, slope, curv);
  if (slope <= 0) return;
  double lo = 0, hi = 1, x = 0.5;
  for (int it = 0; it < 200 && hi - lo > 1e-16; ++it) {
    t[j] = x;
    coordinate_terms(c, t, j, d, slope, curv);
    (slope > 0 ? hi : lo) = x;
    if (slope == 0) break;
    double next = curv > 0 ? x - slope / curv : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) <= 1e-16) break;
    x = next;
  }
  t[j] = x;
}

RouteLength finish(const HarnessGeometry& g, const Chain& c, std::vector<double> t, double length, double smoothing) {
  RouteLength out;
  out.length = length;
  const int k = c.crossings();
  out.d_from = end_slope(g.faces[c.face.front()], c.from_height, c.from_local - c.leg_end(0, t), smooth_slope, smoothing);
  out.d_to = end_slope(g.faces[c.face.back()], c.to_height, c.to_local - c.leg_start(k, t), smooth_slope, smoothing);
  out.crossing = std::move(t);
  return out;
}

// d|a(t) − b(t)|/dt of a portal's crossing.
double crossing_slope(const Portal& p, double t) {
  const Eigen::Vector3d w1 = (p.a1_B - p.a0_B) - (p.b1_B - p.b0_B);
  const Eigen::Vector3d w = p.a0_B - p.b0_B + t * w1;
  const double n = w.norm();
  return n > 1e-15 ? w.dot(w1) / n : 0.0;
}

// The derivative of the exact length in both connectors, each crossing
// moving with what pins it (a.e. the gradient: the chosen crossings stay
// a shortest run near a point where the length is differentiable).
void exact_slopes(const HarnessGeometry& g, const Chain& c, const std::vector<double>& t,
                  const std::vector<const Candidate*>& chosen, RouteLength& out) {
  const int k = c.crossings();
  const RoutingFace &f0 = g.faces[c.face.front()], &fk = g.faces[c.face.back()];
  const auto tied = [](double x) { return std::abs(x) <= 1e-12 ? 0.0 : sign(x); };
  out.d_from = tied(c.from_height) * f0.u_B.cross(f0.v_B);
  out.d_to = tied(c.to_height) * fk.u_B.cross(fk.v_B);
  for (int j = 0; j <= k; ++j) {
    const Eigen::Vector2d r = c.leg_start(j, t) - c.leg_end(j, t);
    for (int axis = 0; axis < 2; ++axis) {
      const double s = tied(r[axis]);
      if (s == 0) continue;  // a tie the crossing keeps: no change along it
      if (j == 0) {
        out.d_from += s * (axis == 0 ? f0.u_B : f0.v_B);
      } else {
        out.d_from += s * c.exit1[j - 1][axis] * chosen[j - 1]->d_from;
        out.d_to += s * c.exit1[j - 1][axis] * chosen[j - 1]->d_to;
      }
      if (j == k) {
        out.d_to -= s * (axis == 0 ? fk.u_B : fk.v_B);
      } else {
        out.d_from -= s * c.entry1[j][axis] * chosen[j]->d_from;
        out.d_to -= s * c.entry1[j][axis] * chosen[j]->d_to;
      }
    }
  }
  for (int j = 0; j < k; ++j) {
    const double slope = crossing_slope(*c.portal[j], t[j]);
    out.d_from += slope * chosen[j]->d_from;
    out.d_to += slope * chosen[j]->d_to;
  }
}

void check_connector(const HarnessGeometry& g, const ConnectorPoint& p, const char* which) {
  if (p.face < 0 || p.face >= static_cast<int>(g.faces.size()))
    throw HarnessRoutingError(fmt::format("harness route: the {} connector's face {} is not a face", which, p.face));
}

std::vector<std::vector<Candidate>> chain_candidates(const HarnessGeometry& g, const ConnectorPoint& from,
                                                     const ConnectorPoint& to, const std::vector<int>& portals) {
  return candidate_parameters(g, from, to, portals, std::max<int>(1, static_cast<int>(portals.size())));
}

std::vector<std::vector<double>> all_parameters(const std::vector<std::vector<Candidate>>& c) {
  std::vector<std::vector<double>> out;
  for (const auto& x : c) out.push_back(parameters(x));
  return out;
}

}  // namespace

RouteLength route_length(const HarnessGeometry& g, const ConnectorPoint& from, const ConnectorPoint& to,
                         const std::vector<int>& portals) {
  check_connector(g, from, "first"), check_connector(g, to, "second");
  const Chain c = make_chain(g, from, to, portals);
  const auto candidates = chain_candidates(g, from, to, portals);
  RouteLength out;
  const std::vector<int> pick = best_crossings(c, all_parameters(candidates), &out.length);
  std::vector<const Candidate*> chosen;
  for (std::size_t j = 0; j < pick.size(); ++j) {
    chosen.push_back(&candidates[j][pick[j]]);
    out.crossing.push_back(chosen.back()->t);
  }
  exact_slopes(g, c, out.crossing, chosen, out);
  return out;
}

RouteLength smooth_route_length(const HarnessGeometry& g, const ConnectorPoint& from, const ConnectorPoint& to,
                                const std::vector<int>& portals, double smoothing) {
  if (!(smoothing > 0)) throw std::invalid_argument("smooth_route_length: the smoothing must be positive");
  std::vector<double> t = route_length(g, from, to, portals).crossing;  // start from the exact crossings
  const Chain c = make_chain(g, from, to, portals);
  for (int sweep = 0; sweep < 10000; ++sweep) {
    double moved = 0;
    for (int j = 0; j < c.crossings(); ++j) {
      const double before = t[j];
      minimise_coordinate(c, t, j, smoothing);
      moved = std::max(moved, std::abs(t[j] - before));
    }
    if (moved <= 1e-13) break;
  }
  return finish(g, c, t, smooth_total(c, t, smoothing), smoothing);
}

std::vector<Eigen::Vector3d> route_polyline(const HarnessGeometry& g, const ConnectorPoint& from,
                                            const ConnectorPoint& to, const std::vector<int>& portals,
                                            const std::vector<double>& crossing) {
  const Chain c = make_chain(g, from, to, portals);
  std::vector<Eigen::Vector3d> out{from.point_B};
  const auto add = [&](const Eigen::Vector3d& p) {
    if ((p - out.back()).norm() > 1e-12) out.push_back(p);
  };
  for (int j = 0; j <= c.crossings(); ++j) {
    const RoutingFace& f = g.faces[c.face[j]];
    const Eigen::Vector2d start = c.leg_start(j, crossing), end = c.leg_end(j, crossing);
    add(f.point(start));
    add(f.point({end.x(), start.y()}));  // along u first, then v
    add(f.point(end));
  }
  add(to.point_B);
  return out;
}

namespace {

// A candidate crossing on one side of a portal: node 2m and 2m + 1 are the
// two sides of the same crossing.
struct CrossingNode {
  int portal = 0;
  double t = 0;
  int face = 0;
  Eigen::Vector2d local = Eigen::Vector2d::Zero();
};

struct Search {
  std::vector<CrossingNode> nodes;
  std::vector<std::vector<int>> on_face;
  std::vector<std::vector<double>> candidates;
};

Search crossing_nodes(const HarnessGeometry& g, const ConnectorPoint& from, const ConnectorPoint& to) {
  Search s;
  std::vector<int> all(g.portals.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  s.candidates = all_parameters(candidate_parameters(g, from, to, all, 1));
  s.on_face.resize(g.faces.size());
  for (std::size_t k = 0; k < g.portals.size(); ++k)
    for (const double t : s.candidates[k])
      for (const int f : {g.portals[k].face_a, g.portals[k].face_b}) {
        s.on_face[f].push_back(static_cast<int>(s.nodes.size()));
        s.nodes.push_back({static_cast<int>(k), t, f, g.faces[f].local(g.portals[k].at(f, t))});
      }
  return s;
}

// Dijkstra from the first connector (node N) to the second (N + 1); the
// portals crossed on the way, in order.
std::vector<int> search_portals(const HarnessGeometry& g, const ConnectorPoint& from, const ConnectorPoint& to,
                                const Search& s) {
  const int n = static_cast<int>(s.nodes.size()), source = n, target = n + 1;
  std::vector<double> dist(n + 2, kInf);
  std::vector<int> prev(n + 2, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  const auto relax = [&](int from_node, int v, double w) {
    if (dist[from_node] + w < dist[v]) {
      dist[v] = dist[from_node] + w;
      prev[v] = from_node;
      queue.emplace(dist[v], v);
    }
  };
  const RoutingFace &f0 = g.faces[from.face], &f1 = g.faces[to.face];
  const Eigen::Vector2d a = f0.local(from.point_B), b = f1.local(to.point_B);
  const double drop_a = std::abs(f0.height(from.point_B)), drop_b = std::abs(f1.height(to.point_B));
  dist[source] = 0;
  queue.emplace(0.0, source);
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > dist[u]) continue;
    if (u == target) break;
    const int face = u == source ? from.face : s.nodes[u].face;
    const Eigen::Vector2d here = u == source ? a : s.nodes[u].local;
    const double drop = u == source ? drop_a : 0;
    for (const int v : s.on_face[face])
      if (v != u) relax(u, v, drop + manhattan(here - s.nodes[v].local));
    if (face == to.face) relax(u, target, drop + manhattan(here - b) + drop_b);
    if (u != source) relax(u, u ^ 1, g.portals[s.nodes[u].portal].crossing_length(s.nodes[u].t));
  }
  if (!(dist[target] < kInf))
    throw HarnessRoutingError(fmt::format("harness route: no sequence of portals joins face {} to face {}", f0.name,
                                          f1.name));
  std::vector<int> path;
  for (int v = prev[target]; v != source; v = prev[v]) path.push_back(v);
  std::reverse(path.begin(), path.end());
  std::vector<int> portals;
  for (std::size_t i = 1; i < path.size(); ++i)
    if (path[i] == (path[i - 1] ^ 1)) portals.push_back(s.nodes[path[i]].portal);
  return portals;
}

}  // namespace

Route shortest_route(const HarnessGeometry& g, const ConnectorPoint& from, const ConnectorPoint& to) {
  check_connector(g, from, "first"), check_connector(g, to, "second");
  const Search s = crossing_nodes(g, from, to);
  Route r;
  r.portals = search_portals(g, from, to, s);
  // The chain's own candidates and those of the search, so the chain is never longer than the path found.
  auto candidates = all_parameters(chain_candidates(g, from, to, r.portals));
  for (std::size_t j = 0; j < r.portals.size(); ++j) {
    const auto& more = s.candidates[r.portals[j]];
    candidates[j].insert(candidates[j].end(), more.begin(), more.end());
    add_unique(candidates[j]);
  }
  for (const int m : best_crossings(make_chain(g, from, to, r.portals), candidates, &r.length))
    r.crossing.push_back(candidates[r.crossing.size()][m]);
  r.polyline_B = route_polyline(g, from, to, r.portals, r.crossing);
  return r;
}

}  // namespace satlayout::harness
