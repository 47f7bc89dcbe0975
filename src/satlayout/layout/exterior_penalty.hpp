#pragma once
// The exterior penalty r Σ max(0, g)² of the smooth layout model (SPEC §3.3,
// eq. 21): collects the normalised constraint values g of every term and
// hands back the factor 2 r max(0, g) of ∇g in the gradient. Also keeps the
// summaries the optimiser reports (largest g, deepest overlap in metres,
// largest non-geometric g).

namespace satlayout::layout {

class ExteriorPenalty {
 public:
  // `weight` r; `margin` (normalised) tightens the non-geometric constraints.
  ExteriorPenalty(double weight, double margin) : weight_(weight), margin_(margin) {}

  // A geometric constraint: penetration or excess `depth` [m] normalised by L.
  // Inline: called for every circle pair in contact and every circle.
  double geometric(double depth, double length_ref) {
    if (depth > max_overlap_) max_overlap_ = depth;
    return record(depth / length_ref);
  }
  // Any other normalised constraint g <= 0 (tightened by the margin).
  double other(double g) {
    g += margin_;
    if (g > 0 && g > max_other_) max_other_ = g;
    return record(g);
  }

  double weight() const { return weight_; }
  double sum() const { return sum_; }                  // Σ max(0, g)²
  double max_violation() const { return max_g_; }      // max g, 0 when all hold
  double max_overlap() const { return max_overlap_; }  // [m] 0 when nothing overlaps
  double max_other() const { return max_other_; }

 private:
  double record(double g) {
    if (!(g > 0)) return 0.0;
    sum_ += g * g;
    if (g > max_g_) max_g_ = g;
    return 2 * weight_ * g;
  }
  double weight_, margin_;
  double sum_ = 0, max_g_ = 0, max_overlap_ = 0, max_other_ = 0;
};

}  // namespace satlayout::layout
