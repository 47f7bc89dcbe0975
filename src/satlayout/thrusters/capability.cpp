#include "satlayout/thrusters/capability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

// The AMS Z = sum_i [0, g_i] with g_i = f_i a_i is a zonotope. In 3-D each of
// its facets is spanned by (at least) two non-parallel generators, so every
// facet normal is +-(g_i x g_j); its support function is
// h(n) = sum_k max(0, n . g_k). Z = {x : n . x <= h(n) for those normals}, and
// extra (non-facet) normals are harmless because h is the support function.
// Everything below is built on that, exactly, in O(n^3). The tolerances are
// all dimensionless (angles between unit vectors, or singular values of the
// matrix of unit columns), so the answers do not depend on the scale of A.
// Rationale and the degenerate-case rules: docs/thruster-capability.md.

namespace satlayout::thrusters {
namespace {

constexpr double kUsableTol = 1e-12;    // |a_i| below this times max |a_k| counts as a zero column
constexpr double kParallelTol = 1e-12;  // |a_i x a_j| of unit columns below this: parallel pair
constexpr double kRankTol = 1e-9;       // singular value of the unit-column matrix, relative to the largest
constexpr double kFlatDirTol = 1e-9;    // a direction this far (rad) out of a flat AMS is out of it
constexpr double kPlaneTol = 1e-12;     // |n . u| below this (unit vectors): u lies in the plane of n
constexpr double kSpanTol = 1e-9;       // positive spanning needs a column this far (rad) beyond every plane

struct Generators {
  std::vector<Eigen::Vector3d> g;     // f_i a_i of the usable thrusters [N*m]
  std::vector<Eigen::Vector3d> unit;  // a_i / |a_i|
  int rank = 0;
  Eigen::Matrix3d basis = Eigen::Matrix3d::Identity();  // orthonormal; first `rank` columns span the AMS
};

void check_inputs(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max) {
  if (A.cols() != f_max.size())
    throw std::invalid_argument("capability: A has " + std::to_string(A.cols()) + " columns but f_max has " +
                                std::to_string(f_max.size()) + " entries");
  if (!A.allFinite()) throw std::invalid_argument("capability: torque matrix A has a non-finite entry");
  for (Eigen::Index i = 0; i < f_max.size(); ++i)
    if (!std::isfinite(f_max[i]) || f_max[i] < 0)
      throw std::invalid_argument("capability: f_max[" + std::to_string(i) + "] = " + std::to_string(f_max[i]) +
                                  " must be finite and >= 0");
}

Generators usable_generators(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max) {
  check_inputs(A, f_max);
  Generators gen;
  double a_scale = 0;
  for (Eigen::Index i = 0; i < A.cols(); ++i)
    if (f_max[i] > 0) a_scale = std::max(a_scale, A.col(i).norm());
  if (a_scale == 0) return gen;
  for (Eigen::Index i = 0; i < A.cols(); ++i) {
    const double len = A.col(i).norm();
    if (f_max[i] > 0 && len > kUsableTol * a_scale) {
      gen.g.push_back(f_max[i] * A.col(i));
      gen.unit.push_back(A.col(i) / len);
    }
  }
  Eigen::Matrix3Xd U(3, static_cast<Eigen::Index>(gen.unit.size()));
  for (std::size_t k = 0; k < gen.unit.size(); ++k) U.col(static_cast<Eigen::Index>(k)) = gen.unit[k];
  const Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(U, Eigen::ComputeFullU);
  const auto& s = svd.singularValues();
  for (Eigen::Index k = 0; k < s.size(); ++k)
    if (s[k] > kRankTol * s[0]) ++gen.rank;
  gen.basis = svd.matrixU();
  return gen;
}

// h(n) and h(-n) in one pass; generators within kPlaneTol of the plane of n
// contribute exactly nothing, so a facet through the origin has h = 0.
std::pair<double, double> support_pair(const Generators& gen, const Eigen::Vector3d& n_hat) {
  double h_plus = 0, h_minus = 0;
  for (std::size_t k = 0; k < gen.g.size(); ++k) {
    const double c = n_hat.dot(gen.unit[k]);
    if (c > kPlaneTol) h_plus += n_hat.dot(gen.g[k]);
    else if (c < -kPlaneTol) h_minus -= n_hat.dot(gen.g[k]);
  }
  return {h_plus, h_minus};
}

// Unit facet normals (one of each +- pair) of a rank-3 AMS.
std::vector<Eigen::Vector3d> facet_normals(const Generators& gen) {
  std::vector<Eigen::Vector3d> normals;
  for (std::size_t i = 0; i < gen.unit.size(); ++i)
    for (std::size_t j = i + 1; j < gen.unit.size(); ++j) {
      const Eigen::Vector3d n = gen.unit[i].cross(gen.unit[j]);
      const double len = n.norm();
      if (len > kParallelTol) normals.push_back(n / len);
    }
  return normals;
}

// Edge normals of a rank-2 (flat) AMS, in its plane: perpendicular to each generator.
std::vector<Eigen::Vector3d> edge_normals(const Generators& gen) {
  const Eigen::Vector3d p = gen.basis.col(2);
  std::vector<Eigen::Vector3d> normals;
  for (const auto& u : gen.unit) {
    const Eigen::Vector3d e = p.cross(u - p.dot(u) * p);
    if (e.norm() > kParallelTol) normals.push_back(e.normalized());
  }
  return normals;
}

// min over +-n with s = +-n . u > 0 of h(+-n) / s: the ray from the origin
// along u leaves the AMS through the first of those planes.
double ray_exit(const Generators& gen, const std::vector<Eigen::Vector3d>& normals, const Eigen::Vector3d& u_hat) {
  double t = std::numeric_limits<double>::infinity();
  for (const auto& n : normals) {
    const double s = n.dot(u_hat);
    if (std::abs(s) <= kPlaneTol) continue;
    const auto [h_plus, h_minus] = support_pair(gen, n);
    t = std::min(t, s > 0 ? h_plus / s : h_minus / -s);
  }
  return std::isfinite(t) ? t : 0.0;
}

// The columns fail to span iff some plane through the origin has them all on
// one closed side; with rank 3 such a plane can be turned until it holds two
// independent columns, so only the pair planes need checking (Farkas).
bool spans(const Generators& gen, const std::vector<Eigen::Vector3d>& normals) {
  if (gen.rank < 3) return false;
  for (const auto& n : normals) {
    double above = -1, below = -1;
    for (const auto& u : gen.unit) {
      above = std::max(above, n.dot(u));
      below = std::max(below, -n.dot(u));
    }
    if (above <= kSpanTol || below <= kSpanTol) return false;
  }
  return true;
}

}  // namespace

bool positively_spans(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max) {
  const Generators gen = usable_generators(A, f_max);
  return gen.rank == 3 && spans(gen, facet_normals(gen));
}

double ams_volume(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max) {
  const Generators gen = usable_generators(A, f_max);
  if (gen.rank < 3) return 0.0;
  double v = 0;
  const std::size_t m = gen.g.size();
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 1; j < m; ++j) {
      const Eigen::Vector3d c = gen.g[i].cross(gen.g[j]);
      for (std::size_t k = j + 1; k < m; ++k) v += std::abs(c.dot(gen.g[k]));
    }
  return v;
}

double max_torque_along(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max, const Eigen::Vector3d& u) {
  const double u_len = u.norm();
  if (!(u_len > 0) || !std::isfinite(u_len))
    throw std::invalid_argument("max_torque_along: direction must be a finite non-zero vector");
  const Eigen::Vector3d u_hat = u / u_len;
  const Generators gen = usable_generators(A, f_max);
  switch (gen.rank) {
    case 3: return ray_exit(gen, facet_normals(gen), u_hat);
    case 2: {
      // Flat AMS: directions in its plane get the in-plane answer, all others 0.
      if (std::abs(gen.basis.col(2).dot(u_hat)) > kFlatDirTol) return 0.0;
      return ray_exit(gen, edge_normals(gen), u_hat);
    }
    case 1: {
      // A segment along the line of the generators.
      const Eigen::Vector3d axis = gen.basis.col(0);
      const double c = axis.dot(u_hat);
      if ((u_hat - c * axis).norm() > kFlatDirTol) return 0.0;
      double t = 0;
      for (const auto& g : gen.g) t += std::max(0.0, (c > 0 ? 1.0 : -1.0) * axis.dot(g));
      return t;
    }
    default: return 0.0;
  }
}

double capability_radius(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max) {
  const Generators gen = usable_generators(A, f_max);
  if (gen.rank < 3) return 0.0;
  const auto normals = facet_normals(gen);
  if (!spans(gen, normals)) return 0.0;
  double r = std::numeric_limits<double>::infinity();
  for (const auto& n : normals) {
    const auto [h_plus, h_minus] = support_pair(gen, n);
    r = std::min({r, h_plus, h_minus});
  }
  return r;
}

}  // namespace satlayout::thrusters
