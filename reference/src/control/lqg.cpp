#include "walters/control/lqg.hpp"

#include "walters/control/kalman.hpp"
#include "walters/control/lqr.hpp"
#include "walters/error.hpp"
#include "validate.hpp"


namespace walters::control {

LqgResult lqg(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& c,
              const Eigen::MatrixXd& q, const Eigen::MatrixXd& r, const Eigen::MatrixXd& g,
              const Eigen::MatrixXd& w, const Eigen::MatrixXd& v) {
  constexpr const char* ref = "Section 6.2 LQG";
  detail::require_nonempty_square(ref, "A", a);
  if (c.cols() != a.rows() || c.rows() == 0)
    throw dimension_error(ref, "mismatched shapes",
                          "C must be px" + std::to_string(a.rows()) + " with p >= 1, got " + detail::shape(c));
  const LqrResult reg = lqr(a, b, q, r);
  const KalmanResult est = kalman(a, g, c, w, v);
  LqgResult out;
  out.K = reg.G;
  out.L = est.L;
  out.X = reg.K;
  out.P = est.P;
  out.controller.A = a - b * out.K - out.L * c;
  out.controller.B = out.L;
  out.controller.C = -out.K;
  out.controller.D = Eigen::MatrixXd::Zero(b.cols(), c.rows());
  const Eigen::Index n = a.rows();
  Eigen::MatrixXd loop(2 * n, 2 * n);
  loop << a, -b * out.K, out.L * c, out.controller.A;
  out.closed_loop_poles = detail::spectrum(loop);
  return out;
}

LqgResult lqg_ltr(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& c,
                  const Eigen::MatrixXd& q, const Eigen::MatrixXd& r, const Eigen::MatrixXd& g,
                  const Eigen::MatrixXd& w, const Eigen::MatrixXd& v, double q_ltr) {
  constexpr const char* ref = "Section 6.2 LQG/LTR";
  check::non_negative(ref, "q_ltr", q_ltr);
  detail::require_nonempty_square(ref, "A", a);
  if (b.rows() != a.rows() || g.rows() != a.rows())
    throw dimension_error(ref, "mismatched shapes",
                          "B and G must have " + std::to_string(a.rows()) + " rows, got " + detail::shape(b) + " and " +
                              detail::shape(g));
  detail::require_shape(ref, "W", w, g.cols(), g.cols());
  detail::require_finite(ref, "W", w); // checked here: kalman() sees the augmented diag(W, q_ltr I)
  const Eigen::Index qn = g.cols(), m = b.cols();
  Eigen::MatrixXd ga(a.rows(), qn + m);
  ga << g, b;
  Eigen::MatrixXd wa = Eigen::MatrixXd::Zero(qn + m, qn + m);
  wa.topLeftCorner(qn, qn) = w;
  wa.bottomRightCorner(m, m) = q_ltr * Eigen::MatrixXd::Identity(m, m);
  return lqg(a, b, c, q, r, ga, wa, v);
}

} // namespace walters::control
