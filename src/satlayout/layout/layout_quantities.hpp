#pragma once
// The definitions of the layout's derived quantities, shared by the exact
// verifier (layout_verifier) and the smooth model (layout_problem, its
// terms): the length scale L_ref, the moment resolution, the near-wall
// distance and the stability terms g7-g11. The smooth model adds only
// smoothing and derivatives; every formula lives here once.

#include "satlayout/layout/layout_spec.hpp"

#include <Eigen/Dense>

#include <vector>

namespace satlayout::layout {

// Radius of the smallest centred circle around a footprint [m].
double circumradius(const Footprint& f);

// L_ref [m]: the largest circumradius of the domain outlines.
double length_scale(const LayoutSpec& spec);

// Total mass of the placed components [kg].
double component_mass(const LayoutSpec& spec);

// How far the CoM c (x, y) lies outside the CoM box [m]: the larger excess
// of |c − expected| over the tolerance on x and y, 0 inside.
double com_box_excess(const ComBox& box, const Eigen::Vector2d& c);

// The moment resolution a layout's geometric tolerance allows [kg*m^2]:
// max(2 m L tol, 1e-12 I_max), with m the component mass, L = L_ref, tol the
// geometric tolerance and I_max the largest |diagonal entry| of inertia_C
// (docs/layout.md). Principal moments closer than this are equal.
double moment_resolution(const LayoutSpec& spec, const Eigen::Matrix3d& inertia_C);
// The same from its two parts: `base` = 2 m L tol; when `d_inertia` is given
// it receives ∂ε/∂I (a diagonal matrix, non-zero at the entry of I_max).
double moment_resolution(double base, const Eigen::Matrix3d& inertia_C, Eigen::Matrix3d* d_inertia = nullptr);
double moment_resolution_base(const LayoutSpec& spec);

// Distance [m] from the point p (face plane) to a wall of the domain's
// outline: for a circular outline the distance to the circle (any wall),
// for a rectangle the distance to the named side, measured along its
// normal. `grad` receives ∂d/∂p when given.
double near_wall_distance(const Domain& domain, Wall wall, const Eigen::Vector2d& p, Eigen::Vector2d* grad = nullptr);

// A stability term g (dimensionless) and its derivatives by the principal
// moments A = Ixx, B = Iyy, C = Izz.
struct StabilityTerm {
  double value = 0;
  Eigen::Vector3d d_moments = Eigen::Vector3d::Zero();
};

// Stability terms g7..g11 (normalised, eq. 15-17 as in Table 15) for the
// diagonal of the inertia tensor; region A has no g11 (4 values).
std::vector<StabilityTerm> stability_terms_with_derivatives(StabilityRegion region, double Ixx, double Iyy, double Izz);
std::vector<double> stability_terms(StabilityRegion region, double Ixx, double Iyy, double Izz);

}  // namespace satlayout::layout
