#include "walters/towed/modal_control.hpp"
#include "walters/linalg/lapack.hpp"

#include "walters/control/bryson.hpp"
#include "walters/control/frequency_response.hpp"
#include "walters/control/lqr.hpp"
#include "walters/control/stabilisability.hpp"
#include "../input_checks.hpp"
#include "walters/error.hpp"


#include <algorithm>
#include <cmath>
#include <vector>
#include <numbers>

namespace walters::towed {

namespace {
constexpr const char* modal_control_eq = "Section 3.3.3 Bryson weights";
constexpr double deg = std::numbers::pi / 180.0;
constexpr const char* eq_response = "Figure 5-18 gust response";
constexpr const char* eq_mode = "Eq. (3.75) flexible mode";

void check_maxima(const char* ref, const BrysonMaxima& x, bool controls_too) {
  check::positive(ref, "Bryson maximum maxima.u", x.u);
  check::positive(ref, "Bryson maximum maxima.w", x.w);
  check::positive(ref, "Bryson maximum maxima.theta", x.theta);
  check::positive(ref, "Bryson maximum maxima.q", x.q);
  check::positive(ref, "Bryson maximum maxima.delta", x.delta);
  check::positive(ref, "Bryson maximum maxima.nu", x.nu);
  if (!controls_too) return;
  check::positive(ref, "Bryson maximum maxima.eta", x.eta);
  check::positive(ref, "Bryson maximum maxima.xi", x.xi);
  check::positive(ref, "control weight maxima.rho", x.rho);
}

// A (6x6) and L (6) of the towed model, finite; omega finite.
void check_a_l(const char* ref, const Eigen::MatrixXd& A, const Eigen::VectorXd& L) {
  walters::detail::require_shape(ref, "A", A, 6, 6);
  walters::detail::require_size(ref, "L", L, 6);
  walters::detail::finite_entries(ref, "A", A);
  walters::detail::finite_entries(ref, "L", L);
}

Eigen::MatrixXd control_columns(const StateSpace& model, ControlSet controls) {
  if (controls == ControlSet::eta_only) return model.B.leftCols<1>();
  return model.B;
}
} // namespace

BrysonMaxima nominal_bryson_maxima() {
  return {1.0, 1.75, 1.0 * deg, 5.0 * deg, 0.5 * deg, 0.35, 8.0 * deg, 8.0 * deg, 1.0};
}

ModalDesign modal_lqr(const StateSpace& model, const BrysonMaxima& x, ControlSet controls) {
  check_maxima(modal_control_eq, x, true);
  walters::detail::finite_entries(modal_control_eq, "model.A", model.A);
  walters::detail::finite_entries(modal_control_eq, "model.B", model.B);
  Eigen::VectorXd y_max(6);
  y_max << x.u, x.w, x.theta, x.q, x.delta, x.nu;
  const Eigen::MatrixXd b = control_columns(model, controls);
  Eigen::VectorXd u_max(b.cols());
  u_max(0) = x.eta;
  if (b.cols() == 2) u_max(1) = x.xi;
  const auto w = control::bryson_weights(Eigen::MatrixXd::Identity(6, 6), y_max, u_max, x.rho);
  const Eigen::MatrixXd a = model.A;
  const auto r = control::lqr(a, b, w.Q, w.R);
  ModalDesign d;
  d.G = r.G;
  d.A_closed = a - b * r.G;
  d.closed_loop_poles = r.closed_loop_poles;
  return d;
}

bool towed_stabilisable(const StateSpace& model, ControlSet controls) {
  walters::detail::finite_entries("Section 3.3.3 PBH test", "model.A", model.A);
  walters::detail::finite_entries("Section 3.3.3 PBH test", "model.B", model.B);
  const Eigen::MatrixXd a = model.A;
  return control::is_stabilisable(a, control_columns(model, controls));
}

Eigen::VectorXcd gust_to_w_response(const Eigen::MatrixXd& A, const Eigen::VectorXd& L,
                                    const Eigen::VectorXd& omega) {
  check_a_l(eq_response, A, L);
  walters::detail::finite_entries(eq_response, "omega", omega);
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(1, A.rows());
  c(0, 1) = 1.0;
  const auto fr = control::frequency_response(A, L, c, Eigen::MatrixXd::Zero(1, 1), omega);
  Eigen::VectorXcd out(omega.size());
  for (Eigen::Index i = 0; i < omega.size(); ++i) out(i) = fr.values[static_cast<std::size_t>(i)](0, 0);
  return out;
}

FlexibleMode flexible_mode(const Eigen::MatrixXd& A, const Eigen::VectorXd& L,
                           const BrysonMaxima& x) {
  check_a_l(eq_mode, A, L);
  check_maxima(eq_mode, x, false);
  const linalg::EigenDecomposition es = linalg::eigen_decomposition(A);
  const Eigen::VectorXd scale = (Eigen::VectorXd(6) << x.u, x.w, x.theta, x.q, x.delta, x.nu).finished();
  // Share of each eigenvector (scaled by the maxima) in delta and nu.
  const Eigen::Index n = es.values.size();
  std::vector<double> share(static_cast<std::size_t>(n), -1.0);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto lam = es.values(i);
    if (lam.imag() < -1e-9 * std::abs(lam)) continue; // one of each conjugate pair
    Eigen::VectorXcd v = es.vectors.col(i);
    for (int j = 0; j < 6; ++j) v(j) /= scale(j);
    share[static_cast<std::size_t>(i)] = (std::norm(v(4)) + std::norm(v(5))) / v.squaredNorm();
  }
  const auto first = std::max_element(share.begin(), share.end());
  if (first == share.end() || *first < 0.0)
    throw domain_error("Eq. (3.75)", "flexible mode: no eigenvalue found");
  const auto i1 = static_cast<Eigen::Index>(first - share.begin());
  FlexibleMode mode;
  mode.eigenvalue = es.values(i1);
  if (std::abs(mode.eigenvalue.imag()) > 1e-9 * std::abs(mode.eigenvalue)) {
    mode.frequency = std::abs(mode.eigenvalue);
    mode.damping = -mode.eigenvalue.real() / mode.frequency;
  } else {
    // Over-damped: the mode is the pair of real roots with the two largest shares.
    double best = -1.0;
    Eigen::Index i2 = -1;
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto lam = es.values(i);
      if (i == i1 || std::abs(lam.imag()) > 1e-9 * std::abs(lam)) continue;
      if (share[static_cast<std::size_t>(i)] > best) {
        best = share[static_cast<std::size_t>(i)];
        i2 = i;
      }
    }
    if (i2 < 0) throw domain_error("Eq. (3.75)", "flexible mode: an isolated real root");
    const double l1 = mode.eigenvalue.real(), l2 = es.values(i2).real();
    mode.frequency = std::sqrt(std::abs(l1 * l2));
    mode.damping = -(l1 + l2) / (2.0 * mode.frequency);
  }
  const Eigen::VectorXd om = control::logspace_omega(0.5 * mode.frequency, 2.0 * mode.frequency, 400);
  const Eigen::VectorXcd h = gust_to_w_response(A, L, om);
  if (!std::isfinite(mode.frequency) || !(mode.frequency > 0.0))
    throw domain_error(eq_mode, "flexible mode: natural frequency must be finite and > 0 (A has a "
                                "zero or overflowing eigenvalue), got " +
                                    format_value(mode.frequency));
  mode.peak_gain_db = -1e300;
  for (Eigen::Index i = 0; i < om.size(); ++i) {
    const double db = control::magnitude_db(h(i));
    if (db > mode.peak_gain_db) {
      mode.peak_gain_db = db;
      mode.peak_frequency = om(i);
    }
  }
  walters::detail::finite_result(eq_mode, "damping", mode.damping);
  walters::detail::finite_result(eq_mode, "peak gain (dB)", mode.peak_gain_db);
  return mode;
}

} // namespace walters::towed
