#include "satlayout/layout/layout_problem.hpp"

#include "satlayout/mass/mass_properties.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace satlayout::layout {
namespace {

constexpr double kPi = std::numbers::pi;

// Smooth |x| for the merit (the reported objective uses the exact |x|):
// √(x² + η²) − η, differentiable at 0 where the products objective has its
// minimum.
double smooth_abs(double x, double eta) { return std::sqrt(x * x + eta * eta) - eta; }
double smooth_abs_slope(double x, double eta) { return x / std::sqrt(x * x + eta * eta); }

Eigen::Matrix2d rot2(double a) {
  Eigen::Matrix2d R;
  const double c = std::cos(a), s = std::sin(a);
  R << c, -s, s, c;
  return R;
}

std::pair<Eigen::Vector2d, Eigen::Vector2d> aabb(const Footprint& f) {
  if (const auto* c = std::get_if<Circle>(&f)) {
    const Eigen::Vector2d r(c->radius, c->radius);
    return {c->center - r, c->center + r};
  }
  const auto& r = std::get<Rect>(f);
  const Eigen::Matrix2d R = rot2(r.angle);
  const Eigen::Vector2d ext = R.cwiseAbs() * r.half_size;
  return {r.center - ext, r.center + ext};
}

double circumradius(const Footprint& f) {
  if (const auto* c = std::get_if<Circle>(&f)) return c->radius;
  return std::get<Rect>(f).half_size.norm();
}

bool contains_point(const Footprint& f, const Eigen::Vector2d& p) {
  if (const auto* c = std::get_if<Circle>(&f)) return (p - c->center).norm() < c->radius;
  const auto& r = std::get<Rect>(f);
  const Eigen::Vector2d u = rot2(r.angle).transpose() * (p - r.center);
  return std::abs(u.x()) < r.half_size.x() && std::abs(u.y()) < r.half_size.y();
}

// Signed distance from a point to a rectangle (> 0 outside) and its gradient.
double rect_signed_distance(const Rect& r, const Eigen::Vector2d& p, Eigen::Vector2d& grad) {
  const Eigen::Matrix2d R = rot2(r.angle);
  const Eigen::Vector2d u = R.transpose() * (p - r.center);
  const Eigen::Vector2d sgn(u.x() >= 0 ? 1.0 : -1.0, u.y() >= 0 ? 1.0 : -1.0);
  const Eigen::Vector2d q = u.cwiseAbs() - r.half_size;
  if (q.x() > 0 || q.y() > 0) {
    const Eigen::Vector2d out = q.cwiseMax(0.0);
    const double d = out.norm();
    grad = R * sgn.cwiseProduct(out) / d;
    return d;
  }
  if (q.x() > q.y()) {
    grad = R * Eigen::Vector2d(sgn.x(), 0);
    return q.x();
  }
  grad = R * Eigen::Vector2d(0, sgn.y());
  return q.y();
}

struct WorldCircle {
  Eigen::Vector2d w;     // centre in the face plane
  Eigen::Vector2d perp;  // ∂w/∂angle
  double radius;
};

}  // namespace

LayoutProblem::LayoutProblem(LayoutSpec spec) : spec_(std::move(spec)) {
  const std::size_t n = spec_.components.size();
  if (n == 0) throw std::invalid_argument("a layout problem needs components");
  length_ref_ = 0;
  for (const auto& d : spec_.domains) length_ref_ = std::max(length_ref_, circumradius(d.outline));
  by_face_.assign(spec_.domains.size(), {});
  circles_.resize(n);
  bound_radius_.resize(n);
  own_inertia_P_.resize(n);
  z_.resize(n);
  double component_mass = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& c = spec_.components[i];
    by_face_[c.domain].push_back(i);
    if (c.shape == ComponentShape::cylinder)
      circles_[i] = {LocalCircle{Eigen::Vector2d::Zero(), c.radius}};
    else
      circles_[i] = cover_box(c.size.x(), c.size.y(), spec_.settings.circle_accuracy);
    double b = 0;
    for (const auto& lc : circles_[i]) b = std::max(b, lc.offset.norm() + lc.radius);
    bound_radius_[i] = b;
    own_inertia_P_[i] = own_inertia_P(component_part(spec_, i, 0, 0, 0)).diagonal();
    z_[i] = component_z(spec_, i);
    component_mass += c.mass;

    const auto [lo, hi] = aabb(spec_.domains[c.domain].outline);
    if (!c.position_fixed) {
      var_index_.push_back(3 * i);
      lower_.push_back(lo.x());
      upper_.push_back(hi.x());
      var_index_.push_back(3 * i + 1);
      lower_.push_back(lo.y());
      upper_.push_back(hi.y());
    }
    if (c.rotation == RotationMode::free) {
      var_index_.push_back(3 * i + 2);
      lower_.push_back(-HUGE_VAL);
      upper_.push_back(HUGE_VAL);
    }
    if (!c.position_fixed || c.rotation != RotationMode::fixed) movable_.push_back(i);
  }
  for (const auto& p : spec_.fixed_parts) {
    fixed_mass_ += p.mass;
    fixed_first_moment_ += p.mass * p.position_B;
    fixed_inertia_O_ += own_inertia_B(p) + point_inertia(p.mass, p.position_B);
  }
  total_mass_ = component_mass + fixed_mass_;
  inertia_ref_ = component_mass * length_ref_ * length_ref_;
  moment_resolution_ = 2 * component_mass * length_ref_ * spec_.settings.tolerance;
}

void LayoutProblem::to_variables(const Pose& q, std::vector<double>& x) const {
  x.resize(var_index_.size());
  for (std::size_t k = 0; k < var_index_.size(); ++k) x[k] = q[var_index_[k]];
}

void LayoutProblem::from_variables(const std::vector<double>& x, Pose& q) const {
  for (std::size_t k = 0; k < var_index_.size(); ++k) q[var_index_[k]] = x[k];
}

template <class Visit>
void LayoutProblem::for_each_candidate_pair(const Pose& q, Visit&& visit) const {
  // Sweep and prune on x over the bounding circles of the parts of each face:
  // O(n log n + pairs whose x-intervals overlap).
  std::vector<std::pair<double, std::size_t>> order;
  std::vector<std::size_t> active;
  for (const auto& face : by_face_) {
    order.clear();
    active.clear();
    for (std::size_t i : face) order.emplace_back(q[3 * i] - bound_radius_[i], i);
    std::sort(order.begin(), order.end());
    for (const auto& entry : order) {
      // Named copies, not a structured binding: clang 14 (fuzzing build) cannot capture those.
      const double start = entry.first;
      const std::size_t i = entry.second;
      std::erase_if(active, [&](std::size_t j) { return q[3 * j] + bound_radius_[j] < start; });
      for (std::size_t j : active) {
        const double dx = q[3 * i] - q[3 * j], dy = q[3 * i + 1] - q[3 * j + 1];
        const double reach = bound_radius_[i] + bound_radius_[j];
        if (dx * dx + dy * dy < reach * reach) visit(std::min(i, j), std::max(i, j));
      }
      active.push_back(i);
    }
  }
}

std::size_t LayoutProblem::candidate_pairs(const Pose& q) const {
  std::size_t count = 0;
  for_each_candidate_pair(q, [&](std::size_t, std::size_t) { ++count; });
  return count;
}

std::vector<Circle> LayoutProblem::world_circles(std::size_t i, const Pose& q) const {
  const Eigen::Matrix2d R = rot2(q[3 * i + 2]);
  const Eigen::Vector2d p(q[3 * i], q[3 * i + 1]);
  std::vector<Circle> out;
  for (const auto& lc : circles_[i]) out.push_back({p + R * lc.offset, lc.radius});
  return out;
}

double LayoutProblem::evaluate(const Pose& q, double r, Pose* grad_q, Evaluation* detail, double margin) const {
  const std::size_t n = spec_.components.size();
  const double L = length_ref_, Iref = inertia_ref_;
  Pose gq(3 * n, 0.0);
  double sum = 0, max_g = 0, max_overlap = 0, max_other = 0;
  // Records a normalised constraint value g; returns 2 r max(0, g), the
  // factor of ∇g in the gradient of r max(0, g)².
  auto penalise = [&](double g) -> double {
    if (!(g > 0)) return 0.0;
    sum += g * g;
    max_g = std::max(max_g, g);
    return 2 * r * g;
  };
  auto penalise_other = [&](double g) -> double {
    g += margin;
    if (g > 0) max_other = std::max(max_other, g);
    return penalise(g);
  };

  // World circles.
  std::vector<std::size_t> first(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) first[i + 1] = first[i] + circles_[i].size();
  std::vector<WorldCircle> wc(first[n]);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Matrix2d R = rot2(q[3 * i + 2]);
    const Eigen::Vector2d p(q[3 * i], q[3 * i + 1]);
    for (std::size_t k = 0; k < circles_[i].size(); ++k) {
      const Eigen::Vector2d o = R * circles_[i][k].offset;
      wc[first[i] + k] = {p + o, Eigen::Vector2d(-o.y(), o.x()), circles_[i][k].radius};
    }
  }
  auto push_circle = [&](std::size_t i, const WorldCircle& c, const Eigen::Vector2d& dw) {
    gq[3 * i] += dw.x();
    gq[3 * i + 1] += dw.y();
    gq[3 * i + 2] += dw.dot(c.perp);
  };

  // g1: circle pairs of parts on the same face, penetration depth / L.
  for_each_candidate_pair(q, [&](std::size_t i, std::size_t j) {
    const Eigen::Vector2d pj(q[3 * j], q[3 * j + 1]);
    for (std::size_t a = first[i]; a < first[i + 1]; ++a) {
      // Skip circles of i that cannot reach j's bounding circle.
      const double reach_j = wc[a].radius + bound_radius_[j];
      if ((wc[a].w - pj).squaredNorm() >= reach_j * reach_j) continue;
      for (std::size_t b = first[j]; b < first[j + 1]; ++b) {
        Eigen::Vector2d d = wc[a].w - wc[b].w;
        const double reach = wc[a].radius + wc[b].radius;
        const double dist2 = d.squaredNorm();
        if (dist2 >= reach * reach) continue;
        double dist = std::sqrt(dist2);
        if (dist < 1e-15 * L) {  // coincident centres: push apart along x
          d = Eigen::Vector2d(1, 0);
          dist = 0;
        } else {
          d /= dist;
        }
        const double depth = reach - dist;
        max_overlap = std::max(max_overlap, depth);
        const double mu = penalise(depth / L);
        if (mu == 0) continue;
        const Eigen::Vector2d dw = (-mu / L) * d;  // ∂/∂w_a; the opposite for w_b
        push_circle(i, wc[a], dw);
        push_circle(j, wc[b], -dw);
      }
    }
  });

  // Containment in the outline and exclusion from keep-outs, per circle.
  for (std::size_t i = 0; i < n; ++i) {
    const Domain& dom = spec_.domains[spec_.components[i].domain];
    for (std::size_t a = first[i]; a < first[i + 1]; ++a) {
      const WorldCircle& c = wc[a];
      if (const auto* oc = std::get_if<Circle>(&dom.outline)) {
        const Eigen::Vector2d d = c.w - oc->center;
        const double dist = d.norm();
        const double excess = dist + c.radius - oc->radius;
        max_overlap = std::max(max_overlap, excess);
        const double mu = penalise(excess / L);
        if (mu != 0 && dist > 0) push_circle(i, c, (mu / L / dist) * d);
      } else {
        const auto& rc = std::get<Rect>(dom.outline);
        const Eigen::Matrix2d R = rot2(rc.angle);
        const Eigen::Vector2d u = R.transpose() * (c.w - rc.center);
        for (int axis = 0; axis < 2; ++axis)
          for (int side : {+1, -1}) {
            const double excess = side * u[axis] + c.radius - rc.half_size[axis];
            max_overlap = std::max(max_overlap, excess);
            const double mu = penalise(excess / L);
            if (mu != 0) push_circle(i, c, (mu / L * side) * R.col(axis));
          }
      }
      for (const auto& ko : dom.keep_outs) {
        if (const auto* kc = std::get_if<Circle>(&ko)) {
          const Eigen::Vector2d d = c.w - kc->center;
          const double dist = d.norm();
          const double depth = kc->radius + c.radius - dist;
          max_overlap = std::max(max_overlap, depth);
          const double mu = penalise(depth / L);
          if (mu != 0) {
            const Eigen::Vector2d dir = dist > 1e-15 * L ? Eigen::Vector2d(d / dist) : Eigen::Vector2d(1, 0);
            push_circle(i, c, (-mu / L) * dir);
          }
        } else {
          Eigen::Vector2d grad;
          const double sd = rect_signed_distance(std::get<Rect>(ko), c.w, grad);
          const double depth = c.radius - sd;
          max_overlap = std::max(max_overlap, depth);
          const double mu = penalise(depth / L);
          if (mu != 0) push_circle(i, c, (-mu / L) * grad);
        }
      }
    }
  }

  // Near and far pairs (centre distance in the X-Y plane, eq. 13, 14, 18).
  auto pair_rule = [&](const PairRule& rule, double sign) {
    const Eigen::Vector2d d(q[3 * rule.a] - q[3 * rule.b], q[3 * rule.a + 1] - q[3 * rule.b + 1]);
    const double dist = d.norm();
    const double mu = penalise_other(sign * (dist - rule.distance) / L);
    if (mu == 0 || dist == 0) return;
    const Eigen::Vector2d g = (mu * sign / L / dist) * d;
    gq[3 * rule.a] += g.x();
    gq[3 * rule.a + 1] += g.y();
    gq[3 * rule.b] -= g.x();
    gq[3 * rule.b + 1] -= g.y();
  };
  for (const auto& rule : spec_.near) pair_rule(rule, +1);
  for (const auto& rule : spec_.far) pair_rule(rule, -1);

  // Near a wall: distance from the centre to the wall <= limit.
  for (const auto& rule : spec_.near_wall) {
    const std::size_t i = rule.component;
    const Eigen::Vector2d p(q[3 * i], q[3 * i + 1]);
    const Domain& dom = spec_.domains[spec_.components[i].domain];
    double dist = 0;
    Eigen::Vector2d ddist;
    if (const auto* oc = std::get_if<Circle>(&dom.outline)) {
      const Eigen::Vector2d d = p - oc->center;
      const double nd = d.norm();
      dist = oc->radius - nd;
      ddist = nd > 0 ? Eigen::Vector2d(-d / nd) : Eigen::Vector2d::Zero();
    } else {
      const auto& rc = std::get<Rect>(dom.outline);
      const Eigen::Matrix2d R = rot2(rc.angle);
      const Eigen::Vector2d u = R.transpose() * (p - rc.center);
      const int axis = (rule.wall == Wall::plus_x || rule.wall == Wall::minus_x) ? 0 : 1;
      const double side = (rule.wall == Wall::plus_x || rule.wall == Wall::plus_y) ? 1.0 : -1.0;
      dist = rc.half_size[axis] - side * u[axis];
      ddist = -side * R.col(axis);
    }
    const double mu = penalise_other((dist - rule.distance) / L);
    if (mu != 0) {
      gq[3 * i] += mu / L * ddist.x();
      gq[3 * i + 1] += mu / L * ddist.y();
    }
  }

  // Mass properties: first moment and inertia about the origin, then about the CoM.
  Eigen::Vector3d F = fixed_first_moment_;
  Eigen::Matrix3d IO = fixed_inertia_O_;
  std::vector<Eigen::Matrix3d> JB(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double m = spec_.components[i].mass;
    const Eigen::Vector3d p(q[3 * i], q[3 * i + 1], z_[i]);
    const Eigen::Matrix3d R = rotation_about_z(q[3 * i + 2]);
    JB[i] = R * own_inertia_P_[i].asDiagonal() * R.transpose();
    F += m * p;
    IO += JB[i] + point_inertia(m, p);
  }
  const double M = total_mass_;
  const Eigen::Vector3d c = F / M;
  const Eigen::Matrix3d IC = IO - point_inertia(M, c);

  Eigen::Matrix3d G = Eigen::Matrix3d::Zero();  // ∂φ/∂I_C (symmetric)
  Eigen::Vector3d h = Eigen::Vector3d::Zero();  // ∂φ/∂c
  const double eta = 1e-6 * Iref;
  const int plane[3][2] = {{0, 1}, {1, 2}, {0, 2}};
  double f_merit = 0, f_exact = 0;
  const auto& obj = spec_.objective;
  for (const auto& pl : plane) {
    const double P = -IC(pl[0], pl[1]);  // positive-sum product
    f_merit += obj.w_products * smooth_abs(P, eta) / Iref;
    f_exact += obj.w_products * std::abs(P);
    const double dP = obj.w_products * smooth_abs_slope(P, eta) / Iref;
    G(pl[0], pl[1]) -= 0.5 * dP;
    G(pl[1], pl[0]) -= 0.5 * dP;
  }
  f_merit += obj.w_moments * IC.trace() / Iref;
  f_exact += obj.w_moments * IC.trace();
  G.diagonal().array() += obj.w_moments / Iref;

  // g2, g3: the CoM box.
  if (spec_.com.enabled) {
    for (int k = 0; k < 2; ++k)
      for (double side : {+1.0, -1.0}) {
        const double mu = penalise_other((side * (c[k] - spec_.com.expected[k]) - spec_.com.tolerance[k]) / L);
        h[k] += mu * side / L;
      }
  }

  // Inertia angle in each body plane: the principal axes turn by
  // θ = ½ atan2(2 P_ab, I_aa − I_bb), so θ <= θmax is 2|P_ab| <= tan 2θmax |I_aa − I_bb|,
  // which stays meaningful when I_aa = I_bb. Moments closer than the
  // resolution (gap √(Δ² + 4P²) <= ε) leave the axes undefined and count as
  // satisfied, as in the exact check: g = min(angle form, gap − ε).
  if (spec_.inertia_angle.enabled) {
    const double t = std::tan(2 * spec_.inertia_angle.max_rad);
    for (const auto& pl : plane) {
      const int a = pl[0], b = pl[1];
      const double P = -IC(a, b), D = IC(a, a) - IC(b, b);
      const double g_angle = (2 * smooth_abs(P, eta) - t * smooth_abs(D, eta)) / Iref;
      const double gap = std::sqrt(D * D + 4 * P * P);
      const double g_gap = (gap - moment_resolution_) / Iref;
      double dP = 0, dD = 0;  // ∂g/∂P, ∂g/∂D
      double g = 0;
      if (g_gap < g_angle) {
        g = g_gap;
        if (gap > 0) {
          dP = 4 * P / gap / Iref;
          dD = D / gap / Iref;
        }
      } else {
        g = g_angle;
        dP = 2 * smooth_abs_slope(P, eta) / Iref;
        dD = -t * smooth_abs_slope(D, eta) / Iref;
      }
      const double mu = penalise_other(g);
      if (mu == 0) continue;
      G(a, b) -= 0.5 * mu * dP;
      G(b, a) -= 0.5 * mu * dP;
      G(a, a) += mu * dD;
      G(b, b) -= mu * dD;
    }
  }

  // g7 - g11, normalised as study L's Table 15 reports them.
  if (spec_.stability.region != StabilityRegion::none) {
    const double A = IC(0, 0), B = IC(1, 1), C = IC(2, 2);
    const auto& inc = spec_.stability.include;
    auto term = [&](double g, double dA, double dB, double dC) {
      const double mu = penalise_other(g);
      G(0, 0) += mu * dA;
      G(1, 1) += mu * dB;
      G(2, 2) += mu * dC;
    };
    if (inc[0]) term((C - A) / A, -C / (A * A), 0, 1 / A);
    if (spec_.stability.region == StabilityRegion::a) {
      if (inc[1]) term((C - B) / B, 0, -C / (B * B), 1 / B);
      if (inc[2]) term((A - B) / B, 1 / B, -A / (B * B), 0);
      if (inc[3]) term((B - A - C) / (A + C), -B / ((A + C) * (A + C)), 1 / (A + C), -B / ((A + C) * (A + C)));
    } else {
      if (inc[1]) term((B - C) / C, 0, 1 / C, -B / (C * C));
      if (inc[2]) term((B - A) / A, -B / (A * A), 1 / A, 0);
      if (inc[3]) term((A - B - C) / (B + C), 1 / (B + C), -A / ((B + C) * (B + C)), -A / ((B + C) * (B + C)));
      if (inc[4]) {
        const double sx = (B - C) / A, sz = (B - A) / C;
        const double g = -(sx * sx * (9 + sz * sz + 6 * sz) + sx * (6 - 14 * sz) + 1);
        const double gsx = -(2 * sx * (9 + sz * sz + 6 * sz) + 6 - 14 * sz);
        const double gsz = -(sx * sx * (2 * sz + 6) - 14 * sx);
        term(g, gsx * (-(B - C) / (A * A)) + gsz * (-1 / C), gsx / A + gsz / C,
             gsx * (-1 / A) + gsz * (-(B - A) / (C * C)));
      }
    }
  }

  const double phi = f_merit + r * sum;
  if (detail) *detail = {phi, f_exact, sum, max_g, std::max(0.0, max_overlap), max_other};
  if (!grad_q) return phi;

  // Back through I_C = I_O − M(|c|²E − ccᵀ), c = F/M to every pose.
  const Eigen::Vector3d dc = h - M * (2 * G.trace() * c - 2 * G * c);
  const Eigen::Vector3d dF = dc / M;
  Eigen::Matrix3d Omega = Eigen::Matrix3d::Zero();
  Omega(0, 1) = -1;
  Omega(1, 0) = 1;
  for (std::size_t i = 0; i < n; ++i) {
    const double m = spec_.components[i].mass;
    const Eigen::Vector3d p(q[3 * i], q[3 * i + 1], z_[i]);
    const Eigen::Vector3d dp = m * dF + m * (2 * G.trace() * p - 2 * G * p);
    gq[3 * i] += dp.x();
    gq[3 * i + 1] += dp.y();
    gq[3 * i + 2] += (G.cwiseProduct(Omega * JB[i] - JB[i] * Omega)).sum();
  }
  *grad_q = std::move(gq);
  return phi;
}

double LayoutProblem::merit(const std::vector<double>& x, const Pose& base, double penalty,
                            std::vector<double>* grad, double margin) const {
  Pose q = base;
  from_variables(x, q);
  if (!grad) return evaluate(q, penalty, nullptr, nullptr, margin);
  Pose gq;
  const double phi = evaluate(q, penalty, &gq, nullptr, margin);
  grad->resize(var_index_.size());
  for (std::size_t k = 0; k < var_index_.size(); ++k) (*grad)[k] = gq[var_index_[k]];
  return phi;
}

void LayoutProblem::random_place(std::size_t i, Pose& q, Rng& rng) const {
  const auto& c = spec_.components[i];
  const Domain& dom = spec_.domains[c.domain];
  if (!c.position_fixed) {
    const auto [lo, hi] = aabb(dom.outline);
    Eigen::Vector2d p;
    for (int attempt = 0; attempt < 64; ++attempt) {
      p = Eigen::Vector2d(uniform(rng, lo.x(), hi.x()), uniform(rng, lo.y(), hi.y()));
      bool ok = contains_point(dom.outline, p);
      for (const auto& ko : dom.keep_outs) ok = ok && !contains_point(ko, p);
      if (ok) break;
    }
    q[3 * i] = p.x();
    q[3 * i + 1] = p.y();
  }
  if (c.rotation == RotationMode::free)
    q[3 * i + 2] = uniform(rng, 0, 2 * kPi);
  else if (c.rotation == RotationMode::steps90)
    q[3 * i + 2] = c.angle_rad + 0.5 * kPi * static_cast<double>(uniform_index(rng, 4));
}

Pose LayoutProblem::random_pose(Rng& rng) const {
  Pose q = spec_pose(spec_);
  for (std::size_t i = 0; i < spec_.components.size(); ++i) {
    const auto& c = spec_.components[i];
    if (c.position_fixed) continue;
    if (c.has_position) {
      if (c.rotation != RotationMode::fixed) {
        // keep the start position, draw only the rotation
        const double x = q[3 * i], y = q[3 * i + 1];
        random_place(i, q, rng);
        q[3 * i] = x;
        q[3 * i + 1] = y;
      }
      continue;
    }
    random_place(i, q, rng);
  }
  return q;
}

void LayoutProblem::random_move(Pose& q, Rng& rng) const {
  if (movable_.empty()) return;
  const std::size_t i = movable_[uniform_index(rng, movable_.size())];
  const auto& c = spec_.components[i];
  const double u = uniform01(rng);
  if (u < 0.5) {
    random_place(i, q, rng);
    return;
  }
  if (u < 0.75 && !c.position_fixed) {
    // Swap with another free part of the face (a different one if possible).
    std::vector<std::size_t> others;
    for (std::size_t j : by_face_[c.domain])
      if (j != i && !spec_.components[j].position_fixed) others.push_back(j);
    if (!others.empty()) {
      const std::size_t j = others[uniform_index(rng, others.size())];
      std::swap(q[3 * i], q[3 * j]);
      std::swap(q[3 * i + 1], q[3 * j + 1]);
      return;
    }
  }
  // Jitter by up to a tenth of the domain size.
  const double step = 0.1 * circumradius(spec_.domains[c.domain].outline);
  if (!c.position_fixed) {
    q[3 * i] += uniform(rng, -step, step);
    q[3 * i + 1] += uniform(rng, -step, step);
  }
  if (c.rotation == RotationMode::free)
    q[3 * i + 2] += uniform(rng, -0.25 * kPi, 0.25 * kPi);
  else if (c.rotation == RotationMode::steps90)
    q[3 * i + 2] += (uniform01(rng) < 0.5 ? -0.5 : 0.5) * kPi;
}

}  // namespace satlayout::layout
