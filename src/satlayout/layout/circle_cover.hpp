#pragma once
// The finite circle method (study L, SPEC §3.3): a box footprint is covered
// by circles, each circumscribing one cell of an na x nb division of the
// rectangle (the interior, which sets no accuracy, by a coarser division). The union of the circles contains the box, so
// circles that do not overlap (or stay inside a domain) prove that the boxes
// do not either; the price is the bulge, how far the circles reach beyond the
// box's edges. The count is the smallest grid whose bulge is within the
// requested accuracy.

#include <Eigen/Dense>

#include <vector>

namespace satlayout::layout {

struct LocalCircle {
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();  //!< [m] centre in the part's own axes
  double radius = 0;                                 //!< [m]
};

struct CircleGrid {
  int na = 1, nb = 1;  // cells along the box's x and y
  double bulge = 0;    //!< [m] largest distance a circle reaches beyond the box edge
};

// Smallest grid (fewest circles) over a box of sides a (x) and b (y) whose
// bulge is <= accuracy; accuracy > 0.
CircleGrid choose_circle_grid(double a, double b, double accuracy);

// Circles covering the box (centred on its centre): that grid's ring of
// boundary cells, and a coarser grid over the interior.
std::vector<LocalCircle> cover_box(double a, double b, double accuracy);

}  // namespace satlayout::layout
