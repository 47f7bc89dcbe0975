#pragma once
// Vector helpers that stay finite for any finite input.

#include <Eigen/Dense>

#include <optional>

namespace satlayout {

// The Euclidean length computed without overflow or underflow: the vector is
// scaled by its largest component before squaring. Finite for every finite v
// whose true length is representable.
double safe_norm(const Eigen::Vector3d& v);

// v / |v|, scaling before squaring, so [0, 1e308, 1e308] gives [0, 0.707,
// 0.707] and not NaN or zero. nullopt when v is not finite or when its
// largest component is not above min_abs (a zero-length vector).
std::optional<Eigen::Vector3d> safe_normalized(const Eigen::Vector3d& v, double min_abs = 0.0);

}  // namespace satlayout
