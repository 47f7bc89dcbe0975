#pragma once
// The smooth heat-flux density for an optimiser (docs/thermal.md, "Smooth
// density and its penalty"): the uniform kernel of flux_density.hpp with its
// edges softened over a width w (each grown edge ramps from full to zero by
// a C¹ smoothstep across [−w/2, w/2]), sampled at the centres of a grid of
// the panel and normalised on that grid so that each unit's samples carry
// exactly its power. The penalty is the squared excess over the limit
// integrated over the grid, Φ = h_u h_v Σ_k max(0, q_k − limit)²
// [W²/m²], with its gradient in every unit's centre (u, v) and angle.

#include "satlayout/thermal/flux_density.hpp"

#include <Eigen/Dense>

#include <vector>

namespace satlayout::thermal {

struct SmoothFluxSettings {
  double edge_width = 0.02;  //!< [m] w
  double grid_step = 0.01;   //!< [m] the largest grid spacing (the panel is split into whole cells)
};

// Every broken rule at "<prefix>.<field>".
void validate(const SmoothFluxSettings& s, const std::string& prefix);

class SmoothFluxTerm {
 public:
  SmoothFluxTerm(const FluxPanel& panel, double limit, const SmoothFluxSettings& settings);

  // Φ for these sources; with `gradient`, ∂Φ/∂(u, v, angle) per source
  // (resized to the sources). Sources of no power or without a sample in
  // their spread add nothing.
  double evaluate(const std::vector<FluxSource>& sources, std::vector<Eigen::Vector3d>* gradient = nullptr);

  // The sampled density of the last evaluate [W/m^2]: rows along v, columns along u.
  const Eigen::MatrixXd& field() const { return field_; }
  Eigen::Vector2d sample_point(int column, int row) const;
  Eigen::Vector2d spacing() const { return step_; }

 private:
  struct Sample {
    int index;             // row * columns + column
    double phi;            // the kernel's shape there
    Eigen::Vector3d dphi;  // its derivative in the source's (u, v, angle)
  };
  void sample_source(const FluxSource& s, std::vector<Sample>& out) const;

  FluxPanel panel_;
  double limit_;
  SmoothFluxSettings settings_;
  Eigen::Vector2i count_;
  Eigen::Vector2d step_;
  Eigen::MatrixXd field_;
  std::vector<std::vector<Sample>> samples_;  // per source, reused between evaluations
};

}  // namespace satlayout::thermal
