#pragma once
// Probes and fuzz cases of walters::control (Section 3.3.3 CARE/LQR toolkit).
#include "arg_probes.hpp"

#include "walters/control/bryson.hpp"
#include "walters/control/care.hpp"
#include "walters/control/care_alternatives.hpp"
#include "walters/control/care_condition.hpp"
#include "walters/control/frequency_response.hpp"
#include "walters/control/lqr.hpp"
#include "walters/control/lqr_margins.hpp"
#include "walters/control/lyapunov.hpp"
#include "walters/control/ordered_schur.hpp"
#include "walters/control/modes_by_continuation.hpp"
#include "walters/control/stabilisability.hpp"
#include "walters/control/time_response.hpp"

namespace walters::args {

/// A small stabilisable, detectable problem: a double integrator with one input.
struct ControlProblem {
  Eigen::MatrixXd A, B, C, D, Q, R;
  ControlProblem() : A(2, 2), B(2, 1), C(1, 2), D(1, 1), Q(Eigen::MatrixXd::Identity(2, 2)), R(1, 1) {
    A << 0.0, 1.0, 0.0, 0.0;
    B << 0.0, 1.0;
    C << 1.0, 0.0;
    D << 0.0;
    R << 1.0;
  }
};

inline Table control_table() {
  namespace ct = walters::control;
  using Eigen::MatrixXd;
  using Eigen::VectorXd;
  using K = Kind;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const ControlProblem p;
  const auto with_nan = [=](MatrixXd m, Eigen::Index i, Eigen::Index j) { m(i, j) = nan; return m; };
  const MatrixXd k = ct::solve_care(p.A, p.B, p.Q, p.R).K;
  const MatrixXd g = ct::lqr(p.A, p.B, p.Q, p.R).G;
  const MatrixXd uncontrollable = (MatrixXd(2, 1) << 1.0, 0.0).finished();
  const MatrixXd diag = (MatrixXd(2, 2) << 1.0, 0.0, 0.0, 2.0).finished();
  const VectorXd omega = ct::logspace_omega(0.1, 10.0, 20);
  const auto fr = ct::frequency_response(p.A - p.B * g, p.B, p.C, p.D, omega);
  const char* care = "Section 3.3.3 CARE";
  const char* pbh = "Section 3.3.3 PBH test";
  Table t{"control", {}, {}};
  t.probes = {
      {"walters::control::bryson_q", "Section 3.3.3 Bryson weights", {"y_max(0)", "got 0"}, [=] { (void)ct::bryson_q(p.C, VectorXd::Zero(1)); }},
      {"walters::control::bryson_q", "Section 3.3.3 Bryson weights", {"y_max must have 1 entries", "got 2"}, [=] { (void)ct::bryson_q(p.C, VectorXd::Ones(2)); }, K::dimension},
      {"walters::control::bryson_q", "Section 3.3.3 Bryson weights", {"C(0,1)", "got nan"}, [=] { (void)ct::bryson_q(with_nan(p.C, 0, 1), VectorXd::Ones(1)); }, K::non_finite},
      {"walters::control::bryson_r", "Section 3.3.3 Bryson weights", {"rho", "got -1"}, [] { (void)ct::bryson_r(VectorXd::Ones(1), -1.0); }},
      {"walters::control::bryson_r", "Section 3.3.3 Bryson weights", {"u_max(0)", "got nan"}, [=] { (void)ct::bryson_r(VectorXd::Constant(1, nan), 1.0); }},
      {"walters::control::bryson_weights", "Section 3.3.3 Bryson weights", {"u_max must have at least one entry", "got 0"}, [=] { (void)ct::bryson_weights(p.C, VectorXd::Ones(1), VectorXd(), 1.0); }},
      {"walters::control::care_residual", care, {"K must be 2x2", "got 1x1"}, [=] { (void)ct::care_residual(p.A, p.B, p.Q, p.R, MatrixXd::Ones(1, 1)); }, K::dimension},
      {"walters::control::care_residual", care, {"K(1,0)", "got nan"}, [=] { (void)ct::care_residual(p.A, p.B, p.Q, p.R, with_nan(k, 1, 0)); }, K::non_finite},
      {"walters::control::care_relative_residual", care, {"R must have its smallest eigenvalue", "got -1"}, [=] { (void)ct::care_relative_residual(p.A, p.B, p.Q, -p.R, k); }, K::control},
      {"walters::control::solve_care", care, {"B must have 2 rows", "got 3x1"}, [=] { (void)ct::solve_care(p.A, MatrixXd::Ones(3, 1), p.Q, p.R); }, K::dimension},
      {"walters::control::solve_care", care, {"A(0,1)", "got nan"}, [=] { (void)ct::solve_care(with_nan(p.A, 0, 1), p.B, p.Q, p.R); }, K::non_finite},
      {"walters::control::solve_care", care, {"Q must be symmetric", "got"}, [=] { MatrixXd q = p.Q; q(0, 1) = 0.5; (void)ct::solve_care(p.A, p.B, q, p.R); }, K::control},
      {"walters::control::solve_care", care, {"options.max_newton_steps", "got -1"}, [=] { ct::CareOptions o; o.max_newton_steps = -1; (void)ct::solve_care(p.A, p.B, p.Q, p.R, o); }},
      {"walters::control::solve_care", care, {"options.residual_tolerance", "got nan"}, [=] { ct::CareOptions o; o.residual_tolerance = nan; (void)ct::solve_care(p.A, p.B, p.Q, p.R, o); }},
      {"walters::control::solve_care", care, {"options.pbh.rank", "got -1"}, [=] { ct::CareOptions o; o.pbh.rank = -1.0; (void)ct::solve_care(p.A, p.B, p.Q, p.R, o); }},
      {"walters::control::solve_care", care, {"options.axis_tolerance", "got -1"}, [=] { ct::CareOptions o; o.axis_tolerance = -1.0; (void)ct::solve_care(p.A, p.B, p.Q, p.R, o); }},
      {"walters::control::solve_care_sign", "Section 3.3.3 CARE (sign function)", {"max_iterations", "got 0"}, [=] { (void)ct::solve_care_sign(p.A, p.B, p.Q, p.R, 0); }},
      {"walters::control::solve_care_sign", "Section 3.3.3 CARE (sign function)", {"R must be 1x1", "got 2x2"}, [=] { (void)ct::solve_care_sign(p.A, p.B, p.Q, diag); }, K::dimension},
      {"walters::control::solve_care_newton_kleinman", "Section 3.3.3 CARE (Newton-Kleinman)", {"G0 must be 1x2", "got 2x2"}, [=] { (void)ct::solve_care_newton_kleinman(p.A, p.B, p.Q, p.R, diag); }, K::dimension},
      {"walters::control::solve_care_newton_kleinman", "Section 3.3.3 CARE (Newton-Kleinman)", {"max_iterations", "got -1"}, [=] { (void)ct::solve_care_newton_kleinman(p.A, p.B, p.Q, p.R, g, -1); }},
      {"walters::control::care_condition_estimate", "Section 3.3.3 CARE condition", {"iterations", "got 0"}, [=] { (void)ct::care_condition_estimate(p.A, p.B, p.Q, p.R, k, 0); }},
      {"walters::control::care_condition_estimate", "Section 3.3.3 CARE condition", {"K must be non-zero", "got"}, [=] { (void)ct::care_condition_estimate(p.A, p.B, p.Q, p.R, MatrixXd::Zero(2, 2)); }},
      {"walters::control::FrequencyResponse::magnitude_db", "Section 3.3.3 frequency response", {"index out of range", "must index", "got (1, 0)"}, [=] { (void)fr.magnitude_db(1, 0); }, K::dimension},
      {"walters::control::FrequencyResponse::phase_deg", "Section 3.3.3 frequency response", {"index", "got (0, -1)"}, [=] { (void)fr.phase_deg(0, -1); }, K::dimension},
      {"walters::control::frequency_response", "Section 3.3.3 frequency response", {"C(0,0)", "got nan"}, [=] { (void)ct::frequency_response(p.A, p.B, with_nan(p.C, 0, 0), p.D, omega); }, K::non_finite},
      {"walters::control::frequency_response", "Section 3.3.3 frequency response", {"C must have 2 columns", "got 1x3"}, [=] { (void)ct::frequency_response(p.A, p.B, MatrixXd::Ones(1, 3), p.D, omega); }, K::dimension},
      {"walters::control::frequency_response", "Section 3.3.3 frequency response", {"omega(2)", "got inf"}, [=] { VectorXd w = omega; w(2) = inf; (void)ct::frequency_response(p.A, p.B, p.C, p.D, w); }, K::non_finite},
      {"walters::control::magnitude_db", "Section 3.3.3 frequency response", {"z.real()", "got nan"}, [=] { (void)ct::magnitude_db({nan, 0.0}); }},
      {"walters::control::phase_deg", "Section 3.3.3 frequency response", {"z.imag()", "got inf"}, [=] { (void)ct::phase_deg({1.0, inf}); }},
      {"walters::control::logspace_omega", "Section 3.3.3 frequency response", {"number of frequencies", "got 1"}, [] { (void)ct::logspace_omega(0.1, 10.0, 1); }},
      {"walters::control::logspace_omega", "Section 3.3.3 frequency response", {"lowest frequency", "got 0"}, [] { (void)ct::logspace_omega(0.0, 10.0, 5); }},
      {"walters::control::lqr", "Section 3.3.3 LQR", {"Q must have its smallest eigenvalue", "got -1"}, [=] { (void)ct::lqr(p.A, p.B, -p.Q, p.R); }, K::control},
      {"walters::control::lqr", "Section 3.3.3 LQR", {"B(1,0)", "got nan"}, [=] { (void)ct::lqr(p.A, with_nan(p.B, 1, 0), p.Q, p.R); }, K::non_finite},
      {"walters::control::optimal_cost", "Eq. (3.92)", {"x0", "got 3"}, [=] { (void)ct::optimal_cost(k, VectorXd::Ones(3)); }, K::dimension},
      {"walters::control::optimal_cost", "Eq. (3.92)", {"x0(0)", "got nan"}, [=] { (void)ct::optimal_cost(k, VectorXd::Constant(2, nan)); }, K::non_finite},
      {"walters::control::lqr_margins", "Section 3.3.3 LQR margins", {"G must be 1x2", "got 2x1"}, [=] { (void)ct::lqr_margins(p.A, p.B, g.transpose(), p.R); }, K::dimension},
      {"walters::control::lqr_margins", "Section 3.3.3 LQR margins", {"omega must", "got"}, [=] { (void)ct::lqr_margins(p.A, p.B, g, p.R, VectorXd::Ones(1)); }},
      {"walters::control::lqr_margins", "Section 3.3.3 LQR margins", {"omega must be increasing", "got 1 after 2"}, [=] { (void)ct::lqr_margins(p.A, p.B, g, p.R, (VectorXd(3) << 0.5, 2.0, 1.0).finished()); }},
      {"walters::control::solve_lyapunov", "Section 3.3.3 Lyapunov equation", {"W must be 2x2", "got 1x1"}, [=] { (void)ct::solve_lyapunov(-diag, MatrixXd::Ones(1, 1)); }, K::dimension},
      {"walters::control::solve_lyapunov", "Section 3.3.3 Lyapunov equation", {"F(1,1)", "got nan"}, [=] { (void)ct::solve_lyapunov(with_nan(diag, 1, 1), diag); }, K::non_finite},
      {"walters::control::stable_ordered_schur", "Section 3.3.3 ordered Schur form", {"M must be square", "got 2x3"}, [] { (void)ct::stable_ordered_schur(MatrixXd::Ones(2, 3)); }, K::dimension},
      {"walters::control::stable_ordered_schur", "Section 3.3.3 ordered Schur form", {"M(0,0)", "got nan"}, [=] { (void)ct::stable_ordered_schur(with_nan(diag, 0, 0)); }, K::non_finite},
      {"walters::control::pbh_controllability", pbh, {"tol.rank", "got -1"}, [=] { (void)ct::pbh_controllability(diag, uncontrollable, false, {-1.0, 1e-8}); }},
      {"walters::control::pbh_controllability", pbh, {"B must have 2 rows", "got 3x1"}, [=] { (void)ct::pbh_controllability(diag, MatrixXd::Ones(3, 1), false); }, K::dimension},
      {"walters::control::pbh_observability", pbh, {"C(0,1)", "got nan"}, [=] { (void)ct::pbh_observability(diag, with_nan(p.C, 0, 1), false); }, K::non_finite},
      {"walters::control::pbh_observability", pbh, {"tol.stability", "got nan"}, [=] { (void)ct::pbh_observability(diag, p.C, true, {1e-8, nan}); }},
      {"walters::control::is_controllable", pbh, {"tol.rank", "got -1"}, [=] { (void)ct::is_controllable(diag, uncontrollable, {-1.0, 1e-8}); }},
      {"walters::control::is_stabilisable", pbh, {"A must be square", "got 2x3"}, [=] { (void)ct::is_stabilisable(MatrixXd::Ones(2, 3), p.B); }, K::dimension},
      {"walters::control::is_observable", pbh, {"C must have 2 columns", "got 1x1"}, [=] { (void)ct::is_observable(diag, MatrixXd::Ones(1, 1)); }, K::dimension},
      {"walters::control::is_detectable", pbh, {"A(1,0)", "got nan"}, [=] { (void)ct::is_detectable(with_nan(diag, 1, 0), p.C); }, K::non_finite},
      {"walters::control::modes_by_continuation", "open-loop modes", {"A(0,1) must be finite", "got nan"}, [=] { (void)ct::modes_by_continuation(with_nan(diag, 0, 1), {{{0}, {"a"}}, {{1}, {"b"}}}); }},
      {"walters::control::modes_by_continuation", "open-loop modes", {"groups must cover every state", "got none"}, [=] { (void)ct::modes_by_continuation(diag, {{{0}, {"a"}}}); }},
      {"walters::control::zoh_discretise", "Section 3.3.3 time response", {"sample interval h", "got 0"}, [=] { (void)ct::zoh_discretise(p.A, p.B, 0.0); }},
      {"walters::control::zoh_discretise", "Section 3.3.3 time response", {"B(0,0)", "got nan"}, [=] { (void)ct::zoh_discretise(p.A, with_nan(p.B, 0, 0), 0.1); }, K::non_finite},
      {"walters::control::simulate_zoh", "Section 3.3.3 time response", {"u(2,0)", "got nan"}, [=] { (void)ct::simulate_zoh(p.A, p.B, p.C, p.D, with_nan(MatrixXd::Ones(4, 1), 2, 0), 0.1); }, K::non_finite},
      {"walters::control::simulate_zoh", "Section 3.3.3 time response", {"D must be 1x1", "got 2x2"}, [=] { (void)ct::simulate_zoh(p.A, p.B, p.C, diag, MatrixXd::Ones(4, 1), 0.1); }, K::dimension},
      {"walters::control::step_response", "Section 3.3.3 time response", {"final time t_end", "got -1"}, [=] { (void)ct::step_response(p.A, p.B, p.C, p.D, 0, -1.0, 0.1); }},
      {"walters::control::step_response", "Section 3.3.3 time response", {"input", "got 1"}, [=] { (void)ct::step_response(p.A, p.B, p.C, p.D, 1, 1.0, 0.1); }, K::dimension},
  };
  const auto pbh_tol = [](Fuzz& f) { return ct::PbhTolerance{f.d(1e-8), f.d(1e-8)}; };
  t.fuzz = {
      {"walters::control::bryson_q", [=](Fuzz& f, Result& r) { r(ct::bryson_q(f.m(p.C), f.v(VectorXd::Ones(1)))); }},
      {"walters::control::bryson_r", [](Fuzz& f, Result& r) { r(ct::bryson_r(f.v(VectorXd::Ones(2)), f.d(1.0))); }},
      {"walters::control::bryson_weights", [=](Fuzz& f, Result& r) { const auto w = ct::bryson_weights(f.m(p.C), f.v(VectorXd::Ones(1)), f.v(VectorXd::Ones(1)), f.d(1.0)); r(w.Q), r(w.R); }},
      {"walters::control::care_residual", [=](Fuzz& f, Result& r) { r(ct::care_residual(f.m(p.A), f.m(p.B), f.m(p.Q), f.m(p.R), f.m(k))); }},
      {"walters::control::care_relative_residual", [=](Fuzz& f, Result& r) { r(ct::care_relative_residual(f.m(p.A), f.m(p.B), f.m(p.Q), f.m(p.R), f.m(k))); }},
      {"walters::control::solve_care", [=](Fuzz& f, Result& r) {
         ct::CareOptions o;
         o.residual_tolerance = f.d(1e-10), o.axis_tolerance = f.d(1e-8), o.max_newton_steps = f.i(10);
         o.balance = f.b(), o.require_detectable = f.b(), o.pbh = pbh_tol(f);
         const auto s = ct::solve_care(f.m(p.A), f.m(p.B), f.m(p.Q), f.m(p.R), o);
         r(s.K), r(s.relative_residual), r(s.closed_loop_poles); }, 40},
      {"walters::control::solve_care_sign", [=](Fuzz& f, Result& r) { const auto s = ct::solve_care_sign(f.m(p.A), f.m(p.B), f.m(p.Q), f.m(p.R), f.i(100)); r(s.K), r(s.relative_residual); }, 40},
      {"walters::control::solve_care_newton_kleinman", [=](Fuzz& f, Result& r) { const auto s = ct::solve_care_newton_kleinman(f.m(p.A), f.m(p.B), f.m(p.Q), f.m(p.R), f.m(g), f.i(100)); r(s.K), r(s.relative_residual); }, 40},
      {"walters::control::care_condition_estimate", [=](Fuzz& f, Result& r) { r(ct::care_condition_estimate(f.m(p.A), f.m(p.B), f.m(p.Q), f.m(p.R), f.m(k), f.i(4))); }, 40},
      {"walters::control::FrequencyResponse::magnitude_db", [=](Fuzz& f, Result& r) { r(fr.magnitude_db(f.i(0), f.i(0))); }},
      {"walters::control::FrequencyResponse::phase_deg", [=](Fuzz& f, Result& r) { r(fr.phase_deg(f.i(0), f.i(0), f.b())); }},
      {"walters::control::frequency_response", [=](Fuzz& f, Result& r) {
         const auto out = ct::frequency_response(f.m(p.A - p.B * g), f.m(p.B), f.m(p.C), f.m(p.D), f.v(omega));
         r(out.omega); for (const auto& v : out.values) r(v); }, 40},
      {"walters::control::magnitude_db", [](Fuzz& f, Result& r) {
         // The one documented infinity of the library: an exact zero is -inf dB.
         const std::complex<double> z{f.d(1.0), f.d(1.0)};
         const double db = ct::magnitude_db(z);
         if (z != 0.0) r(db); }},
      {"walters::control::phase_deg", [](Fuzz& f, Result& r) { r(ct::phase_deg({f.d(1.0), f.d(1.0)})); }},
      {"walters::control::logspace_omega", [](Fuzz& f, Result& r) { r(ct::logspace_omega(f.d(0.1), f.d(10.0), std::min(f.i(20), 50))); }},
      {"walters::control::lqr", [=](Fuzz& f, Result& r) { const auto l = ct::lqr(f.m(p.A), f.m(p.B), f.m(p.Q), f.m(p.R)); r(l.K), r(l.G), r(l.closed_loop_poles), r(l.relative_residual); }, 40},
      {"walters::control::optimal_cost", [=](Fuzz& f, Result& r) { r(ct::optimal_cost(f.m(k), f.v(VectorXd::Ones(2)))); }},
      {"walters::control::lqr_margins", [=](Fuzz& f, Result& r) {
         const auto m = ct::lqr_margins(f.m(p.A), f.m(p.B), f.m(g), f.m(p.R), f.v(omega));
         r(m.min_return_difference), r(m.omega_at_min);
         for (const auto& c : m.channels) r(c.gain_lower); }, 30},
      {"walters::control::solve_lyapunov", [=](Fuzz& f, Result& r) { r(ct::solve_lyapunov(f.m(-diag), f.m(diag))); }},
      {"walters::control::stable_ordered_schur", [=](Fuzz& f, Result& r) { const auto s = ct::stable_ordered_schur(f.m(p.A - p.B * g)); r(s.U), r(s.T), r(s.min_abs_real); }},
      {"walters::control::pbh_controllability", [=](Fuzz& f, Result& r) { const auto o = ct::pbh_controllability(f.m(diag), f.m(uncontrollable), f.b(), pbh_tol(f)); r(o.threshold); }},
      {"walters::control::pbh_observability", [=](Fuzz& f, Result& r) { const auto o = ct::pbh_observability(f.m(diag), f.m(p.C), f.b(), pbh_tol(f)); r(o.threshold); }},
      {"walters::control::modes_by_continuation", [=](Fuzz& f, Result& r) {
         for (const auto& m : ct::modes_by_continuation(f.m(p.A), {{{0}, {"a"}}, {{1}, {"b"}}})) r(m.omega_rad_s), r(m.damping), r(m.poles); }, 30},
      {"walters::control::is_controllable", [=](Fuzz& f, Result&) { (void)ct::is_controllable(f.m(diag), f.m(uncontrollable), pbh_tol(f)); }},
      {"walters::control::is_stabilisable", [=](Fuzz& f, Result&) { (void)ct::is_stabilisable(f.m(diag), f.m(uncontrollable), pbh_tol(f)); }},
      {"walters::control::is_observable", [=](Fuzz& f, Result&) { (void)ct::is_observable(f.m(diag), f.m(p.C), pbh_tol(f)); }},
      {"walters::control::is_detectable", [=](Fuzz& f, Result&) { (void)ct::is_detectable(f.m(diag), f.m(p.C), pbh_tol(f)); }},
      {"walters::control::zoh_discretise", [=](Fuzz& f, Result& r) { const auto z = ct::zoh_discretise(f.m(p.A), f.m(p.B), f.d(0.1)); r(z.Phi), r(z.Gamma); }},
      {"walters::control::simulate_zoh", [=](Fuzz& f, Result& r) {
         const auto s = ct::simulate_zoh(f.m(p.A), f.m(p.B), f.m(p.C), f.m(p.D), f.m(MatrixXd::Ones(5, 1)), f.d(0.1), f.v(VectorXd::Zero(2)));
         r(s.t), r(s.x), r(s.y); }},
      {"walters::control::step_response", [=](Fuzz& f, Result& r) {
         const auto s = ct::step_response(f.m(p.A - p.B * g), f.m(p.B), f.m(p.C), f.m(p.D), f.i(0), std::min(f.d(1.0), 50.0), f.d(0.1));
         r(s.t), r(s.x), r(s.y); }},
  };
  return t;
}

} // namespace walters::args
