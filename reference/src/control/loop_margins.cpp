#include "walters/control/loop_margins.hpp"

#include "walters/control/synthesis_errors.hpp"
#include "validate.hpp"


#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

namespace walters::control {

namespace {
using Eigen::MatrixXcd;
using Eigen::MatrixXd;

bool stable(const MatrixXcd& m) {
  if (m.size() == 0) return true; // no state, nothing to destabilise
  return linalg::complex_eigenvalues(m).real().maxCoeff() < 0.0;
}

// |Im lambda| of the eigenvalue of largest real part: at a stability boundary, the frequency
// (rad/s) at which the loop crosses the imaginary axis.
double axis_frequency(const MatrixXcd& m) {
  const Eigen::VectorXcd ev = linalg::complex_eigenvalues(m);
  Eigen::Index at = 0;
  (void)ev.real().maxCoeff(&at);
  // A real crossing (omega = 0) computed in complex arithmetic carries an imaginary part of
  // rounding size: below 1e-8 ||M||_F it is 0.
  const double w = std::abs(ev(at).imag());
  return w <= 1e-8 * m.norm() ? 0.0 : w;
}

// Smallest parameter t in (t_ok, t_bad] at which `unstable(t)` holds, by bisection, given that
// t_ok is stable and t_bad is not.
template <class F> double boundary(F&& is_stable, double t_ok, double t_bad) {
  for (int i = 0; i < 80 && std::abs(t_bad - t_ok) > 1e-10 * std::max(std::abs(t_ok), std::abs(t_bad)); ++i) {
    const double mid = 0.5 * (t_ok + t_bad);
    (is_stable(mid) ? t_ok : t_bad) = mid;
  }
  return 0.5 * (t_ok + t_bad);
}
} // namespace

LoopMargins loop_margins(const StateSpace& loop) {
  constexpr const char* ref = "Section 6.2 loop margins";
  check_state_space(ref, "loop", loop);
  const Eigen::Index m = loop.B.cols();
  if (loop.C.rows() != m)
    throw dimension_error(ref, "mismatched shapes", "loop must be square (m x m), got D " + detail::shape(loop.D));
  if (loop.D.cwiseAbs().maxCoeff() != 0.0)
    throw dimension_error(ref, "loop not strictly proper", "loop.D must be zero, got max |D_ij| = " +
                                                               detail::fmt(loop.D.cwiseAbs().maxCoeff()));
  const MatrixXd closed = loop.A - loop.B * loop.C;
  const double worst = detail::spectrum(closed).real().maxCoeff();
  if (!(worst < 0.0))
    throw unstable_system_error(ref, "nominal closed loop not stable",
                                "loop.A - loop.B loop.C must be Hurwitz (every eigenvalue with real part < 0), got "
                                "largest real part " + detail::fmt(worst));
  LoopMargins out;
  out.worst_gain_upper = std::numeric_limits<double>::infinity();
  out.worst_phase_margin_deg = std::numeric_limits<double>::infinity();
  const double inf = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < m; ++i) {
    const MatrixXd bc = loop.B.col(i) * loop.C.row(i);
    const MatrixXd base = closed + bc;
    const auto at_gain = [&](double k) { return stable((base - k * bc).cast<std::complex<double>>()); };
    const auto gain_matrix = [&](double k) { return MatrixXcd((base - k * bc).cast<std::complex<double>>()); };
    const auto phase_matrix = [&](double deg) {
      const std::complex<double> e = std::polar(1.0, -deg * std::numbers::pi / 180.0);
      return MatrixXcd(base.cast<std::complex<double>>() - e * bc.cast<std::complex<double>>());
    };
    const auto at_phase = [&](double deg) { return stable(phase_matrix(deg)); };
    LoopChannelMargins ch;
    // Upper gain: scan log10 k in (0, 6].
    ch.gain_upper = inf;
    ch.gain_upper_frequency = inf;
    ch.gain_lower_frequency = inf;
    ch.phase_margin_frequency = inf;
    double prev = 1.0;
    for (int j = 1; j <= 120; ++j) {
      const double k = std::pow(10.0, 6.0 * j / 120.0);
      if (!at_gain(k)) {
        ch.gain_upper = boundary(at_gain, prev, k);
        ch.gain_upper_frequency = axis_frequency(gain_matrix(ch.gain_upper));
        break;
      }
      prev = k;
    }
    // Lower gain: scan log10 k in [-6, 0), then k = 0.
    ch.gain_lower = 0.0;
    prev = 1.0;
    bool found = false;
    for (int j = 1; j <= 120 && !found; ++j) {
      const double k = std::pow(10.0, -6.0 * j / 120.0);
      if (!at_gain(k)) {
        ch.gain_lower = boundary(at_gain, prev, k);
        found = true;
      }
      prev = k;
    }
    if (!found && !at_gain(0.0)) ch.gain_lower = boundary(at_gain, prev, 0.0), found = true;
    if (found && base.size() > 0) ch.gain_lower_frequency = axis_frequency(gain_matrix(ch.gain_lower));
    // Phase: scan 0.5 deg steps to 180 deg.
    ch.phase_margin_deg = inf;
    double pprev = 0.0;
    for (int j = 1; j <= 360; ++j) {
      const double deg = 0.5 * j;
      if (!at_phase(deg)) {
        ch.phase_margin_deg = boundary(at_phase, pprev, deg);
        ch.phase_margin_frequency = axis_frequency(phase_matrix(ch.phase_margin_deg));
        break;
      }
      pprev = deg;
    }
    out.worst_gain_upper = std::min(out.worst_gain_upper, ch.gain_upper);
    out.worst_gain_lower = std::max(out.worst_gain_lower, ch.gain_lower);
    out.worst_phase_margin_deg = std::min(out.worst_phase_margin_deg, ch.phase_margin_deg);
    out.channels.push_back(ch);
  }
  return out;
}

} // namespace walters::control
