#include "walters/control/state_space.hpp"

#include "walters/control/lyapunov.hpp"
#include "walters/control/synthesis_errors.hpp"
#include "walters/error.hpp"
#include "balance.hpp"
#include "validate.hpp"


#include <string>

namespace walters::control {

namespace {
// allow_static: a controller without states (A 0x0, B 0xp, C mx0) is accepted.
void check_system(const char* ref, const std::string& name, const StateSpace& s, bool allow_static) {
  const bool is_static = allow_static && s.A.rows() == 0 && s.A.cols() == 0;
  if (!is_static && (s.A.rows() == 0 || s.A.rows() != s.A.cols()))
    throw dimension_error(ref, "mismatched shapes",
                          name + (allow_static ? ".A must be square (0x0 for a static gain), got "
                                               : ".A must be square and non-empty, got ") +
                              detail::shape(s.A));
  const Eigen::Index n = s.A.rows();
  const Eigen::Index m = s.D.cols(), p = s.D.rows();
  if (m == 0 || p == 0)
    throw dimension_error(ref, "mismatched shapes", name + ".D must have at least one row and column, got " +
                                                        detail::shape(s.D));
  detail::require_shape(ref, name + ".B", s.B, n, m);
  detail::require_shape(ref, name + ".C", s.C, p, n);
  detail::require_finite(ref, name + ".A", s.A);
  detail::require_finite(ref, name + ".B", s.B);
  detail::require_finite(ref, name + ".C", s.C);
  detail::require_finite(ref, name + ".D", s.D);
}
} // namespace

void check_state_space(const char* reference, const char* name, const StateSpace& sys) {
  constexpr const char* self = "Section 6.2 state space";
  if (reference == nullptr)
    throw walters::domain_error(self, "reference must be a non-null string, got nullptr");
  if (name == nullptr)
    throw walters::domain_error(self, "name must be a non-null string, got nullptr");
  if (*reference == '\0') throw walters::domain_error(self, "reference must be a non-empty string, got \"\"");
  if (*name == '\0') throw walters::domain_error(self, "name must be a non-empty string, got \"\"");
  check_system(reference, name, sys, false);
}

StateSpace close_loop(const StateSpace& plant, const StateSpace& controller, Eigen::Index inputs_w,
                      Eigen::Index outputs_z) {
  constexpr const char* ref = "Section 6.2 closed loop";
  check_system(ref, "plant", plant, false);
  check_system(ref, "controller", controller, true);
  const Eigen::Index n = plant.A.rows(), nk = controller.A.rows();
  const Eigen::Index mw = inputs_w, pz = outputs_z;
  const Eigen::Index mu = plant.B.cols() - mw, py = plant.C.rows() - pz;
  if (mw < 0 || pz < 0 || mu < 1 || py < 1)
    throw dimension_error(ref, "mismatched shapes",
                          "inputs_w must be in [0, " + std::to_string(plant.B.cols() - 1) + "] and outputs_z in [0, " +
                              std::to_string(plant.C.rows() - 1) + "], got " + std::to_string(inputs_w) + ", " +
                              std::to_string(outputs_z));
  if (controller.D.rows() != mu || controller.D.cols() != py)
    throw dimension_error(ref, "mismatched shapes",
                          "controller must map " + std::to_string(py) + " outputs to " + std::to_string(mu) +
                              " inputs, got D " + detail::shape(controller.D));
  const Eigen::MatrixXd bw = plant.B.leftCols(mw), bu = plant.B.rightCols(mu);
  const Eigen::MatrixXd cz = plant.C.topRows(pz), cy = plant.C.bottomRows(py);
  const Eigen::MatrixXd dzw = plant.D.topLeftCorner(pz, mw), dzu = plant.D.topRightCorner(pz, mu);
  const Eigen::MatrixXd dyw = plant.D.bottomLeftCorner(py, mw), dyu = plant.D.bottomRightCorner(py, mu);
  const Eigen::MatrixXd& dk = controller.D;
  const Eigen::MatrixXd ill = Eigen::MatrixXd::Identity(mu, mu) - dk * dyu;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(ill);
  if (!lu.isInvertible() || lu.rcond() < 1e-12)
    throw convergence_error(ref, "ill-posed loop",
                            "I - D_K D_22 must be invertible (rcond >= 1e-12), got rcond " + detail::fmt(lu.rcond()));
  // Eigen's LU solve binds a reference to the data of an empty right-hand side (UB for a
  // static controller with no states, or no disturbance inputs): solve only non-empty ones.
  const auto solve = [&](const Eigen::MatrixXd& rhs) {
    return rhs.size() == 0 ? Eigen::MatrixXd(Eigen::MatrixXd::Zero(mu, rhs.cols())) : Eigen::MatrixXd(lu.solve(rhs));
  };
  const Eigen::MatrixXd ux = solve(dk * cy), uk = solve(controller.C), uw = solve(dk * dyw);
  const Eigen::MatrixXd yx = cy + dyu * ux, yk = dyu * uk, yw = dyw + dyu * uw;
  StateSpace out;
  out.A.resize(n + nk, n + nk);
  out.A << plant.A + bu * ux, bu * uk, controller.B * yx, controller.A + controller.B * yk;
  out.B.resize(n + nk, mw);
  out.B << bw + bu * uw, controller.B * yw;
  out.C.resize(pz, n + nk);
  out.C << cz + dzu * ux, dzu * uk;
  out.D = dzw + dzu * uw;
  return out;
}

StateSpace plant_input_loop(const StateSpace& plant, const StateSpace& controller) {
  constexpr const char* ref = "Section 6.2 loop at the plant input";
  check_system(ref, "plant", plant, false);
  check_system(ref, "controller", controller, true);
  if (plant.D.cwiseAbs().maxCoeff() != 0.0)
    throw dimension_error(ref, "plant not strictly proper",
                          "plant.D must be zero, got max |D_ij| = " + detail::fmt(plant.D.cwiseAbs().maxCoeff()));
  const Eigen::Index n = plant.A.rows(), nk = controller.A.rows(), m = plant.B.cols(), p = plant.C.rows();
  if (controller.D.rows() != m || controller.D.cols() != p)
    throw dimension_error(ref, "mismatched shapes",
                          "controller must map " + std::to_string(p) + " outputs to " + std::to_string(m) +
                              " inputs, got D " + detail::shape(controller.D));
  StateSpace l;
  l.A = Eigen::MatrixXd::Zero(n + nk, n + nk);
  l.A.topLeftCorner(n, n) = plant.A;
  l.A.bottomLeftCorner(nk, n) = controller.B * plant.C;
  l.A.bottomRightCorner(nk, nk) = controller.A;
  l.B = Eigen::MatrixXd::Zero(n + nk, m);
  l.B.topRows(n) = plant.B;
  l.C.resize(m, n + nk);
  l.C << -controller.D * plant.C, -controller.C;
  l.D = Eigen::MatrixXd::Zero(m, m);
  return l;
}

Eigen::VectorXcd poles(const StateSpace& sys) {
  constexpr const char* ref = "Section 6.2 poles";
  detail::require_nonempty_square(ref, "sys.A", sys.A);
  detail::require_finite(ref, "sys.A", sys.A);
  return detail::spectrum(sys.A);
}

double h2_norm(const StateSpace& sys) {
  constexpr const char* ref = "Section 6.2 H2 norm";
  check_system(ref, "sys", sys, false);
  if (sys.D.cwiseAbs().maxCoeff() != 0.0)
    throw dimension_error(ref, "not strictly proper",
                          "sys.D must be zero for a finite H2 norm, got max |D_ij| = " + detail::fmt(sys.D.cwiseAbs().maxCoeff()));
  const Eigen::VectorXcd ev = detail::spectrum(sys.A);
  const double worst = ev.real().maxCoeff();
  if (!(worst < 0.0))
    throw unstable_system_error(ref, "system not stable",
                                "sys.A must be Hurwitz (every eigenvalue with real part < 0), got largest real part " +
                                    detail::fmt(worst));
  // ||G||_2 = ||B||_F ||C||_F ||C^ (sI - A)^-1 B^||_2 with B^, C^ of unit norm: B B^T and
  // C P C^T would overflow for entries near 1e154 although the norm itself may be finite.
  // On balanced state coordinates (the norm is invariant; the Lyapunov solve's singularity
  // test then does not see the states' units).
  const Eigen::VectorXd d = detail::state_balance(sys.A, sys.B, sys.C);
  const Eigen::MatrixXd ab = detail::balance_similarity(sys.A, d);
  const Eigen::MatrixXd bb = d.cwiseInverse().asDiagonal() * sys.B, cb = sys.C * d.asDiagonal();
  const double bn = bb.stableNorm(), cn = cb.stableNorm();
  if (bn == 0.0 || cn == 0.0) return 0.0;
  const Eigen::MatrixXd b = bb / bn, c = cb / cn;
  const Eigen::MatrixXd p = solve_lyapunov(ab.transpose(), b * b.transpose());
  const double t = (c * p * c.transpose()).trace();
  return detail::require_finite_result(ref, "the H2 norm", bn * cn * std::sqrt(std::max(t, 0.0)));
}

} // namespace walters::control
