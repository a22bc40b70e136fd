#pragma once
/// \file
/// \brief Modal control of the towed vehicle (Sections 3.3.3, 5.2.2): LQR with Bryson weights
/// on the model (3.75), with the pitch control \f$\eta\f$ alone or with the bending-mode
/// control \f$\xi\f$ as well; gust-to-vertical-velocity frequency response (Figures 5-18 to
/// 5-20) and the frequency, damping and peak gain of the flexible mode.
///
/// The CARE, the Bryson weights, the stabilisability test and the frequency response come from
/// walters::control. Derivation: \ref derivation_towed_vehicle. Tests:
/// tests/towed/test_modal_control.cpp.

#include "walters/towed/towed_state_space.hpp"

#include <Eigen/Dense>

#include <complex>

namespace walters::towed {

/// Bryson maxima of the six states and two controls, and the control weight \f$\rho\f$.
/// The thesis states none of them (Section 5.2.2); nominal_bryson_maxima() documents the
/// project's choice.
struct BrysonMaxima {
  double u{};     ///< m/s
  double w{};     ///< m/s
  double theta{}; ///< rad
  double q{};     ///< rad/s
  double delta{}; ///< rad
  double nu{};    ///< rad/s
  double eta{};   ///< rad
  double xi{};    ///< rad
  double rho{1.0}; ///< weight of the control term
};

/// The project's choice of maxima: \f$u\f$ 1 m/s (1 % of \f$u_0\f$), \f$w\f$ 1.75 m/s
/// (1° of incidence at 100 m/s), \f$\theta\f$ 1°, \f$q\f$ 5°/s, \f$\delta\f$ 0.5°,
/// \f$\nu\f$ 0.35 rad/s (0.5° at 40 rad/s, near the rigid short-period frequency that sets k),
/// \f$\eta = \xi\f$ 8° (the incidence up to which Section 3.2.2 trusts the ring-wing theory),
/// \f$\rho = 1\f$.
///
/// \thesiseq{3.3.3-bryson}
///
/// \return the maxima.
[[nodiscard]] BrysonMaxima nominal_bryson_maxima();

/// Which controls the regulator may use.
enum class ControlSet {
  eta_only,    ///< pitch control \f$\eta\f$ only (no modal control)
  eta_and_xi,  ///< \f$\eta\f$ and the bending-mode control \f$\xi\f$
};

/// An LQR design on the towed model.
struct ModalDesign {
  Eigen::MatrixXd G;                  ///< gain, \f$u = -Gx\f$ (1×6 or 2×6)
  Eigen::MatrixXd A_closed;           ///< \f$A - B G\f$
  Eigen::VectorXcd closed_loop_poles; ///< eigenvalues of \f$A - BG\f$
};

/// LQR with Bryson weights, \f$Q = \mathrm{diag}(1/x_{i\max}^2)\f$ (full-state output
/// \f$C = I\f$), \f$R = \rho\,\mathrm{diag}(1/u_{j\max}^2)\f$, on \f$(A, B)\f$ or
/// \f$(A, B_{:,1})\f$.
///
/// \thesiseq{3.3.3-bryson}
/// \thesiseq{3.3.3-care}
///
/// \param model A, B of Eq. (3.75). \param maxima Bryson maxima (all > 0).
/// \param controls which columns of B are used.
/// \return gain, closed-loop matrix and poles.
/// \throws walters::domain_error on a non-positive maximum; walters::control errors when the
///         CARE has no stabilising solution.
[[nodiscard]] ModalDesign modal_lqr(const StateSpace& model, const BrysonMaxima& maxima,
                                    ControlSet controls);

/// Whether \f$(A, B)\f$ (or \f$(A, B_{:,1})\f$) is stabilisable, by the PBH test of
/// walters::control::is_stabilisable().
///
/// \thesiseq{3.3.3-care}
///
/// \param model A, B. \param controls which columns of B are used.
/// \return true when every not-stable mode is controllable.
[[nodiscard]] bool towed_stabilisable(const StateSpace& model, ControlSet controls);

/// Gust-to-vertical-velocity frequency response \f$w(j\omega)/w_F(j\omega) =
/// e_2^T(j\omega I - A)^{-1}L\f$.
///
/// \thesiseq{3.75}
///
/// \param A system matrix (open or closed loop, 6×6). \param L gust column.
/// \param omega frequencies, rad/s.
/// \return the complex response at each frequency.
/// \throws walters::domain_error naming Figure 5-18 unless A is 6×6, L has 6 entries and all
///         are finite; walters::control errors on a frequency at an eigenvalue of A.
[[nodiscard]] Eigen::VectorXcd gust_to_w_response(const Eigen::MatrixXd& A,
                                                  const Eigen::VectorXd& L,
                                                  const Eigen::VectorXd& omega);

/// The flexible mode of a (closed- or open-loop) towed model and its peak in the gust response.
struct FlexibleMode {
  std::complex<double> eigenvalue; ///< eigenvalue of the mode (upper half plane or real)
  double frequency{};              ///< natural frequency \f$|\lambda|\f$, rad/s
  double damping{};                ///< damping ratio \f$-\mathrm{Re}\lambda/|\lambda|\f$
  double peak_gain_db{};           ///< largest \f$|w/w_F|\f$ in \f$[\omega_n/2, 2\omega_n]\f$, dB (s/m·m/s = 1)
  double peak_frequency{};         ///< where that largest value occurs, rad/s
};

/// Identifies the flexible mode as the eigenvalue whose eigenvector, scaled by the Bryson
/// maxima, has the largest share in \f$\delta\f$ and \f$\nu\f$; if that root is real (an
/// over-damped mode) the mode is it and the real root of next-largest share, with
/// \f$\omega_n = \sqrt{\lambda_1\lambda_2}\f$, \f$\zeta = -(\lambda_1+\lambda_2)/2\omega_n\f$.
/// Returns the frequency, damping, and the gust-response peak near it (400 log-spaced points in
/// \f$[\omega_n/2, 2\omega_n]\f$).
///
/// \thesiseq{3.75}
///
/// \param A system matrix (6×6). \param L gust column. \param maxima state scales.
/// \return the mode.
/// \throws walters::domain_error if A is not 6×6, L has not 6 entries, an entry or a state
///         maximum is not finite and > 0, or no pair can be formed.
[[nodiscard]] FlexibleMode flexible_mode(const Eigen::MatrixXd& A, const Eigen::VectorXd& L,
                                         const BrysonMaxima& maxima);

} // namespace walters::towed
