#include "walters/control/lqr_margins.hpp"
#include "walters/linalg/lapack.hpp"

#include "hessenberg_response.hpp"
#include "validate.hpp"
#include "walters/control/errors.hpp"
#include "walters/control/frequency_response.hpp"
#include "walters/error.hpp"


#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

namespace walters::control {

namespace {
constexpr const char* lqr_margins_ref = "Section 3.3.3 LQR margins";
using cd = std::complex<double>;
constexpr double inf = std::numeric_limits<double>::infinity();

// Smallest singular value of a 1x1 or 2x2 matrix in closed form (scaled by its largest entry:
// sigma_max^2 = (|F|_F^2 + sqrt(|F|_F^4 - 4|det F|^2))/2, sigma_min = |det F|/sigma_max, both to
// the absolute accuracy eps |F| of an SVD); an SVD (zgesdd) otherwise.
template <class Matrix> double smallest_singular_value_2x2(const Matrix& f) {
  const double scale = f.cwiseAbs().maxCoeff();
  if (!(scale > 0.0)) return 0.0;
  const Eigen::Matrix2cd g = f / scale;
  const double fro2 = g.squaredNorm();
  const double det = std::abs(g(0, 0) * g(1, 1) - g(0, 1) * g(1, 0));
  const double smax = std::sqrt(0.5 * (fro2 + std::sqrt(std::max(0.0, fro2 * fro2 - 4.0 * det * det))));
  return scale * det / smax;
}

double smallest_singular_value(const Eigen::MatrixXcd& f) {
  if (f.rows() == 1 && f.cols() == 1) return std::abs(f(0, 0));
  if (f.rows() != 2 || f.cols() != 2) return linalg::complex_singular_values(f)(f.rows() - 1);
  return smallest_singular_value_2x2(f);
}

// sigma_min(L^T (I + L(j w)) L^-T) for one or two inputs (L^T upper triangular), the products
// written out in the order of the general m x m evaluation (no temporaries per frequency).
double small_return_difference(const Eigen::MatrixXd& lt, const Eigen::MatrixXd& lt_inv, const Eigen::MatrixXcd& l) {
  if (l.rows() == 1) {
    const cd one_plus = l(0, 0) + 1.0;
    return std::abs(cd{(lt(0, 0) * one_plus.real()) * lt_inv(0, 0), (lt(0, 0) * one_plus.imag()) * lt_inv(0, 0)});
  }
  const auto scale = [](double r, cd z) { return cd{r * z.real(), r * z.imag()}; };
  Eigen::Matrix2cd ipl = l;
  ipl(0, 0) += 1.0;
  ipl(1, 1) += 1.0;
  Eigen::Matrix2cd t, f;
  for (int j = 0; j < 2; ++j) { // t = L^T (I + L), L^T(1, 0) = 0
    t(0, j) = scale(lt(0, 0), ipl(0, j)) + scale(lt(0, 1), ipl(1, j));
    t(1, j) = scale(lt(1, 1), ipl(1, j));
  }
  for (int i = 0; i < 2; ++i) { // f = t L^-T, L^-T(1, 0) = 0
    f(i, 0) = scale(lt_inv(0, 0), t(i, 0));
    f(i, 1) = scale(lt_inv(0, 1), t(i, 0)) + scale(lt_inv(1, 1), t(i, 1));
  }
  return smallest_singular_value_2x2(f);
}

bool hurwitz_c(const Eigen::MatrixXcd& m) {
  return (linalg::complex_eigenvalues(m).real().array() < 0.0).all();
}

// Bisection for a sign change of f between w0 and w1.
template <class F> double bisect(F&& f, double w0, double w1) {
  double f0 = f(w0);
  for (int it = 0; it < 60; ++it) {
    const double wm = 0.5 * (w0 + w1);
    const double fm = f(wm);
    if ((fm > 0) == (f0 > 0)) {
      w0 = wm;
      f0 = fm;
    } else {
      w1 = wm;
    }
  }
  return 0.5 * (w0 + w1);
}

double cabs1(cd z) { return std::abs(z.real()) + std::abs(z.imag()); }

// l_i(j w) of a two-input loop from L(j w), the other loop j closed:
// l_i = L_ii - L_ij L_ji / (1 + L_jj). False when the rounding of that formula could exceed
// 1e4 eps max(1, |l_i|) (cancellation, or 1 + L_jj near 0): the caller evaluates l_i directly.
bool channel_from_full_loop(const Eigen::MatrixXcd& l, Eigen::Index i, cd& li) {
  const Eigen::Index j = 1 - i;
  const cd den = 1.0 + l(j, j);
  const double den_size = cabs1(den);
  if (!(den_size > 0.0)) return false;
  const cd term = (l(i, j) * l(j, i)) / den;
  li = l(i, i) - term;
  const double bound = cabs1(l(i, i)) + cabs1(term) * (2.0 + (1.0 + cabs1(l(j, j))) / den_size);
  return std::isfinite(bound) && bound <= 1e4 * std::max(1.0, cabs1(li));
}
} // namespace

LqrMargins lqr_margins(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& g,
                       const Eigen::MatrixXd& r, const Eigen::VectorXd& omega) {
  detail::require_nonempty_square(lqr_margins_ref, "A", a);
  const Eigen::Index n = a.rows();
  if (b.rows() != n || b.cols() == 0)
    throw dimension_error(lqr_margins_ref, "mismatched shapes", "B must have " + std::to_string(n) + " rows, got " + detail::shape(b));
  const Eigen::Index m = b.cols();
  detail::require_shape(lqr_margins_ref, "G", g, m, n);
  detail::require_shape(lqr_margins_ref, "R", r, m, m);
  detail::require_finite(lqr_margins_ref, "A", a);
  detail::require_finite(lqr_margins_ref, "B", b);
  detail::require_finite(lqr_margins_ref, "G", g);
  detail::require_finite(lqr_margins_ref, "R", r);
  detail::require_finite(lqr_margins_ref, "omega", omega);
  detail::require_r_spd(lqr_margins_ref, r);
  if (omega.size() < 2 || !(omega(0) > 0.0))
    throw walters::domain_error(lqr_margins_ref, "omega must have >= 2 positive increasing entries, got " +
                                         std::to_string(omega.size()) + " entries" +
                                         (omega.size() ? ", the first " + format_value(omega(0)) : ""));
  for (Eigen::Index k = 1; k < omega.size(); ++k)
    if (!(omega(k) > omega(k - 1)))
      throw walters::domain_error(lqr_margins_ref, "omega must be increasing, got " + format_value(omega(k)) +
                                           " after " + format_value(omega(k - 1)));
  const Eigen::MatrixXd acl = a - b * g;
  if (!hurwitz_c(acl.cast<cd>()))
    throw convergence_error(lqr_margins_ref, "closed loop not stabilising", "A - B G is not Hurwitz");

  LqrMargins out;
  out.r_diagonal = (r - Eigen::MatrixXd(r.diagonal().asDiagonal())).norm() == 0.0;
  // Return difference with R^{1/2} = L^T of R = L L^T.
  Eigen::VectorXd grid(omega.size() + 1);
  grid << 0.0, omega;
  const Eigen::LLT<Eigen::MatrixXd> llt(detail::symmetric_part(r));
  const Eigen::MatrixXd lt = llt.matrixU(); // L^T
  const Eigen::MatrixXd lt_inv = lt.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(m, m));
  const bool a_singular_at_zero = linalg::rank(a) < n;
  const Eigen::VectorXd grid_l = a_singular_at_zero ? Eigen::VectorXd(omega) : grid;
  const Eigen::Index offset = a_singular_at_zero ? 0 : 1; // grid_l(k + offset) = omega(k)
  const double omega_max = omega(omega.size() - 1);

  // Each channel's loop l_i, broken at input i with the other inputs closed.
  struct Channel {
    Eigen::MatrixXd ai, bi, gi;
    detail::HessenbergResponse response;
    std::vector<cd> l; // l_i(j omega_k)
  };
  std::vector<Channel> loops;
  loops.reserve(static_cast<std::size_t>(m));
  for (Eigen::Index i = 0; i < m; ++i) {
    const Eigen::MatrixXd bi = b.col(i), gi = g.row(i);
    const Eigen::MatrixXd ai = acl + bi * gi; // all loops closed except loop i
    loops.push_back({ai, bi, gi, detail::HessenbergResponse(ai, bi, gi, Eigen::MatrixXd::Zero(1, 1)), {}});
    loops.back().l.resize(static_cast<std::size_t>(omega.size()));
  }
  Eigen::MatrixXcd one(1, 1);
  const auto direct = [&](Channel& ch, double w) {
    ch.response.checked_at(w, omega_max, one);
    return one(0, 0);
  };

  // One pass over the grid: L(j w) of the full loop, its return difference, and from it each
  // channel's l_i (m = 1: l_1 = L; m = 2: channel_from_full_loop(); else evaluated directly).
  detail::HessenbergResponse full(a, b, g, Eigen::MatrixXd::Zero(m, m));
  out.min_return_difference = inf;
  const Eigen::MatrixXcd ltc = lt.cast<cd>(), lt_invc = lt_inv.cast<cd>();
  constexpr int batch = detail::HessenbergResponse::max_batch;
  Eigen::MatrixXcd lb[batch], ipl(m, m), tmp(m, m), f(m, m);
  for (Eigen::Index k0 = 0; k0 < grid_l.size(); k0 += batch) {
    const int count = static_cast<int>(std::min<Eigen::Index>(batch, grid_l.size() - k0));
    full.checked_batch(grid_l.data() + k0, count, omega_max, lb);
    for (int b = 0; b < count; ++b) {
      const Eigen::Index k = k0 + b;
      const Eigen::MatrixXcd& lk = lb[b];
      const double s = m <= 2 ? small_return_difference(lt, lt_inv, lk) : [&] {
        ipl = lk;
        ipl.diagonal().array() += 1.0;
        tmp.noalias() = ltc * ipl;
        f.noalias() = tmp * lt_invc;
        return smallest_singular_value(f);
      }();
      if (s < out.min_return_difference) {
        out.min_return_difference = s;
        out.omega_at_min = grid_l(k);
      }
      if (k < offset) continue;
      const auto q = static_cast<std::size_t>(k - offset);
      for (Eigen::Index i = 0; i < m; ++i) {
        auto& ch = loops[static_cast<std::size_t>(i)];
        if (m == 1) ch.l[q] = lk(0, 0);
        else if (m != 2 || !channel_from_full_loop(lk, i, ch.l[q])) ch.l[q] = direct(ch, omega(k - offset));
      }
    }
  }

  out.guaranteed_margins_hold = out.min_return_difference >= 1.0 - 1e-9;
  for (Eigen::Index i = 0; i < m; ++i) {
    auto& loop = loops[static_cast<std::size_t>(i)];
    const auto loop_at = [&](double w) {
      loop.response.checked_at(w, std::abs(w), one);
      return one(0, 0);
    };
    ChannelMargins ch;
    ch.gain_lower = 0.0;
    ch.gain_upper = inf;
    ch.phase_margin_deg = inf;
    const auto add_gain = [&](cd l) {
      if (!(l.real() < 0.0)) return;
      const double kc = -1.0 / l.real();
      if (kc < 1.0) ch.gain_lower = std::max(ch.gain_lower, kc);
      else ch.gain_upper = std::min(ch.gain_upper, kc);
    };
    // omega = 0 (l(0) real) when A_i is invertible.
    if (linalg::rank(loop.ai) == n) add_gain(loop_at(0.0));
    for (Eigen::Index k = 0; k + 1 < omega.size(); ++k) {
      const cd l0 = loop.l[static_cast<std::size_t>(k)], l1 = loop.l[static_cast<std::size_t>(k + 1)];
      if ((l0.imag() > 0) != (l1.imag() > 0) && (l0.real() < 0 || l1.real() < 0)) {
        const double wc = bisect([&](double w) { return loop_at(w).imag(); }, omega(k), omega(k + 1));
        add_gain(loop_at(wc));
      }
      if ((std::norm(l0) > 1.0) != (std::norm(l1) > 1.0)) {
        const double wc = bisect([&](double w) { return std::abs(loop_at(w)) - 1.0; }, omega(k), omega(k + 1));
        const double ph = std::abs(std::arg(loop_at(wc))) * 180.0 / std::numbers::pi;
        ch.phase_margin_deg = std::min(ch.phase_margin_deg, 180.0 - ph);
      }
    }
    // Direct checks at the guaranteed limits.
    const auto stable_with = [&](cd factor) {
      Eigen::MatrixXcd e = Eigen::MatrixXcd::Identity(m, m);
      e(i, i) = factor;
      return hurwitz_c(a.cast<cd>() - b.cast<cd>() * e * g.cast<cd>());
    };
    const double phi = 60.0 * (1.0 - 1e-6) * std::numbers::pi / 180.0;
    ch.stable_at_guarantee = stable_with(0.5 * (1.0 + 1e-6)) && stable_with(1e6) &&
                             stable_with(std::polar(1.0, phi)) && stable_with(std::polar(1.0, -phi));
    out.guaranteed_margins_hold = out.guaranteed_margins_hold && ch.stable_at_guarantee &&
                                  ch.gain_lower <= 0.5 * (1.0 + 1e-6) && ch.gain_upper == inf &&
                                  ch.phase_margin_deg >= 60.0 * (1.0 - 1e-6);
    out.channels.push_back(ch);
  }
  return out;
}

LqrMargins lqr_margins(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& g,
                       const Eigen::MatrixXd& r) {
  detail::require_nonempty_square(lqr_margins_ref, "A", a);
  detail::require_finite(lqr_margins_ref, "A", a);
  detail::require_shape(lqr_margins_ref, "G", g, b.cols(), a.rows());
  detail::require_finite(lqr_margins_ref, "B", b);
  detail::require_finite(lqr_margins_ref, "G", g);
  if (b.rows() != a.rows())
    throw dimension_error(lqr_margins_ref, "mismatched shapes", "B must have " + std::to_string(a.rows()) + " rows, got " + detail::shape(b));
  Eigen::VectorXd mags(2 * a.rows());
  mags << linalg::eigenvalues(a).cwiseAbs(),
      linalg::eigenvalues(Eigen::MatrixXd(a - b * g)).cwiseAbs();
  double lo = inf, hi = 0.0;
  for (Eigen::Index k = 0; k < mags.size(); ++k)
    if (mags(k) > 0.0) {
      lo = std::min(lo, mags(k));
      hi = std::max(hi, mags(k));
    }
  if (!(hi > 0.0)) lo = hi = 1.0;
  return lqr_margins(a, b, g, r, logspace_omega(1e-3 * lo, 1e3 * hi, 4000));
}

} // namespace walters::control
