#pragma once
/// \file
/// \brief Frequency response \f$G(j\omega) = C(j\omega I - A)^{-1}B + D\f$ of a state-space
///        model, with magnitude (dB) and phase helpers — the form of Figures 5-18 to 5-20.
///
/// Method: one Hessenberg reduction \f$A = PHP^T\f$, then per frequency a pivoted elimination
/// of the Hessenberg system \f$(j\omega I - H)X = P^TB\f$ (\f$O(n^2 m)\f$ per point).
/// Tests: tests/control/test_frequency_response.cpp.

#include <Eigen/Dense>

#include <complex>
#include <vector>

namespace walters::control {

/// \f$G(j\omega_k)\f$ on a frequency vector.
struct FrequencyResponse {
  Eigen::VectorXd omega;                ///< Frequencies \f$\omega_k\f$ (rad/s).
  std::vector<Eigen::MatrixXcd> values; ///< \f$G(j\omega_k)\f$, each \f$p\times m\f$.

  /// \f$20\log_{10}|G_{ij}(j\omega_k)|\f$ for all \f$k\f$.
  /// \param out output index \f$i\f$. \param in input index \f$j\f$.
  /// \return magnitudes in dB (\f$-\infty\f$ at an exact zero).
  /// \throws dimension_error for an index out of range.
  [[nodiscard]] Eigen::VectorXd magnitude_db(Eigen::Index out, Eigen::Index in) const;

  /// Phase \f$\arg G_{ij}(j\omega_k)\f$ in degrees, unwrapped along \f$k\f$ (jumps larger than
  /// 180° removed by multiples of 360°) when `unwrap`, else in \f$(-180, 180]\f$.
  /// \param out output index \f$i\f$. \param in input index \f$j\f$. \param unwrap unwrap or not.
  /// \return phases in degrees.
  /// \throws dimension_error for an index out of range.
  [[nodiscard]] Eigen::VectorXd phase_deg(Eigen::Index out, Eigen::Index in,
                                          bool unwrap = true) const;
};

/// Frequency response \f$G(j\omega) = C(j\omega I - A)^{-1}B + D\f$ of
/// \f$\dot x = Ax + Bu,\ y = Cx + Du\f$ (Section 3.3.3 state-space form).
///
/// \thesiseq{3.3.3-care}
///
/// \param a \f$A\f$ (\f$n\times n\f$). \param b \f$B\f$ (\f$n\times m\f$).
/// \param c \f$C\f$ (\f$p\times n\f$). \param d \f$D\f$ (\f$p\times m\f$).
/// \param omega frequencies in rad/s (finite; any order; any sign).
/// \return the response at each frequency.
/// \throws dimension_error, non_finite_error; convergence_error when \f$j\omega\f$ is (to working
///         precision) an eigenvalue of \f$A\f$.
[[nodiscard]] FrequencyResponse frequency_response(const Eigen::MatrixXd& a,
                                                   const Eigen::MatrixXd& b,
                                                   const Eigen::MatrixXd& c,
                                                   const Eigen::MatrixXd& d,
                                                   const Eigen::VectorXd& omega);

/// \f$20\log_{10}|z|\f$.
/// \param z a complex value. \return the magnitude in dB.
[[nodiscard]] double magnitude_db(std::complex<double> z);

/// \f$\arg z\f$ in degrees, in \f$(-180, 180]\f$.
/// \param z a complex value. \return the phase in degrees.
[[nodiscard]] double phase_deg(std::complex<double> z);

/// Largest `count` logspace_omega() accepts (a grid of 8 MB).
inline constexpr int max_logspace_count = 1 << 20;

/// Logarithmically spaced frequencies \f$\omega_k = 10^{\,a + k(b-a)/(N-1)}\f$.
/// \param lo first frequency \f$>0\f$ (rad/s). \param hi last frequency \f$>\f$ `lo`.
/// \param count number of points, \f$2 \le N \le\f$ max_logspace_count.
/// \return the frequencies.
/// \throws walters::domain_error on a bad range.
[[nodiscard]] Eigen::VectorXd logspace_omega(double lo, double hi, int count);

} // namespace walters::control
