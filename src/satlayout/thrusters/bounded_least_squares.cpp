#include "satlayout/thrusters/bounded_least_squares.hpp"

#include <array>
#include <cmath>

namespace satlayout::thrusters {
namespace {

enum class Bound : unsigned char { lower, upper, free };
using FreeMatrix = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 3>;
using FreeVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1>;

// argmin |Af z - rhs| for k <= 3 independent columns: normal equations by
// Cholesky (fast), QR with column pivoting when they are nearly dependent.
FreeVector free_least_squares(const FreeMatrix& Af, const Eigen::Vector3d& rhs) {
  const int k = static_cast<int>(Af.cols());
  // The k x k normal equations padded to a fixed 3 x 3 with a scaled identity.
  Eigen::Matrix3d gram = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  double trace = 0;
  for (int i = 0; i < k; ++i) {
    for (int j = 0; j < k; ++j) gram(i, j) = Af.col(i).dot(Af.col(j));
    atb[i] = Af.col(i).dot(rhs);
    trace += gram(i, i);
  }
  for (int i = k; i < 3; ++i) gram(i, i) = trace / k;
  const Eigen::LLT<Eigen::Matrix3d> llt(gram);
  if (llt.info() == Eigen::Success) {
    const Eigen::Vector3d d = llt.matrixLLT().diagonal();
    if (d.minCoeff() > 1e-6 * d.maxCoeff()) return llt.solve(atb).head(k);
  }
  return Eigen::ColPivHouseholderQR<FreeMatrix>(Af).solve(rhs);
}

}  // namespace

int bounded_least_squares(const TorqueMatrix& A, const ThrustVector& u, const Eigen::Vector3d& b, ThrustVector& F,
                          const bool* start_at_upper) {
  const int n = static_cast<int>(A.cols());
  F.setZero(n);
  std::array<Bound, kMaxThrusters> state;
  std::array<bool, kMaxThrusters> excluded{};
  state.fill(Bound::lower);
  if (start_at_upper)
    for (int j = 0; j < n; ++j)
      if (start_at_upper[j] && u[j] > 0) {
        state[j] = Bound::upper;
        F[j] = u[j];
      }
  std::array<int, 3> free_idx{};
  int nfree = 0;

  double scale = b.norm();
  double col_max = 0;
  for (int j = 0; j < n; ++j) {
    const double c = A.col(j).norm();
    col_max = std::max(col_max, c);
    scale = std::max(scale, u[j] * c);
  }
  if (!(scale > 0) || !(col_max > 0)) return 0;
  const double res_tol = 1e-14 * scale;
  const double grad_tol = 1e-13 * scale * col_max;

  const auto remove_free = [&](int k) {
    free_idx[k] = free_idx[nfree - 1];
    --nfree;
  };

  int outer = 0;
  const int max_outer = 4 * n + 12;
  for (; outer < max_outer; ++outer) {
    const Eigen::Vector3d r = b - A * F;
    if (r.norm() <= res_tol) break;
    // Most violated KKT condition among the variables at a bound.
    int best = -1;
    double best_val = grad_tol;
    for (int j = 0; j < n; ++j) {
      if (state[j] == Bound::free || excluded[j] || !(u[j] > 0)) continue;
      const double w = A.col(j).dot(r);
      const double v = state[j] == Bound::lower ? w : -w;
      if (v > best_val) {
        best_val = v;
        best = j;
      }
    }
    if (best < 0 || nfree == 3) break;
    const Bound started_at = state[best];
    state[best] = Bound::free;
    free_idx[nfree++] = best;

    bool first = true;
    for (int inner = 0; inner < 3 * n + 6 && nfree > 0; ++inner) {
      Eigen::Vector3d rhs = b;
      for (int j = 0; j < n; ++j)
        if (state[j] != Bound::free && F[j] != 0) rhs -= F[j] * A.col(j);
      FreeMatrix Af(3, nfree);
      for (int k = 0; k < nfree; ++k) Af.col(k) = A.col(free_idx[k]);
      const FreeVector z = free_least_squares(Af, rhs);
      if (first) {
        first = false;
        // Round-off can make a freed variable want to leave the box at once:
        // put it back and try the next candidate (Lawson & Hanson's safeguard).
        int k_new = nfree - 1;
        const double zt = z[k_new];
        if ((started_at == Bound::lower && zt <= 0) || (started_at == Bound::upper && zt >= u[best])) {
          state[best] = started_at;
          remove_free(k_new);
          excluded[best] = true;
          break;
        }
      }
      bool inside = true;
      for (int k = 0; k < nfree; ++k) {
        const int j = free_idx[k];
        if (z[k] < 0 || z[k] > u[j]) inside = false;
      }
      if (inside) {
        for (int k = 0; k < nfree; ++k) F[free_idx[k]] = z[k];
        excluded.fill(false);
        break;
      }
      // Step from F toward z as far as the box allows.
      double alpha = 1;
      int hit = -1;
      for (int k = 0; k < nfree; ++k) {
        const int j = free_idx[k];
        double a = 1;
        if (z[k] < 0)
          a = F[j] / (F[j] - z[k]);
        else if (z[k] > u[j])
          a = (u[j] - F[j]) / (z[k] - F[j]);
        if (a < alpha) {
          alpha = a;
          hit = k;
        }
      }
      alpha = std::max(alpha, 0.0);
      for (int k = 0; k < nfree; ++k) F[free_idx[k]] += alpha * (z[k] - F[free_idx[k]]);
      // Variables that reached a bound leave the free set (the one that set alpha at least).
      for (int k = nfree - 1; k >= 0; --k) {
        const int j = free_idx[k];
        const double tiny = 1e-14 * std::max(u[j], 1e-300);
        if (k == hit || F[j] <= tiny || F[j] >= u[j] - tiny) {
          const bool to_upper = (k == hit) ? z[k] > u[j] : F[j] >= u[j] - tiny;
          F[j] = to_upper ? u[j] : 0.0;
          state[j] = to_upper ? Bound::upper : Bound::lower;
          remove_free(k);  // swaps in an entry already visited (k runs downward)
        }
      }
      excluded.fill(false);
    }
  }
  return outer;
}

}  // namespace satlayout::thrusters
