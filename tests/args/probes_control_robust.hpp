#pragma once
// Probes and fuzz cases of the observer-based and robust designs of walters::control (Section
// 6.2 toolkit: state-space helpers, Kalman filter, LQG, LQG/LTR, loop margins, H2 and
// H-infinity norms, H-infinity synthesis). Kept apart from probes_control.hpp (the Section
// 3.3.3 LQR toolkit) because its solvers are costlier to fuzz.
#include "arg_probes.hpp"
#include "hinf_test_plant.hpp"

#include "walters/control/hinf.hpp"
#include "walters/control/kalman.hpp"
#include "walters/control/loop_margins.hpp"
#include "walters/control/lqg.hpp"
#include "walters/control/lqr.hpp"
#include "walters/control/state_space.hpp"
#include "walters/control/synthesis_errors.hpp"

namespace walters::args {

inline Table control_robust_table() {
  namespace ct = walters::control;
  using Eigen::MatrixXd;
  using K = Kind;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const auto m1 = [](double v) { return MatrixXd::Constant(1, 1, v); };
  const auto with = [](MatrixXd m, Eigen::Index i, Eigen::Index j, double v) { m(i, j) = v; return m; };
  // Double integrator with one input, one output (as ControlProblem of probes_control.hpp).
  const MatrixXd a = (MatrixXd(2, 2) << 0.0, 1.0, 0.0, 0.0).finished();
  const MatrixXd b = (MatrixXd(2, 1) << 0.0, 1.0).finished();
  const MatrixXd c = (MatrixXd(1, 2) << 1.0, 0.0).finished();
  const MatrixXd q = MatrixXd::Identity(2, 2), r = m1(1.0), g = b, w = m1(1.0), v = m1(1.0);
  const MatrixXd stable_a = (MatrixXd(2, 2) << 0.0, 1.0, -2.0, -0.4).finished(); // zeta 0.14
  const ct::StateSpace sys{stable_a, b, c, m1(0.0)};
  const ct::StateSpace plant{a, b, c, m1(0.0)};
  const ct::LqgResult lqg = ct::lqg(a, b, c, q, r, g, w, v);
  const ct::StateSpace lqr_loop{a, b, ct::lqr(a, b, q, r).G, m1(0.0)};
  // The scalar H-infinity plant at a = 1 (tests/support; optimal gamma between 2 and 3, so 5 is
  // attainable and 2 is not), as one system (inputs [w1 w2 u], outputs [z1 z2 y]), and the
  // static controller u = -2 y (A empty) that stabilises it.
  const ct::GeneralizedPlant hp = ::scalar_hinf_plant(1.0);
  const ct::StateSpace hp_sys{hp.A, (MatrixXd(1, 3) << 1, 0, 1).finished(), (MatrixXd(3, 1) << 1, 0, 1).finished(),
                              (MatrixXd(3, 3) << 0, 0, 0, 0, 0, 1, 0, 1, 0).finished()};
  const ct::StateSpace gain{MatrixXd(0, 0), MatrixXd(0, 1), MatrixXd(1, 0), m1(-2.0)};
  const auto sys_with = [](ct::StateSpace s, auto change) { change(s); return s; };
  const auto hp_with = [=](auto change) { auto p = hp; change(p); return p; };
  const auto opts_with = [](auto change) { ct::HinfOptions o; change(o); return o; };
  const char* kf = "Section 6.2 Kalman filter";
  const char* hn = "Section 6.2 H-infinity norm";
  const char* hs = "Section 6.2 H-infinity synthesis";
  Table t{"control_robust", {}, {}};
  t.probes = {
      {"walters::control::check_state_space", "Section 6.2 LQG", {"controller.B must be 2x1", "got 3x1"}, [=] { ct::check_state_space("Section 6.2 LQG", "controller", sys_with(sys, [](ct::StateSpace& s) { s.B = MatrixXd::Ones(3, 1); })); }, K::dimension},
      {"walters::control::check_state_space", "Section 6.2 LQG", {"controller.C(0,1) must be finite", "got nan"}, [=] { ct::check_state_space("Section 6.2 LQG", "controller", sys_with(sys, [=](ct::StateSpace& s) { s.C(0, 1) = nan; })); }, K::non_finite},
      {"walters::control::check_state_space", "Eq. (3.92)", {"loop.A must be square and non-empty", "got 2x3"}, [=] { ct::check_state_space("Eq. (3.92)", "loop", sys_with(sys, [](ct::StateSpace& s) { s.A = MatrixXd::Ones(2, 3); })); }, K::dimension},
      {"walters::control::check_state_space", "Section 6.2 LQG", {"plant.D must have at least one row and column", "got 0x0"}, [=] { ct::check_state_space("Section 6.2 LQG", "plant", sys_with(sys, [](ct::StateSpace& s) { s.D = MatrixXd(0, 0); })); }, K::dimension},
      {"walters::control::check_state_space", "Section 6.2 state space", {"reference must be a non-null string", "got nullptr"}, [=] { ct::check_state_space(nullptr, "plant", sys); }},
      {"walters::control::check_state_space", "Section 6.2 state space", {"name must be a non-null string", "got nullptr"}, [=] { ct::check_state_space("Section 6.2 LQG", nullptr, sys); }},
      {"walters::control::close_loop", "Section 6.2 closed loop", {"inputs_w must be in [0, 2]", "got 3, 2"}, [=] { (void)ct::close_loop(hp_sys, gain, 3, 2); }, K::dimension},
      {"walters::control::close_loop", "Section 6.2 closed loop", {"outputs_z", "got 2, -1"}, [=] { (void)ct::close_loop(hp_sys, gain, 2, -1); }, K::dimension},
      {"walters::control::close_loop", "Section 6.2 closed loop", {"controller must map 1 outputs to 1 inputs", "got D 2x1"}, [=] { (void)ct::close_loop(hp_sys, sys_with(gain, [](ct::StateSpace& s) { s.D = MatrixXd::Ones(2, 1); s.C = MatrixXd(2, 0); }), 2, 2); }, K::dimension},
      {"walters::control::close_loop", "Section 6.2 closed loop", {"controller.A must be square", "got 0x3"}, [=] { (void)ct::close_loop(hp_sys, sys_with(gain, [](ct::StateSpace& s) { s.A = MatrixXd(0, 3); }), 2, 2); }, K::dimension},
      {"walters::control::close_loop", "Section 6.2 closed loop", {"plant.D(2,1) must be finite", "got inf"}, [=] { (void)ct::close_loop(sys_with(hp_sys, [=](ct::StateSpace& s) { s.D(2, 1) = inf; }), gain, 2, 2); }, K::non_finite},
      {"walters::control::close_loop", "Section 6.2 closed loop", {"I - D_K D_22 must be invertible", "got rcond 0"}, [=] { (void)ct::close_loop(sys_with(hp_sys, [](ct::StateSpace& s) { s.D(2, 2) = -0.5; }), gain, 2, 2); }, K::control},
      {"walters::control::plant_input_loop", "Section 6.2 loop at the plant input", {"plant.D must be zero", "got max |D_ij| = 0.5"}, [=] { (void)ct::plant_input_loop(sys_with(plant, [](ct::StateSpace& s) { s.D(0, 0) = 0.5; }), lqg.controller); }, K::dimension},
      {"walters::control::plant_input_loop", "Section 6.2 loop at the plant input", {"controller.A(1,1) must be finite", "got nan"}, [=] { (void)ct::plant_input_loop(plant, sys_with(lqg.controller, [=](ct::StateSpace& s) { s.A(1, 1) = nan; })); }, K::non_finite},
      {"walters::control::plant_input_loop", "Section 6.2 loop at the plant input", {"controller must map 1 outputs to 1 inputs", "got D 1x2"}, [=] { (void)ct::plant_input_loop(plant, ct::StateSpace{MatrixXd(0, 0), MatrixXd(0, 2), MatrixXd(1, 0), MatrixXd::Ones(1, 2)}); }, K::dimension},
      {"walters::control::plant_input_loop", "Section 6.2 loop at the plant input", {"controller.A must be square", "got 0x2"}, [=] { (void)ct::plant_input_loop(plant, ct::StateSpace{MatrixXd(0, 2), MatrixXd(0, 1), MatrixXd(1, 0), m1(1.0)}); }, K::dimension},
      {"walters::control::poles", "Section 6.2 poles", {"sys.A must be square and non-empty", "got 0x0"}, [=] { (void)ct::poles(gain); }, K::dimension},
      {"walters::control::poles", "Section 6.2 poles", {"sys.A(1,0) must be finite", "got -inf"}, [=] { (void)ct::poles(sys_with(sys, [=](ct::StateSpace& s) { s.A(1, 0) = -inf; })); }, K::non_finite},
      {"walters::control::h2_norm", "Section 6.2 H2 norm", {"D must be zero", "got max |D_ij| = 1"}, [=] { (void)ct::h2_norm(sys_with(sys, [](ct::StateSpace& s) { s.D(0, 0) = 1.0; })); }, K::dimension},
      {"walters::control::h2_norm", "Section 6.2 H2 norm", {"sys.B must be 2x1", "got 2x2"}, [=] { (void)ct::h2_norm(sys_with(sys, [](ct::StateSpace& s) { s.B = MatrixXd::Ones(2, 2); })); }, K::dimension},
      {"walters::control::h2_norm", "Section 6.2 H2 norm", {"sys.A must be Hurwitz", "got largest real part 0"}, [=] { (void)ct::h2_norm(plant); }, K::control},
      {"walters::control::kalman", kf, {"G must be 2xq with q >= 1", "got 2x0"}, [=] { (void)ct::kalman(a, MatrixXd(2, 0), c, MatrixXd(0, 0), v); }, K::dimension},
      {"walters::control::kalman", kf, {"V must be 1x1", "got 2x2"}, [=] { (void)ct::kalman(a, g, c, w, MatrixXd::Identity(2, 2)); }, K::dimension},
      {"walters::control::kalman", kf, {"W(0,0) must be finite", "got nan"}, [=] { (void)ct::kalman(a, g, c, m1(nan), v); }, K::non_finite},
      {"walters::control::kalman", kf, {"V not positive definite", "V must be symmetric positive definite", "got smallest eigenvalue 0"}, [=] { (void)ct::kalman(a, g, c, w, m1(0.0)); }, K::control},
      {"walters::control::kalman", kf, {"W not positive semidefinite", "W must be", "got smallest eigenvalue -1"}, [=] { (void)ct::kalman(a, g, c, m1(-1.0), v); }, K::control},
      {"walters::control::kalman", kf, {"W not symmetric", "W must be symmetric", "got ||W - W^T||_F"}, [=] { (void)ct::kalman(a, MatrixXd::Identity(2, 2), c, (MatrixXd(2, 2) << 1, 0.5, 0, 1).finished(), v); }, K::control},
      {"walters::control::kalman", kf, {"(A, C) must be detectable", "got mode lambda = 0+0i"}, [=] { (void)ct::kalman(a, g, (MatrixXd(1, 2) << 0.0, 1.0).finished(), w, v); }, K::control},
      {"walters::control::lqg", "Section 6.2 LQG", {"C must be px2 with p >= 1", "got 1x3"}, [=] { (void)ct::lqg(a, b, MatrixXd::Ones(1, 3), q, r, g, w, v); }, K::dimension},
      {"walters::control::lqg", "Section 3.3.3 LQR", {"R must have its smallest eigenvalue", "got 0"}, [=] { (void)ct::lqg(a, b, c, q, m1(0.0), g, w, v); }, K::control},
      {"walters::control::lqg", kf, {"V must be symmetric positive definite", "got smallest eigenvalue -1"}, [=] { (void)ct::lqg(a, b, c, q, r, g, w, m1(-1.0)); }, K::control},
      {"walters::control::lqg", kf, {"G(1,0) must be finite", "got inf"}, [=] { (void)ct::lqg(a, b, c, q, r, with(g, 1, 0, inf), w, v); }, K::non_finite},
      {"walters::control::lqg_ltr", "Section 6.2 LQG/LTR", {"q_ltr must be finite and >= 0", "got -1"}, [=] { (void)ct::lqg_ltr(a, b, c, q, r, g, w, v, -1.0); }},
      {"walters::control::lqg_ltr", "Section 6.2 LQG/LTR", {"q_ltr", "got nan"}, [=] { (void)ct::lqg_ltr(a, b, c, q, r, g, w, v, nan); }},
      {"walters::control::lqg_ltr", "Section 6.2 LQG/LTR", {"B and G must have 2 rows", "got 2x1 and 3x1"}, [=] { (void)ct::lqg_ltr(a, b, c, q, r, MatrixXd::Ones(3, 1), w, v, 1.0); }, K::dimension},
      {"walters::control::lqg_ltr", "Section 6.2 LQG/LTR", {"W must be 1x1", "got 2x2"}, [=] { (void)ct::lqg_ltr(a, b, c, q, r, g, MatrixXd::Identity(2, 2), v, 1.0); }, K::dimension},
      {"walters::control::lqg_ltr", "Section 6.2 LQG/LTR", {"W(0,0) must be finite", "got nan"}, [=] { (void)ct::lqg_ltr(a, b, c, q, r, g, m1(nan), v, 1.0); }, K::non_finite},
      {"walters::control::loop_margins", "Section 6.2 loop margins", {"loop must be square (m x m)", "got D 2x1"}, [=] { (void)ct::loop_margins(ct::StateSpace{stable_a, b, MatrixXd::Identity(2, 2), MatrixXd::Zero(2, 1)}); }, K::dimension},
      {"walters::control::loop_margins", "Section 6.2 loop margins", {"loop.D must be zero", "got max |D_ij| = 0.5"}, [=] { (void)ct::loop_margins(sys_with(lqr_loop, [](ct::StateSpace& s) { s.D(0, 0) = 0.5; })); }, K::dimension},
      {"walters::control::loop_margins", "Section 6.2 loop margins", {"loop.C(0,0) must be finite", "got nan"}, [=] { (void)ct::loop_margins(sys_with(lqr_loop, [=](ct::StateSpace& s) { s.C(0, 0) = nan; })); }, K::non_finite},
      {"walters::control::loop_margins", "Section 6.2 loop margins", {"loop.A - loop.B loop.C must be Hurwitz", "got largest real part 0"}, [=] { (void)ct::loop_margins(sys_with(lqr_loop, [](ct::StateSpace& s) { s.C.setZero(); })); }, K::control},
      {"walters::control::hinf_norm", hn, {"B must be 2xm with m >= 1", "got 1x1"}, [=] { (void)ct::hinf_norm(stable_a, m1(1.0), c, m1(0.0)); }, K::dimension},
      {"walters::control::hinf_norm", hn, {"D must be 1x1", "got 1x2"}, [=] { (void)ct::hinf_norm(stable_a, b, c, MatrixXd::Zero(1, 2)); }, K::dimension},
      {"walters::control::hinf_norm", hn, {"C(0,1) must be finite", "got -inf"}, [=] { (void)ct::hinf_norm(stable_a, b, with(c, 0, 1, -inf), m1(0.0)); }, K::non_finite},
      {"walters::control::hinf_norm", hn, {"A must be Hurwitz", "got eigenvalue 0+0i"}, [=] { (void)ct::hinf_norm(a, b, c, m1(0.0)); }, K::control},
      {"walters::control::hinf_norm_peak", hn, {"sys.A must be square and non-empty", "got 2x1"}, [=] { (void)ct::hinf_norm_peak(sys_with(sys, [](ct::StateSpace& s) { s.A = MatrixXd::Ones(2, 1); })); }, K::dimension},
      {"walters::control::hinf_norm_peak", hn, {"sys.D(0,0) must be finite", "got nan"}, [=] { (void)ct::hinf_norm_peak(sys_with(sys, [=](ct::StateSpace& s) { s.D(0, 0) = nan; })); }, K::non_finite},
      {"walters::control::hinf_norm_peak", hn, {"sys.A must be Hurwitz", "got eigenvalue 1+0i"}, [=] { (void)ct::hinf_norm_peak(ct::StateSpace{m1(1.0), m1(1.0), m1(1.0), m1(0.0)}); }, K::control},
      {"walters::control::hinf_controller", hs, {"gamma must be finite and > 0", "got -1"}, [=] { (void)ct::hinf_controller(hp, -1.0); }},
      {"walters::control::hinf_controller", hs, {"gamma", "got 1e-300"}, [=] { (void)ct::hinf_controller(hp, 1e-300); }},
      {"walters::control::hinf_controller", hs, {"spectral radius condition fails", "rho(X_inf Y_inf) must be < gamma^2 = 4", "got"}, [=] { (void)ct::hinf_controller(hp, 2.0); }, K::control},
      {"walters::control::hinf_controller", hs, {"gamma not above the D11 bound", "max(sigma[D1111 D1112], sigma[D1111; D1121]) = 10", "got 5"}, [=] { (void)ct::hinf_controller(hp_with([](ct::GeneralizedPlant& p) { p.D11(0, 0) = 10.0; }), 5.0); }, K::control},
      {"walters::control::hinf_synthesis", hs, {"options.gamma_max must exceed the D11 bound 10", "got 8"}, [=] { (void)ct::hinf_synthesis(hp_with([](ct::GeneralizedPlant& p) { p.D11(0, 0) = 10.0; }), opts_with([](ct::HinfOptions& o) { o.gamma_max = 8.0; })); }, K::control},
      {"walters::control::hinf_synthesis", hs, {"options.backoff x gamma_opt must be <= options.gamma_max", "got"}, [=] { (void)ct::hinf_synthesis(hp, opts_with([](ct::HinfOptions& o) { o.backoff = std::numeric_limits<double>::max(); })); }},
      {"walters::control::hinf_norm", hn, {"sys.B must be 2xm with m >= 1", "got 1x1"}, [=] { (void)ct::hinf_norm(ct::StateSpace{stable_a, m1(1.0), c, m1(0.0)}); }, K::dimension},
      {"walters::control::hinf_norm", hn, {"sys.A must be Hurwitz", "got eigenvalue 0+0i"}, [=] { (void)ct::hinf_norm(plant); }, K::control},
      {"walters::control::generalized_plant", "Section 6.2 generalised plant", {"nmeas must be in [1, 2] and ncon in [1, 2]", "got 3, 1"}, [=] { (void)ct::generalized_plant(hp_sys, 3, 1); }, K::dimension},
      {"walters::control::generalized_plant", "Section 6.2 generalised plant", {"nmeas", "got 1, 0"}, [=] { (void)ct::generalized_plant(hp_sys, 1, 0); }, K::dimension},
      {"walters::control::generalized_plant", "Section 6.2 generalised plant", {"sys.B(0,2) must be finite", "got nan"}, [=] { (void)ct::generalized_plant(sys_with(hp_sys, [=](ct::StateSpace& s) { s.B(0, 2) = nan; }), 1, 1); }, K::non_finite},
      {"walters::control::to_state_space", "Section 6.2 generalised plant", {"D21 must be 1x2", "got 1x3"}, [=] { (void)ct::to_state_space(hp_with([](ct::GeneralizedPlant& p) { p.D21 = MatrixXd::Zero(1, 3); })); }, K::dimension},
      {"walters::control::to_state_space", "Section 6.2 generalised plant", {"C2(0,0) must be finite", "got inf"}, [=] { (void)ct::to_state_space(hp_with([=](ct::GeneralizedPlant& p) { p.C2(0, 0) = inf; })); }, K::non_finite},
      {"walters::control::hinf_controller", hs, {"D12 must have full column rank", "got 2x1 with smallest singular value 0"}, [=] { (void)ct::hinf_controller(hp_with([](ct::GeneralizedPlant& p) { p.D12.setZero(); }), 5.0); }, K::control},
      {"walters::control::hinf_controller", hs, {"D21 must have full row rank", "got"}, [=] { (void)ct::hinf_controller(hp_with([](ct::GeneralizedPlant& p) { p.D21.setZero(); }), 5.0); }, K::control},
      {"walters::control::hinf_controller", hs, {"(A, B2) must be stabilisable", "got mode lambda = 1+0i"}, [=] { (void)ct::hinf_controller(hp_with([](ct::GeneralizedPlant& p) { p.B2.setZero(); }), 5.0); }, K::control},
      {"walters::control::hinf_controller", hs, {"(A, C2) must be detectable", "got mode lambda = 1+0i"}, [=] { (void)ct::hinf_controller(hp_with([](ct::GeneralizedPlant& p) { p.C2.setZero(); }), 5.0); }, K::control},
      {"walters::control::hinf_controller", hs, {"D22 must be 1x1", "got 2x1"}, [=] { (void)ct::hinf_controller(hp_with([](ct::GeneralizedPlant& p) { p.D22 = MatrixXd::Zero(2, 1); }), 5.0); }, K::dimension},
      {"walters::control::hinf_controller", hs, {"B1(0,1) must be finite", "got nan"}, [=] { (void)ct::hinf_controller(hp_with([=](ct::GeneralizedPlant& p) { p.B1(0, 1) = nan; }), 5.0); }, K::non_finite},
      {"walters::control::hinf_synthesis", hs, {"options.relative_tolerance must be in (0, 1)", "got 0"}, [=] { (void)ct::hinf_synthesis(hp, opts_with([](ct::HinfOptions& o) { o.relative_tolerance = 0.0; })); }},
      {"walters::control::hinf_synthesis", hs, {"options.gamma_max", "got inf"}, [=] { (void)ct::hinf_synthesis(hp, opts_with([=](ct::HinfOptions& o) { o.gamma_max = inf; })); }},
      {"walters::control::hinf_synthesis", hs, {"options.backoff must be finite and >= 1", "got 0.5"}, [=] { (void)ct::hinf_synthesis(hp, opts_with([](ct::HinfOptions& o) { o.backoff = 0.5; })); }},
      {"walters::control::hinf_synthesis", hs, {"options.max_iterations must be >= 1", "got 0"}, [=] { (void)ct::hinf_synthesis(hp, opts_with([](ct::HinfOptions& o) { o.max_iterations = 0; })); }},
      {"walters::control::hinf_synthesis", hs, {"no gamma attainable", "options.gamma_max must be at least the optimal gamma", "got 1.5"}, [=] { (void)ct::hinf_synthesis(hp, opts_with([](ct::HinfOptions& o) { o.gamma_max = 1.5; })); }, K::control},
      {"walters::control::hinf_synthesis", hs, {"C1 must be 2x1", "got 2x2"}, [=] { (void)ct::hinf_synthesis(hp_with([](ct::GeneralizedPlant& p) { p.C1 = MatrixXd::Zero(2, 2); })); }, K::dimension},
  };
  const auto put_ss = [](Result& out, const ct::StateSpace& s) { out(s.A), out(s.B), out(s.C), out(s.D); };
  const auto fuzz_ss = [](Fuzz& f, const ct::StateSpace& s) { return ct::StateSpace{f.m(s.A), f.m(s.B), f.m(s.C), f.m(s.D)}; };
  const auto fuzz_plant = [=](Fuzz& f) {
    ct::GeneralizedPlant p;
    p.A = f.m(hp.A), p.B1 = f.m(hp.B1), p.B2 = f.m(hp.B2), p.C1 = f.m(hp.C1), p.C2 = f.m(hp.C2);
    p.D11 = f.m(hp.D11), p.D12 = f.m(hp.D12), p.D21 = f.m(hp.D21), p.D22 = f.m(hp.D22);
    return p;
  };
  const auto put_lqg = [=](Result& out, const ct::LqgResult& l) { out(l.K), out(l.L), put_ss(out, l.controller), out(l.closed_loop_poles), out(l.X), out(l.P); };
  const auto put_hinf = [=](Result& out, const ct::HinfResult& h) {
    out(h.gamma), put_ss(out, h.controller), out(h.closed_loop_poles), out(h.gamma_lower), out(h.X), out(h.Y);
    out(h.gamma_bound), put_ss(out, h.closed_loop);
  };
  const auto put_plant = [](Result& out, const ct::GeneralizedPlant& p) {
    out(p.A), out(p.B1), out(p.B2), out(p.C1), out(p.C2), out(p.D11), out(p.D12), out(p.D21), out(p.D22);
  };
  // +inf is documented for an unbounded gain margin and an absent phase margin: pass it as 0.
  const auto no_inf = [](double x) { return std::isinf(x) && x > 0.0 ? 0.0 : x; };
  t.fuzz = {
      {"walters::control::check_state_space", [=](Fuzz& f, Result&) { ct::check_state_space("Section 6.2 LQG", "controller", fuzz_ss(f, sys)); }},
      {"walters::control::close_loop", [=](Fuzz& f, Result& out) {
         const Eigen::Index wz[2] = {f.i(2), f.i(2)};
         put_ss(out, ct::close_loop(fuzz_ss(f, hp_sys), fuzz_ss(f, f.b() ? gain : lqg.controller), wz[0], wz[1])); }},
      {"walters::control::plant_input_loop", [=](Fuzz& f, Result& out) { put_ss(out, ct::plant_input_loop(fuzz_ss(f, plant), fuzz_ss(f, f.b() ? gain : lqg.controller))); }},
      {"walters::control::poles", [=](Fuzz& f, Result& out) { out(ct::poles(fuzz_ss(f, sys))); }},
      {"walters::control::h2_norm", [=](Fuzz& f, Result& out) { out(ct::h2_norm(fuzz_ss(f, sys))); }},
      {"walters::control::kalman", [=](Fuzz& f, Result& out) {
         const auto k = ct::kalman(f.m(a), f.m(g), f.m(c), f.m(w), f.m(v));
         out(k.L), out(k.P), out(k.estimator_poles), out(k.relative_residual); }, 40},
      {"walters::control::lqg", [=](Fuzz& f, Result& out) { put_lqg(out, ct::lqg(f.m(a), f.m(b), f.m(c), f.m(q), f.m(r), f.m(g), f.m(w), f.m(v))); }, 40},
      {"walters::control::lqg_ltr", [=](Fuzz& f, Result& out) { put_lqg(out, ct::lqg_ltr(f.m(a), f.m(b), f.m(c), f.m(q), f.m(r), f.m(g), f.m(w), f.m(v), f.d(100.0))); }, 40},
      {"walters::control::loop_margins", [=](Fuzz& f, Result& out) {
         const auto m = ct::loop_margins(fuzz_ss(f, lqr_loop));
         for (const auto& ch : m.channels) {
           out(ch.gain_lower), out(no_inf(ch.gain_upper)), out(no_inf(ch.phase_margin_deg));
           out(no_inf(ch.gain_upper_frequency)), out(no_inf(ch.gain_lower_frequency)), out(no_inf(ch.phase_margin_frequency));
         }
         out(m.worst_gain_lower), out(no_inf(m.worst_gain_upper)), out(no_inf(m.worst_phase_margin_deg)); }, 30},
      {"walters::control::hinf_norm", [=](Fuzz& f, Result& out) {
         out(f.b() ? ct::hinf_norm(f.m(stable_a), f.m(b), f.m(c), f.m(m1(0.0))) : ct::hinf_norm(fuzz_ss(f, sys))); }, 40},
      {"walters::control::generalized_plant", [=](Fuzz& f, Result& out) { put_plant(out, ct::generalized_plant(fuzz_ss(f, hp_sys), f.i(1), f.i(1))); }},
      {"walters::control::to_state_space", [=](Fuzz& f, Result& out) { put_ss(out, ct::to_state_space(fuzz_plant(f))); }},
      {"walters::control::hinf_norm_peak", [=](Fuzz& f, Result& out) { const auto n = ct::hinf_norm_peak(fuzz_ss(f, sys)); out(n.norm), out(n.omega); }, 40},
      {"walters::control::hinf_controller", [=](Fuzz& f, Result& out) { put_hinf(out, ct::hinf_controller(fuzz_plant(f), f.d(5.0))); }, 40},
      {"walters::control::hinf_synthesis", [=](Fuzz& f, Result& out) {
         ct::HinfOptions o;
         o.relative_tolerance = f.d(1e-4), o.gamma_max = f.d(1e8), o.backoff = f.d(1.0), o.max_iterations = f.i(200);
         put_hinf(out, f.b() ? ct::hinf_synthesis(fuzz_plant(f), o) : ct::hinf_synthesis(fuzz_plant(f))); }, 20},
  };
  return t;
}

} // namespace walters::args
