#include "walters/control/parametric_stability.hpp"

#include "walters/control/synthesis_errors.hpp"
#include "walters/error.hpp"
#include "walters/linalg/lapack.hpp"
#include "validate.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace walters::control {

namespace {
using Eigen::Index;
using Eigen::MatrixXd;

constexpr const char* ref = "Section 6.2 stability interval";

// Pencil eigenvalues whose imaginary part is at most this multiple of max(1, |Re|) count as real
// (a real double root splits into a close complex pair); extra candidates cost only a check.
constexpr double real_tolerance = 1e-6;
// Beyond |tau| = resolution (tau: the parameter step in units of ||A(p0)||_F / ||A1||_F), A(p0)
// holds fewer than 8 significant digits of A(p): roots farther out are not used.
constexpr double resolution = 1e8;

Index pair_index(Index p, Index q) { return p * (p - 1) / 2 + q; }

MatrixXd bialternate_unchecked(const MatrixXd& a) {
  const Index n = a.rows(), m = n * (n - 1) / 2;
  MatrixXd out = MatrixXd::Zero(m, m);
  for (Index r = 1; r < n; ++r)
    for (Index s = 0; s < r; ++s) {
      const Index col = pair_index(r, s);
      // A e_r ^ e_s: sum_i a_ir e_i ^ e_s.
      for (Index i = 0; i < n; ++i) {
        if (i > s) out(pair_index(i, s), col) += a(i, r);
        else if (i < s) out(pair_index(s, i), col) -= a(i, r);
      }
      // e_r ^ A e_s: sum_i a_is e_r ^ e_i.
      for (Index i = 0; i < n; ++i) {
        if (i < r) out(pair_index(r, i), col) += a(i, s);
        else if (i > r) out(pair_index(i, r), col) -= a(i, s);
      }
    }
  return out;
}

// Real roots tau of det(m + tau n) = 0 (pencil (m, -n)), appended to `out`.
void real_roots(const MatrixXd& m, const MatrixXd& n, std::vector<double>& out) {
  if (m.rows() == 0) return;
  const linalg::GeneralizedEigenvalues g = linalg::generalized_eigenvalues(m, -n);
  for (Index i = 0; i < g.beta.size(); ++i) {
    if (!(g.beta(i) > 0.0)) continue; // infinite (or indeterminate) eigenvalue
    const double re = g.alpha(i).real() / g.beta(i), im = g.alpha(i).imag() / g.beta(i);
    if (std::isfinite(re) && std::abs(re) <= resolution && std::abs(im) <= real_tolerance * std::max(1.0, std::abs(re)))
      out.push_back(re);
  }
}

} // namespace

MatrixXd bialternate_sum(const MatrixXd& a) {
  detail::require_nonempty_square(ref, "A", a);
  detail::require_finite(ref, "A", a);
  return bialternate_unchecked(a);
}

StabilityInterval affine_stability_interval(const MatrixXd& a0, const MatrixXd& a1, double p0) {
  detail::require_nonempty_square(ref, "A0", a0);
  detail::require_shape(ref, "A1", a1, a0.rows(), a0.cols());
  detail::require_finite(ref, "A0", a0);
  detail::require_finite(ref, "A1", a1);
  if (!std::isfinite(p0)) throw domain_error(ref, "design point p0 must be finite, got " + format_value(p0));
  const MatrixXd m = a0 + p0 * a1;
  detail::require_finite_result(ref, "A(p0) = A0 + p0 A1", m);
  {
    const double abscissa = linalg::eigenvalues(m).real().maxCoeff();
    if (!(abscissa < 0.0))
      throw unstable_system_error(ref, "system not stable at the design point",
                                  "A0 + p0 A1 must be Hurwitz at p0 = " + format_value(p0) +
                                      ", got an eigenvalue with real part " + format_value(abscissa));
  }
  StabilityInterval out;
  const double a1_norm = a1.stableNorm();
  if (a1_norm == 0.0) return out;
  // The answer does not depend on the state coordinates: work in those that balance A(p0)
  // (D^-1 A D, D powers of 2), and with A(p0 + scale tau) = m + tau n, ||n||_F = ||m||_F.
  const linalg::Balanced bal = linalg::balance(m);
  const MatrixXd& m_bal = bal.A;
  const MatrixXd a1_bal = bal.scale.cwiseInverse().asDiagonal() * a1 * bal.scale.asDiagonal();
  const double scale = m_bal.stableNorm() / a1_bal.stableNorm();
  const MatrixXd n = scale * a1_bal;
  out.resolved_lower = p0 - resolution * scale;
  out.resolved_upper = p0 + resolution * scale;
  std::vector<double> tau;
  real_roots(m_bal, n, tau);                                       // through s = 0
  real_roots(bialternate_unchecked(m_bal), bialternate_unchecked(n), tau); // through +-j omega
  std::sort(tau.begin(), tau.end());
  std::vector<double> roots;
  for (double t : tau)
    if (roots.empty() || t - roots.back() > 1e-12 * std::max(1.0, std::abs(t))) roots.push_back(t);
  const auto matrix = [&](double t) { return MatrixXd(m_bal + t * n); };
  const auto parameter = [&](double t) { return p0 + scale * t; };
  // Between consecutive roots the number of eigenvalues with Re > 0 is constant: count it at one
  // point of each segment (the midpoints; beyond the outer roots, one unit of tau further).
  const std::size_t k = roots.size();
  std::vector<Index> unstable(k + 1);
  std::size_t home = k; // the segment of p0 (tau = 0)
  for (std::size_t i = 0; i <= k; ++i) {
    const double t = k == 0 ? 0.0
                     : i == 0 ? std::max(roots[0] - std::max(1.0, std::abs(roots[0])), -resolution)
                     : i == k ? std::min(roots[k - 1] + std::max(1.0, std::abs(roots[k - 1])), resolution)
                              : 0.5 * (roots[i - 1] + roots[i]);
    unstable[i] = (linalg::eigenvalues(matrix(t)).real().array() > 0.0).count();
    if (home == k && (i == k || roots[i] > 0.0)) home = i;
  }
  if (unstable[home] != 0)
    throw convergence_error(ref, "roots and sampled stability disagree",
                            "A(p) is Hurwitz at p0 = " + format_value(p0) + " but has " + std::to_string(unstable[home]) +
                                " eigenvalues with Re > 0 at a point between p0 and the nearest real roots of the pencils");
  // A root across which the count changes is an axis crossing; the eigenvalue closest to the axis
  // there gives its frequency.
  const auto frequency = [&](double t) {
    const Eigen::VectorXcd ev = linalg::eigenvalues(matrix(t));
    Index at = 0;
    ev.real().cwiseAbs().minCoeff(&at);
    return std::abs(ev(at).imag());
  };
  for (std::size_t i = 0; i < k; ++i)
    if (unstable[i] != unstable[i + 1]) out.crossings.push_back({parameter(roots[i]), frequency(roots[i])});
  for (std::size_t i = home; i < k; ++i)
    if (unstable[i + 1] != 0) {
      out.upper = parameter(roots[i]);
      out.upper_frequency = frequency(roots[i]);
      break;
    }
  for (std::size_t i = home; i > 0; --i)
    if (unstable[i - 1] != 0) {
      out.lower = parameter(roots[i - 1]);
      out.lower_frequency = frequency(roots[i - 1]);
      break;
    }
  return out;
}

} // namespace walters::control
