#include "satlayout/thruster_design/design_encoding.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace satlayout::thruster_design {
namespace {

constexpr double kExact = 1e-9;  // how far a seed may sit off the design space and still count as exact

// The other two axes of a face, in increasing order.
void face_axis_indices(Face f, int& i, int& j) {
  const int a = face_axis(f);
  i = a == 0 ? 1 : 0;
  j = a == 2 ? 1 : 2;
}

}  // namespace

void face_axes(Face f, Eigen::Vector3d& e_u, Eigen::Vector3d& e_v) {
  int i = 0, j = 0;
  face_axis_indices(f, i, j);
  e_u = Eigen::Vector3d::Unit(i);
  e_v = Eigen::Vector3d::Unit(j);
}

std::size_t mounting_face_index(const DesignSpec& spec, const std::vector<Face>& allowed, const thrusters::Thruster& t,
                                double* distance) {
  std::size_t best = 0;
  double best_distance = INFINITY, best_tilt = INFINITY;
  const Eigen::Vector3d exhaust = -t.direction_B.normalized();
  for (std::size_t k = 0; k < allowed.size(); ++k) {
    const Face f = allowed[k];
    const int a = face_axis(f);
    const double plane = spec.base.body_center_B[a] + face_sign(f) * 0.5 * spec.base.body_size[a];
    const double dist = std::abs(t.position_B[a] - plane);
    const double tilt = std::acos(std::clamp(exhaust.dot(face_normal(f)), -1.0, 1.0));
    const bool nearer = dist < best_distance - kExact;
    const bool as_near = std::abs(dist - best_distance) <= kExact;
    if (nearer || (as_near && tilt < best_tilt - 1e-12)) {
      best_distance = std::min(dist, best_distance);
      best_tilt = tilt;
      best = k;
    }
  }
  if (distance) *distance = best_distance;
  return best;
}

DesignEncoding::DesignEncoding(const DesignSpec& spec) : spec_(&spec) {
  for (int s = 0; s < spec.free_thrusters(); ++s) {
    Slot slot;
    slot.allowed = spec.faces[static_cast<std::size_t>(s)];
    if (slot.allowed.size() > 1) {
      slot.face_gene = dimension_++;
      face_genes_.push_back(slot.face_gene);
      lower_.push_back(0);
      upper_.push_back(static_cast<double>(slot.allowed.size()));
    }
    slot.first_gene = dimension_;
    for (int k = 0; k < 4; ++k) {
      lower_.push_back(-1);
      upper_.push_back(1);
    }
    dimension_ += 4;
    slots_.push_back(std::move(slot));
  }
}

Face DesignEncoding::face_of(const std::vector<double>& x, const Slot& s) const {
  if (s.face_gene < 0) return s.allowed.front();
  const double g = x[static_cast<std::size_t>(s.face_gene)];
  const int k = static_cast<int>(s.allowed.size());
  const int idx = std::clamp(static_cast<int>(std::floor(g)), 0, k - 1);
  return s.allowed[static_cast<std::size_t>(idx)];
}

void DesignEncoding::place(Face f, double u, double v, double p, double q, thrusters::Thruster& t) const {
  const auto& body = spec_->base;
  const int a = face_axis(f);
  int i = 0, j = 0;
  face_axis_indices(f, i, j);
  Eigen::Vector3d pos = body.body_center_B;
  pos[a] += face_sign(f) * 0.5 * body.body_size[a];
  pos[i] += std::clamp(u, -1.0, 1.0) * (0.5 * body.body_size[i] - spec_->edge_margin);
  pos[j] += std::clamp(v, -1.0, 1.0) * (0.5 * body.body_size[j] - spec_->edge_margin);
  t.position_B = pos;

  const Eigen::Vector3d n = face_normal(f);
  const double r = std::hypot(p, q);
  Eigen::Vector3d exhaust = n;
  if (r > 0) {
    const double tilt = std::min(1.0, r) * spec_->max_exhaust_angle;
    Eigen::Vector3d along = Eigen::Vector3d::Zero();
    along[i] = p / r;
    along[j] = q / r;
    exhaust = std::cos(tilt) * n + std::sin(tilt) * along;
  }
  t.direction_B = -exhaust;
}

thrusters::ThrusterConfig DesignEncoding::decode(const std::vector<double>& x) const {
  thrusters::ThrusterConfig c;
  decode_into(x, c);
  return c;
}

void DesignEncoding::decode_into(const std::vector<double>& x, thrusters::ThrusterConfig& out) const {
  const DesignSpec& spec = *spec_;
  if (out.thrusters.size() != static_cast<std::size_t>(spec.count)) {
    out = spec.base;
    out.thrusters.resize(static_cast<std::size_t>(spec.count), spec.thruster_template);
    for (int k = 0; k < spec.count; ++k) out.thrusters[static_cast<std::size_t>(k)].name = fmt::format("T{}", k + 1);
  }
  const bool pairs = spec.symmetry != Symmetry::none;
  const int axis = static_cast<int>(spec.symmetry) - 1;
  for (std::size_t s = 0; s < slots_.size(); ++s) {
    const Slot& slot = slots_[s];
    const double* g = x.data() + slot.first_gene;
    const Face f = face_of(x, slot);
    auto& t = out.thrusters[pairs ? 2 * s : s];
    place(f, g[0], g[1], g[2], g[3], t);
    if (pairs) {
      auto& m = out.thrusters[2 * s + 1];
      m.position_B = t.position_B;
      m.position_B[axis] = 2 * spec.base.body_center_B[axis] - t.position_B[axis];
      m.direction_B = t.direction_B;
      m.direction_B[axis] = -t.direction_B[axis];
    }
  }
}

std::vector<double> DesignEncoding::encode(const thrusters::ThrusterConfig& config, bool* exact) const {
  const DesignSpec& spec = *spec_;
  std::vector<double> x(static_cast<std::size_t>(dimension_), 0.0);
  bool all_exact = true;
  const bool pairs = spec.symmetry != Symmetry::none;
  const int axis = static_cast<int>(spec.symmetry) - 1;
  // With mirror pairs: each thruster's partner is the one nearest its mirror
  // image (greedy, in file order), so a symmetric seed need not list pairs adjacently.
  std::vector<std::size_t> order(config.thrusters.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::vector<double> pair_error(slots_.size(), 0.0);
  if (pairs) {
    std::vector<bool> used(config.thrusters.size(), false);
    std::size_t next = 0;
    for (std::size_t i = 0; i < config.thrusters.size() && next < slots_.size(); ++i) {
      if (used[i]) continue;
      used[i] = true;
      const auto& a = config.thrusters[i];
      Eigen::Vector3d mp = a.position_B, md = a.direction_B.normalized();
      mp[axis] = 2 * spec.base.body_center_B[axis] - mp[axis];
      md[axis] = -md[axis];
      std::size_t best_j = i;
      double best_e = INFINITY;
      for (std::size_t j = 0; j < config.thrusters.size(); ++j) {
        if (used[j]) continue;
        const auto& b = config.thrusters[j];
        const double e = (b.position_B - mp).norm() + (b.direction_B.normalized() - md).norm();
        if (e < best_e) {
          best_e = e;
          best_j = j;
        }
      }
      if (best_j == i) break;
      used[best_j] = true;
      order[2 * next] = i;
      order[2 * next + 1] = best_j;
      pair_error[next++] = best_e;
    }
    if (next < slots_.size()) all_exact = false;
  }
  for (std::size_t s = 0; s < slots_.size(); ++s) {
    const Slot& slot = slots_[s];
    const auto& t = config.thrusters.at(order[pairs ? 2 * s : s]);
    if (pairs && pair_error[s] > kExact) all_exact = false;
    double best_distance = 0;
    const std::size_t best = mounting_face_index(spec, slot.allowed, t, &best_distance);
    if (best_distance > kExact) all_exact = false;
    const Face f = slot.allowed[best];
    if (slot.face_gene >= 0) x[static_cast<std::size_t>(slot.face_gene)] = static_cast<double>(best) + 0.5;
    int i = 0, j = 0;
    face_axis_indices(f, i, j);
    double* g = x.data() + slot.first_gene;
    const double hu = 0.5 * spec.base.body_size[i] - spec.edge_margin;
    const double hv = 0.5 * spec.base.body_size[j] - spec.edge_margin;
    const double u = (t.position_B[i] - spec.base.body_center_B[i]) / hu;
    const double v = (t.position_B[j] - spec.base.body_center_B[j]) / hv;
    if (std::abs(u) > 1 + kExact || std::abs(v) > 1 + kExact) all_exact = false;
    g[0] = std::clamp(u, -1.0, 1.0);
    g[1] = std::clamp(v, -1.0, 1.0);

    const Eigen::Vector3d exhaust = -t.direction_B.normalized();
    const Eigen::Vector3d n = face_normal(f);
    const double tilt = std::acos(std::clamp(exhaust.dot(n), -1.0, 1.0));
    Eigen::Vector3d tangent = exhaust - exhaust.dot(n) * n;
    const double tn = tangent.norm();
    if (tilt > spec.max_exhaust_angle + kExact) all_exact = false;
    const double r = spec.max_exhaust_angle > 0 ? std::min(1.0, tilt / spec.max_exhaust_angle) : 0.0;
    if (tn > 0) tangent /= tn;
    g[2] = tn > 0 ? r * tangent[i] : 0.0;
    g[3] = tn > 0 ? r * tangent[j] : 0.0;
    if (tilt > 1e-12 && !(tn > 0)) all_exact = false;  // exhaust straight into the face
  }
  if (exact) *exact = all_exact;
  return x;
}

}  // namespace satlayout::thruster_design
