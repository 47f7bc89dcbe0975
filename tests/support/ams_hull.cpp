#include "support/ams_hull.hpp"

#include <libqhull_r/qhull_ra.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace satlayout::test {
namespace {

// The zonotope's generators g_i = f_i a_i, without failed thrusters and
// thrust lines through the CoM (|a_i| <= 1e-12 of the largest).
struct Generators {
  std::vector<Eigen::Vector3d> g, unit;
};

Generators generators(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max) {
  if (A.cols() != f_max.size()) throw std::invalid_argument("ams_hull: A and f_max differ in size");
  Generators gen;
  double scale = 0;
  for (Eigen::Index i = 0; i < A.cols(); ++i)
    if (f_max[i] > 0) scale = std::max(scale, A.col(i).norm());
  for (Eigen::Index i = 0; i < A.cols(); ++i)
    if (f_max[i] > 0 && A.col(i).norm() > 1e-12 * scale) {
      gen.g.push_back(f_max[i] * A.col(i));
      gen.unit.push_back(A.col(i).normalized());
    }
  return gen;
}

// One Qhull run on 3-D points: volume, vertices and the largest facet offset
// (outward normal n, plane n.x + offset = 0, so -offset is the distance of the
// origin from the facet when the origin is inside).
struct Hull {
  double volume = 0;
  double max_offset = 0;
  std::vector<Eigen::Vector3d> vertices;
};

Hull qhull_3d(const std::vector<Eigen::Vector3d>& points) {
  std::vector<coordT> coords;
  coords.reserve(3 * points.size());
  for (const auto& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  // Qhull's messages go to a memory stream so that a failure can quote them.
  char* err_text = nullptr;
  std::size_t err_size = 0;
  std::FILE* err = open_memstream(&err_text, &err_size);
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, err);
  // FA: compute the total volume; default options premerge coplanar facets,
  // which a zonotope (parallelogram faces) needs.
  char flags[] = "qhull FA";
  const int code = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False, flags, nullptr, err);
  Hull hull;
  if (code == 0) {
    hull.volume = qh->totvol;
    hull.max_offset = -std::numeric_limits<double>::infinity();
    facetT* facet;
    FORALLfacets hull.max_offset = std::max(hull.max_offset, facet->offset);
    vertexT* vertex;
    FORALLvertices hull.vertices.emplace_back(vertex->point[0], vertex->point[1], vertex->point[2]);
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  std::fclose(err);
  const std::string message = err_text ? err_text : "";
  std::free(err_text);
  if (code == qh_ERRsingular) return Hull{};  // flat input: no volume
  if (code != 0) throw std::runtime_error("Qhull failed (code " + std::to_string(code) + "): " + message);
  return hull;
}

// Hull of the AMS built as a Minkowski sum one generator at a time:
// Z_k = conv(V_{k-1} u (V_{k-1} + g_k)) with V the vertices so far. Exact,
// and independent of the facet formulas above; O(n) hulls of O(n^2) points
// instead of one hull of 2^n corners. Starts from three independent
// generators so that every intermediate hull is solid. Empty if rank < 3.
std::optional<Hull> ams_hull(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max) {
  const Generators gen = generators(A, f_max);
  if (gen.g.size() < 3) return std::nullopt;
  std::vector<std::size_t> order(gen.g.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  auto pick = [&](std::size_t pos, auto score) {
    std::size_t best = pos;
    for (std::size_t k = pos; k < order.size(); ++k)
      if (score(order[k]) > score(order[best])) best = k;
    std::swap(order[pos], order[best]);
  };
  pick(1, [&](std::size_t k) { return gen.unit[order[0]].cross(gen.unit[k]).norm(); });
  pick(2, [&](std::size_t k) { return std::abs(gen.unit[order[0]].cross(gen.unit[order[1]]).dot(gen.unit[k])); });
  std::vector<Eigen::Vector3d> vertices{Eigen::Vector3d::Zero()};
  Hull hull;
  for (std::size_t step = 0; step < order.size(); ++step) {
    const Eigen::Vector3d g = gen.g[order[step]];
    const std::size_t count = vertices.size();
    for (std::size_t k = 0; k < count; ++k) vertices.push_back(vertices[k] + g);
    if (step < 2) continue;  // a point, a segment, a parallelogram: not solid yet
    hull = qhull_3d(vertices);
    if (hull.vertices.empty()) return std::nullopt;  // Qhull found it flat after all
    vertices = hull.vertices;
  }
  return hull;
}

}  // namespace

double ams_volume_by_hull(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max) {
  const auto hull = ams_hull(A, f_max);
  return hull ? hull->volume : 0.0;
}

double capability_radius_by_hull(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max) {
  const auto hull = ams_hull(A, f_max);
  return hull ? std::max(0.0, -hull->max_offset) : 0.0;
}

}  // namespace satlayout::test
