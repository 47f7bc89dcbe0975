#include "satlayout/thruster_design/plume_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace satlayout::thruster_design {
namespace {

// Coordinates (s, t) of the in-plane point h - c = s u + t v (u, v need not be orthogonal).
bool inside_parallelogram(const Eigen::Vector3d& rel, const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  const double uu = u.dot(u), uv = u.dot(v), vv = v.dot(v);
  const double det = uu * vv - uv * uv;
  const double ru = rel.dot(u), rv = rel.dot(v);
  const double s = (ru * vv - rv * uv) / det;
  const double t = (rv * uu - ru * uv) / det;
  constexpr double kEdge = 1 + 1e-12;
  return std::abs(s) <= kEdge && std::abs(t) <= kEdge;
}

// Largest cos(angle(q - p, e)) for q on the segment a..b (closed form, see header).
double best_cosine_on_edge(const Eigen::Vector3d& p, const Eigen::Vector3d& e, const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b) {
  const Eigen::Vector3d w0 = a - p;
  const Eigen::Vector3d s = b - a;
  auto cosine_at = [&](double lambda) {
    const Eigen::Vector3d w = w0 + lambda * s;
    const double len = w.norm();
    return len > 0 ? w.dot(e) / len : 1.0;  // the apex on the edge: inside the cone
  };
  double best = std::max(cosine_at(0), cosine_at(1));
  const double se = s.dot(e), w0e = w0.dot(e), w0s = w0.dot(s), ss = s.dot(s);
  const double c0 = se * w0.dot(w0) - w0e * w0s;
  const double c1 = se * w0s - w0e * ss;
  if (c1 != 0) {
    const double lambda = -c0 / c1;
    if (lambda > 0 && lambda < 1) best = std::max(best, cosine_at(lambda));
  }
  return best;
}

}  // namespace

double smallest_angle_to_rectangle(const Eigen::Vector3d& apex, const Eigen::Vector3d& axis,
                                   const thrusters::Appendage& r) {
  const Eigen::Vector3d& c = r.center_B;
  const Eigen::Vector3d& u = r.half_edge_u_B;
  const Eigen::Vector3d& v = r.half_edge_v_B;
  const Eigen::Vector3d n = u.cross(v).normalized();
  const double height = (c - apex).dot(n);  // apex to plane along n
  const double scale = std::max(u.norm(), v.norm());
  if (std::abs(height) <= 1e-12 * scale) {
    if (inside_parallelogram(apex - c, u, v)) return 0;  // the apex on the rectangle
  } else {
    const double en = axis.dot(n);
    if (en != 0) {
      const double t = height / en;
      if (t > 0 && inside_parallelogram(apex + t * axis - c, u, v)) return 0;  // the axis pierces it
    }
  }
  const std::array<Eigen::Vector3d, 4> corner{c + u + v, c - u + v, c - u - v, c + u - v};
  double best = -1;
  for (int k = 0; k < 4; ++k)
    best = std::max(best, best_cosine_on_edge(apex, axis, corner[static_cast<std::size_t>(k)],
                                              corner[static_cast<std::size_t>((k + 1) % 4)]));
  return std::acos(std::clamp(best, -1.0, 1.0));
}

bool plume_hits(const Eigen::Vector3d& apex, const Eigen::Vector3d& axis, double half_angle,
                const thrusters::Appendage& rectangle) {
  return smallest_angle_to_rectangle(apex, axis, rectangle) <= half_angle;
}

}  // namespace satlayout::thruster_design
