#include "satlayout/core/vector_math.hpp"

#include <cmath>

namespace satlayout {

double safe_norm(const Eigen::Vector3d& v) {
  const double scale = v.cwiseAbs().maxCoeff();
  if (!(scale > 0) || !std::isfinite(scale)) return scale;  // 0, inf or NaN as they are
  return scale * (v / scale).norm();
}

std::optional<Eigen::Vector3d> safe_normalized(const Eigen::Vector3d& v, double min_abs) {
  if (!v.allFinite()) return std::nullopt;
  const double scale = v.cwiseAbs().maxCoeff();
  if (!(scale > min_abs) || !(scale > 0)) return std::nullopt;
  const Eigen::Vector3d u = v / scale;  // largest component is now +-1: squaring cannot overflow
  return u / u.norm();
}

}  // namespace satlayout
