#include "walters/ride/covariance.hpp"

#include "../input_checks.hpp"

#include "walters/control/lyapunov.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <complex>
#include <string>

namespace walters::ride {

namespace {
constexpr const char* covariance_ref = "covariance analysis";

void check_system(const char* name, const control::StateSpace& s) {
  const std::string n(name);
  if (s.A.rows() != s.A.cols())
    throw domain_error(covariance_ref, n + ".A must be square, got " + detail::shape_of(s.A));
  detail::require_shape(covariance_ref, n + ".B", s.B, s.A.rows(), s.B.cols());
  detail::require_shape(covariance_ref, n + ".C", s.C, s.C.rows(), s.A.rows());
  detail::require_shape(covariance_ref, n + ".D", s.D, s.C.rows(), s.B.cols());
  detail::finite_entries(covariance_ref, n + ".A", s.A);
  detail::finite_entries(covariance_ref, n + ".B", s.B);
  detail::finite_entries(covariance_ref, n + ".C", s.C);
  detail::finite_entries(covariance_ref, n + ".D", s.D);
}

void check_hurwitz(const Eigen::MatrixXd& a) {
  if (a.rows() == 0) return;
  const double re = a.eigenvalues().real().maxCoeff();
  if (!(re < 0.0))
    throw domain_error(covariance_ref, "sys.A must be Hurwitz (all eigenvalues in the left half plane), got largest real part " +
                                format_value(re));
}
} // namespace

CovarianceResponse covariance_response(const control::StateSpace& sys, const Eigen::MatrixXd& intensity) {
  check_system("sys", sys);
  if (sys.A.rows() < 1) throw domain_error(covariance_ref, "sys must have at least one state, got 0");
  detail::require_shape(covariance_ref, "intensity W", intensity, sys.B.cols(), sys.B.cols());
  detail::finite_entries(covariance_ref, "intensity W", intensity);
  if (!intensity.isApprox(intensity.transpose(), 1e-12) && (intensity - intensity.transpose()).norm() > 0.0)
    throw domain_error(covariance_ref, "intensity W must be symmetric, got asymmetry " +
                                format_value((intensity - intensity.transpose()).norm()));
  if (intensity.rows() > 0) {
    const double lmin = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(intensity).eigenvalues().minCoeff();
    if (lmin < -1e-12 * std::max(1.0, intensity.norm()))
      throw domain_error(covariance_ref, "intensity W must be positive semidefinite, got eigenvalue " + format_value(lmin));
  }
  if (sys.D.size() > 0 && sys.D.cwiseAbs().maxCoeff() > 0.0)
    throw domain_error(covariance_ref, "sys.D must be zero (white noise fed through has infinite variance), got max |D| " +
                                format_value(sys.D.cwiseAbs().maxCoeff()));
  check_hurwitz(sys.A);
  CovarianceResponse r;
  const Eigen::MatrixXd q = sys.B * intensity * sys.B.transpose();
  r.state = control::solve_lyapunov(sys.A.transpose(), q);
  r.output = sys.C * r.state * sys.C.transpose();
  r.output = 0.5 * (r.output + r.output.transpose()).eval();
  r.rms = r.output.diagonal().cwiseMax(0.0).cwiseSqrt();
  detail::finite_result_entries(covariance_ref, "state covariance", r.state);
  detail::finite_result_entries(covariance_ref, "output covariance", r.output);
  return r;
}

control::StateSpace acceleration_output(const control::StateSpace& sys, const Eigen::MatrixXd& positions) {
  check_system("sys", sys);
  detail::require_shape(covariance_ref, "positions H", positions, positions.rows(), sys.A.rows());
  detail::finite_entries(covariance_ref, "positions H", positions);
  const Eigen::MatrixXd hb = positions * sys.B;
  const double scale = std::max(1.0, positions.norm() * sys.B.norm());
  if (hb.size() > 0 && hb.cwiseAbs().maxCoeff() > 1e-12 * scale)
    throw domain_error(covariance_ref, "positions H must not be driven directly (H B = 0), got max |H B| " +
                                format_value(hb.cwiseAbs().maxCoeff()));
  control::StateSpace a{sys.A, sys.B, positions * sys.A * sys.A, positions * sys.A * sys.B};
  detail::finite_result_entries(covariance_ref, "H A^2", a.C);
  detail::finite_result_entries(covariance_ref, "H A B", a.D);
  return a;
}

control::StateSpace cascade(const control::StateSpace& first, const control::StateSpace& second) {
  check_system("first", first);
  check_system("second", second);
  if (second.B.cols() != first.C.rows())
    throw domain_error(covariance_ref, "second must have as many inputs as first has outputs (" + std::to_string(first.C.rows()) +
                                "), got " + std::to_string(second.B.cols()));
  const Eigen::Index n1 = first.A.rows(), n2 = second.A.rows();
  control::StateSpace s;
  s.A = Eigen::MatrixXd::Zero(n1 + n2, n1 + n2);
  s.A.topLeftCorner(n1, n1) = first.A;
  s.A.bottomLeftCorner(n2, n1) = second.B * first.C;
  s.A.bottomRightCorner(n2, n2) = second.A;
  s.B.resize(n1 + n2, first.B.cols());
  s.B << first.B, second.B * first.D;
  s.C.resize(second.C.rows(), n1 + n2);
  s.C << second.D * first.C, second.C;
  s.D = second.D * first.D;
  detail::finite_result_entries(covariance_ref, "cascade A", s.A);
  detail::finite_result_entries(covariance_ref, "cascade B", s.B);
  detail::finite_result_entries(covariance_ref, "cascade C", s.C);
  detail::finite_result_entries(covariance_ref, "cascade D", s.D);
  return s;
}

double periodic_rms(const control::StateSpace& sys, const std::vector<double>& harmonics, double amplitude,
                    double fundamental) {
  check_system("sys", sys);
  if (sys.B.cols() != 1 || sys.C.rows() != 1)
    throw domain_error(covariance_ref, "sys must have one input and one output, got " + std::to_string(sys.B.cols()) + " and " +
                                std::to_string(sys.C.rows()));
  if (harmonics.size() < 2)
    throw domain_error(covariance_ref, "harmonics must list c_0 and at least c_1, got " + std::to_string(harmonics.size()) + " entries");
  for (std::size_t k = 0; k < harmonics.size(); ++k)
    check::finite(covariance_ref, "harmonics[" + std::to_string(k) + "]", harmonics[k]);
  check::finite(covariance_ref, "amplitude a", amplitude);
  check::positive(covariance_ref, "fundamental Omega", fundamental);
  check_hurwitz(sys.A);
  const Eigen::Index n = sys.A.rows();
  const Eigen::MatrixXcd a = sys.A.cast<std::complex<double>>();
  double sum = 0.0;
  for (std::size_t k = 1; k < harmonics.size(); ++k) {
    if (harmonics[k] == 0.0) continue;
    const std::complex<double> s(0.0, static_cast<double>(k) * fundamental);
    std::complex<double> g = sys.D(0, 0);
    if (n > 0) {
      const Eigen::MatrixXcd m = s * Eigen::MatrixXcd::Identity(n, n) - a;
      g += (sys.C.cast<std::complex<double>>() * m.partialPivLu().solve(sys.B.cast<std::complex<double>>()))(0, 0);
    }
    sum += std::norm(g) * harmonics[k] * harmonics[k] / 2.0;
  }
  return detail::finite_result(covariance_ref, "periodic RMS", std::abs(amplitude) * std::sqrt(sum));
}

} // namespace walters::ride
