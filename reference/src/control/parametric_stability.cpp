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

// A root is confirmed when an eigenvalue of A(p) lies within this multiple of ||A(p)||_F of the axis.
constexpr double axis_tolerance = 1e-8;
// Pencil eigenvalues whose imaginary part is at most this multiple of max(1, |Re|) count as real
// (a real double root splits into a close complex pair); extra candidates cost only a check.
constexpr double real_tolerance = 1e-6;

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
    if (std::isfinite(re) && std::isfinite(im) && std::abs(im) <= real_tolerance * std::max(1.0, std::abs(re)))
      out.push_back(re);
  }
}

struct Spectrum {
  double abscissa;  // max Re lambda
  double frequency; // |Im| of the eigenvalue attaining it
  double tolerance; // axis_tolerance ||A||_F
};

Spectrum spectrum_at(const MatrixXd& a) {
  const Eigen::VectorXcd ev = linalg::eigenvalues(a);
  Index at = 0;
  const double abscissa = ev.real().maxCoeff(&at);
  return {abscissa, std::abs(ev(at).imag()), axis_tolerance * a.norm()};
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
    const Spectrum s = spectrum_at(m);
    if (!(s.abscissa < 0.0))
      throw unstable_system_error(ref, "system not stable at the design point",
                                  "A0 + p0 A1 must be Hurwitz at p0 = " + format_value(p0) +
                                      ", got an eigenvalue with real part " + format_value(s.abscissa));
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
  std::vector<double> tau;
  real_roots(m_bal, n, tau);                                       // through s = 0
  real_roots(bialternate_unchecked(m_bal), bialternate_unchecked(n), tau); // through +-j omega
  std::sort(tau.begin(), tau.end());
  std::vector<double> roots;
  for (double t : tau)
    if (roots.empty() || t - roots.back() > 1e-12 * std::max(1.0, std::abs(t))) roots.push_back(t);
  const auto at = [&](double t) { return spectrum_at(m_bal + t * n); };
  const auto parameter = [&](double t) { return p0 + scale * t; };

  for (double t : roots) {
    // The eigenvalue closest to the axis (away from p0 it need not be the rightmost one).
    const MatrixXd a = m_bal + t * n;
    const Eigen::VectorXcd ev = linalg::eigenvalues(a);
    Index k = 0;
    ev.real().cwiseAbs().minCoeff(&k);
    if (std::abs(ev(k).real()) <= axis_tolerance * a.norm()) out.crossings.push_back({parameter(t), std::abs(ev(k).imag())});
  }

  // Stability must be constant between consecutive roots: A(p) unstable at t_bad but Hurwitz at
  // t_good on the same side means a root the pencils did not resolve.
  const auto missed = [&](double t_bad, double t_good) {
    throw convergence_error(ref, "roots and sampled stability disagree",
                            "A(p) is not Hurwitz at p = " + format_value(parameter(t_bad)) + " but is at p = " +
                                format_value(parameter(t_good)) + " with no real root of the pencils between them");
  };
  // Walk from p0 outwards in one direction (+1 or -1) until A(p) reaches the axis.
  const auto walk = [&](int dir, double& end, double& frequency) {
    std::vector<double> side;
    for (double t : roots)
      if (dir * t > 0.0) side.push_back(t);
    if (dir < 0) std::reverse(side.begin(), side.end());
    for (std::size_t i = 0; i < side.size(); ++i) {
      const double t = side[i];
      const Spectrum s = at(t);
      if (s.abscissa > s.tolerance) missed(t, 0.5 * (i > 0 ? t + side[i - 1] : t));
      if (s.abscissa >= -s.tolerance) {
        end = parameter(t);
        frequency = s.frequency;
        return;
      }
      const double beyond = i + 1 < side.size() ? 0.5 * (t + side[i + 1]) : t + dir * std::max(1.0, std::abs(t));
      if (!(at(beyond).abscissa < 0.0)) missed(beyond, t);
    }
  };
  walk(+1, out.upper, out.upper_frequency);
  walk(-1, out.lower, out.lower_frequency);
  return out;
}

} // namespace walters::control
