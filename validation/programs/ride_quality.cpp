// Section 4.1's disturbances and Section 4.2's ride-quality judgement, computed: Dryden
// turbulence, ISO 8608 guideway roughness, the periodic deflection of the guideway between its
// supports and a (1 - cos) gust act on every design of both vehicles (the thesis's LQR with and
// without the bending surface, and the Section 6.2 LQG, LQG/LTR and H-infinity designs). RMS
// values of the states, the controls and the accelerations at front, centre and rear come from
// the Lyapunov equation with the shaping filters appended to the closed loop; ISO 2631-1 W_k
// weighting gives the comfort band; a seeded time simulation (the non-linear maglev equations by
// exponential Euler, the linear towed model exactly discretised) confirms the covariance results
// within their sampling error.
//
// Every disturbance input is a choice of this project (the thesis gives none): `ride_choices`
// below, justified in derivations/ride_quality.md, with a sensitivity sweep. Ledger:
// validation/ledger/ride_quality.tsv.

#include "audit.hpp"
#include "maglev_inputs.hpp"
#include "maglev_slope_models.hpp"
#include "section_6_2_designs.hpp"
#include "towed_inputs.hpp"

#include "walters/control/frequency_response.hpp"
#include "walters/control/time_response.hpp"
#include "walters/maglev/maglev_state_space.hpp"
#include "walters/maglev/ride_comfort.hpp"
#include "walters/ride/comfort.hpp"
#include "walters/ride/covariance.hpp"
#include "walters/ride/discrete_gust.hpp"
#include "walters/ride/dryden.hpp"
#include "walters/ride/guideway.hpp"
#include "walters/towed/modal_control.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace {
using namespace section_6_2;
namespace mg = walters::maglev;
namespace rd = walters::ride;
namespace tw = walters::towed;
constexpr double ft = 0.3048; // m per ft

std::string fmt(double v, int digits = 3) { return walters::audit::format_number(v, digits); }

namespace ride_choices {
// Guideway roughness, ISO 8608: G_d(n0) at the geometric mean of class A (0..32e-6 m^3), the
// standard's n0 = 0.1 cycle/m, cut-on at 100 m wavelength.
constexpr double roughness_psd_m3 = 16e-6;
constexpr double roughness_n0_per_m = 0.1;
constexpr double roughness_cut_on_per_m = 0.01;
// Turbulence at the guideway: MIL-F-8785C low-altitude model at h = 20 ft (its lowest
// reference height), "light" wind W_20 = 15 kt.
constexpr double maglev_altitude_ft = 20.0;
constexpr double wind_20ft_kt = 15.0;
constexpr double kt = 1.68781; // ft/s per knot
// Periodic deflection: supports every 100 ft, mid-span sag span/2000 (a common static
// deflection limit for elevated guideways), uniform-load elastic curve, 40 harmonics.
constexpr double span_ft = 100.0;
constexpr double sag_over_span = 1.0 / 2000.0;
constexpr int span_harmonics = 40;
// Passenger stations: 45 ft ahead of and behind the centre of gravity (a 90 ft cabin in the
// 110 ft body of Section 5.1.2).
constexpr double station_ft = 45.0;
// Towed body: Dryden at 1000 ft (the top of the low-altitude model), light wind.
constexpr double towed_altitude_ft = 1000.0;
// Discrete gust (time histories only): vertical, U_m = 10 ft/s over a gradient distance of
// 100 ft (FAR 25.341 allows H = 30..350 ft).
constexpr double gust_ft_s = 10.0;
constexpr double gust_gradient_ft = 100.0;
// Simulation: seed, length, step, batches for the sampling error.
constexpr unsigned seed = 20261219u;
constexpr double sim_maglev_s = 60.0;
constexpr double sim_towed_s = 600.0; // the towed gust filter's time constant L_w/V is 3 s
constexpr int batches = 20;
} // namespace ride_choices

// Shaping filters of the maglev disturbances [z_T; w_G] (ft, ft/s) from white noise [n_r; n_w].
ctl::StateSpace maglev_filters(double speed_ft_s, double psd_scale = 1.0, double cut_on_scale = 1.0, double wind_scale = 1.0) {
  const rd::GuidewayRoughness r{psd_scale * ride_choices::roughness_psd_m3 / (ft * ft * ft),
                                ride_choices::roughness_n0_per_m * ft, cut_on_scale * ride_choices::roughness_cut_on_per_m * ft};
  const auto t = rd::dryden_low_altitude(ride_choices::maglev_altitude_ft, wind_scale * ride_choices::wind_20ft_kt * ride_choices::kt);
  const auto fr = rd::roughness_filter(r, speed_ft_s);
  const auto fw = rd::dryden_transverse_filter(t.sigma_w, t.L_w, speed_ft_s);
  ctl::StateSpace s;
  s.A = MatrixXd::Zero(3, 3);
  s.A(0, 0) = fr.A(0, 0);
  s.A.bottomRightCorner(2, 2) = fw.A;
  s.B = MatrixXd::Zero(3, 2);
  s.B(0, 0) = fr.B(0, 0);
  s.B.block(1, 1, 2, 1) = fw.B;
  s.C = MatrixXd::Zero(2, 3);
  s.C(0, 0) = 1.0;
  s.C.block(1, 1, 1, 2) = fw.C;
  s.D = MatrixXd::Zero(2, 2);
  return s;
}

// Dryden vertical gust w_F (m/s) of the towed body from unit white noise.
ctl::StateSpace towed_filter(double speed_m_s) {
  const auto t = rd::dryden_low_altitude(ride_choices::towed_altitude_ft, ride_choices::wind_20ft_kt * ride_choices::kt);
  return rd::dryden_transverse_filter(t.sigma_w * ft, t.L_w * ft, speed_m_s);
}

// Closed loop of a plant xdot = A x + B u + G d, d = filter(n_f), with a design u = K(y),
// y = Cs x + V^1/2 n_s (full-state designs: y = x). State [x; x_K; x_f], inputs [n_f; n_s].
struct Loop {
  ctl::StateSpace sys; // outputs: none (C empty); use the rows below
  Eigen::Index np = 0, nk = 0, nf = 0, nin_f = 0, nin_s = 0;
  MatrixXd u_c, u_d;   // u = u_c x + u_d n
  MatrixXd rate_c, rate_d; // xdot_plant = rate_c x + rate_d n
  ctl::StateSpace controller;
  bool full_state = false;
  MatrixXd cy, dy; // y = cy x_p + dy n_s
};

Loop assemble(const MatrixXd& A, const MatrixXd& B, const MatrixXd& G, const ctl::StateSpace& filt, const Design& d,
              const MatrixXd& Cs, const MatrixXd& V) {
  Loop l;
  l.np = A.rows();
  l.nk = d.K.A.rows();
  l.nf = filt.A.rows();
  l.nin_f = filt.B.cols();
  l.full_state = d.full_state;
  l.nin_s = Cs.rows();
  l.cy = d.full_state ? MatrixXd(MatrixXd::Identity(l.np, l.np)) : Cs;
  l.dy = d.full_state ? MatrixXd(MatrixXd::Zero(l.np, l.nin_s)) : MatrixXd(sqrt_diag(V));
  l.controller = d.K;
  const Eigen::Index n = l.np + l.nk + l.nf, ni = l.nin_f + l.nin_s;
  const MatrixXd& ak = d.K.A;
  const MatrixXd& bk = d.K.B;
  const MatrixXd& ck = d.K.C;
  const MatrixXd& dk = d.K.D;
  l.u_c = MatrixXd::Zero(B.cols(), n);
  l.u_c.leftCols(l.np) = dk * l.cy;
  l.u_c.middleCols(l.np, l.nk) = ck;
  l.u_d = MatrixXd::Zero(B.cols(), ni);
  l.u_d.rightCols(l.nin_s) = dk * l.dy;
  MatrixXd f = MatrixXd::Zero(n, n), g = MatrixXd::Zero(n, ni);
  f.topRows(l.np) = B * l.u_c;
  f.topLeftCorner(l.np, l.np) += A;
  f.block(0, l.np + l.nk, l.np, l.nf) = G * filt.C;
  g.topRows(l.np) = B * l.u_d;
  g.block(0, 0, l.np, l.nin_f) += G * filt.D;
  if (l.nk > 0) {
    f.block(l.np, 0, l.nk, l.np) = bk * l.cy;
    f.block(l.np, l.np, l.nk, l.nk) = ak;
    g.block(l.np, l.nin_f, l.nk, l.nin_s) = bk * l.dy;
  }
  if (l.nf > 0) {
    f.bottomRightCorner(l.nf, l.nf) = filt.A;
    g.block(l.np + l.nk, 0, l.nf, l.nin_f) = filt.B;
  }
  l.rate_c = f.topRows(l.np);
  l.rate_d = g.topRows(l.np);
  l.sys = {f, g, MatrixXd::Zero(0, n), MatrixXd::Zero(0, ni)};
  return l;
}

// Output rows: plant states, controls, and the accelerations a = M xdot_p + N x_p at stations.
ctl::StateSpace outputs(const Loop& l, const MatrixXd& m_rate, const MatrixXd& n_state) {
  const Eigen::Index n = l.sys.A.rows(), ni = l.sys.B.cols(), nu = l.u_c.rows(), na = m_rate.rows();
  ctl::StateSpace s{l.sys.A, l.sys.B, MatrixXd::Zero(l.np + nu + na, n), MatrixXd::Zero(l.np + nu + na, ni)};
  s.C.topLeftCorner(l.np, l.np) = MatrixXd::Identity(l.np, l.np);
  s.C.middleRows(l.np, nu) = l.u_c;
  s.D.middleRows(l.np, nu) = l.u_d;
  s.C.bottomRows(na) = m_rate * l.rate_c;
  s.C.bottomLeftCorner(na, l.np) += n_state;
  s.D.bottomRows(na) = m_rate * l.rate_d;
  return s;
}

ctl::StateSpace inputs_only(const ctl::StateSpace& s, Eigen::Index in0, Eigen::Index nin) {
  return {s.A, s.B.middleCols(in0, nin), s.C, s.D.middleCols(in0, nin)};
}

// One design's results.
struct Result {
  std::string name;
  VectorXd state_rms, u_rms, acc_rms;      // disturbance-driven (random), acc in m/s^2
  VectorXd acc_periodic;                   // periodic deflection, m/s^2 (maglev)
  VectorXd wk_random, wk_noise, wk_periodic; // W_k-weighted, m/s^2
  VectorXd wk_total;
  double peak_z_db = not_a_number;         // ||z/z_T||inf, the thesis's Bode measure (maglev)
  double worst_wk = 0;
  std::string band;
};

double band_index(double a) {
  const double lo[] = {0.0, 0.315, 0.5, 0.8, 1.25, 2.0};
  int k = 0;
  for (int i = 0; i < 6; ++i)
    if (a >= lo[i]) k = i;
  return k;
}

// RMS evaluation of one loop; `acc_scale` converts accelerations to m/s^2; `periodic` (maglev)
// also evaluates the periodic deflection through the loop without filters.
Result evaluate(const std::string& name, const Loop& l, const Loop* periodic, const MatrixXd& m_rate, const MatrixXd& n_state,
                double acc_scale, double fundamental, const std::vector<double>& harmonics, double sag) {
  Result r;
  r.name = name;
  const ctl::StateSpace out = outputs(l, m_rate, n_state);
  const Eigen::Index nu = l.u_c.rows(), na = m_rate.rows();
  const auto cov = rd::covariance_response(inputs_only(out, 0, l.nin_f), MatrixXd::Identity(l.nin_f, l.nin_f));
  r.state_rms = cov.rms.head(l.np);
  r.u_rms = cov.rms.segment(l.np, nu);
  r.acc_rms = cov.rms.tail(na) * acc_scale;
  const ctl::StateSpace wk = mg::iso2631_wk_filter();
  r.wk_random = r.wk_noise = r.wk_periodic = r.acc_periodic = VectorXd::Zero(na);
  for (Eigen::Index i = 0; i < na; ++i) {
    const ctl::StateSpace row{out.A, out.B, out.C.row(l.np + nu + i), out.D.row(l.np + nu + i)};
    const auto w = rd::cascade(row, wk);
    r.wk_random(i) = acc_scale * rd::covariance_response(inputs_only(w, 0, l.nin_f), MatrixXd::Identity(l.nin_f, l.nin_f)).rms(0);
    if (!l.full_state)
      r.wk_noise(i) = acc_scale * rd::covariance_response(inputs_only(w, l.nin_f, l.nin_s), MatrixXd::Identity(l.nin_s, l.nin_s)).rms(0);
    if (periodic != nullptr) {
      const ctl::StateSpace po = outputs(*periodic, m_rate, n_state);
      const ctl::StateSpace prow{po.A, po.B.col(0), po.C.row(l.np + nu + i), po.D.block(l.np + nu + i, 0, 1, 1)};
      r.acc_periodic(i) = acc_scale * rd::periodic_rms(prow, harmonics, sag, fundamental);
      r.wk_periodic(i) = acc_scale * rd::periodic_rms(rd::cascade(prow, wk), harmonics, sag, fundamental);
    }
  }
  r.wk_total = (r.wk_random.array().square() + r.wk_noise.array().square() + r.wk_periodic.array().square()).sqrt();
  r.worst_wk = r.wk_total.maxCoeff();
  r.band = rd::iso2631_comfort_band(r.worst_wk);
  return r;
}

// ------------------------------------------------------------------------- simulation
// Samples of the simulated outputs and their batch-means standard error of the RMS.
struct SimStats {
  VectorXd rms, stderr_rms;
};

SimStats batch_stats(const std::vector<VectorXd>& samples, int batches) {
  const Eigen::Index p = samples.front().size();
  const std::size_t per = samples.size() / static_cast<std::size_t>(batches);
  MatrixXd ms = MatrixXd::Zero(p, batches);
  for (int b = 0; b < batches; ++b)
    for (std::size_t k = 0; k < per; ++k) ms.col(b) += samples[static_cast<std::size_t>(b) * per + k].array().square().matrix();
  ms /= static_cast<double>(per);
  SimStats s;
  const VectorXd mean_ms = ms.rowwise().mean();
  s.rms = mean_ms.cwiseSqrt();
  const VectorXd var_ms = ((ms.colwise() - mean_ms).array().square().rowwise().sum() / (batches - 1)).matrix();
  // Standard error of the mean square over the batches, carried to the RMS (d sqrt = d / 2 sqrt).
  s.stderr_rms = (var_ms / batches).cwiseSqrt().cwiseQuotient(2.0 * s.rms);
  return s;
}

// Exact ZOH step of the linear part (controller and filters) with inputs held over h.
struct LinearStep {
  MatrixXd phi, gamma;
};
LinearStep zoh(const MatrixXd& a, const MatrixXd& b, double h) {
  if (a.rows() == 0) return {a, MatrixXd::Zero(0, b.cols())};
  const auto z = ctl::zoh_discretise(a, b, h);
  return {z.Phi, z.Gamma};
}

// A draw from N(0, X) for a covariance X that may be singular (eigen-decomposition).
VectorXd gaussian_draw(const MatrixXd& x, std::mt19937_64& rng, std::normal_distribution<double>& normal) {
  const Eigen::SelfAdjointEigenSolver<MatrixXd> es(x);
  VectorXd e(x.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i) e(i) = normal(rng) * std::sqrt(std::max(es.eigenvalues()(i), 0.0));
  return es.eigenvectors() * e;
}

} // namespace

int main(int argc, char** argv) {
  walters::audit::Session audit("ride_quality", argc, argv);
  const double two_pi_ = two_pi;

  // =============================================================================== maglev
  const auto setup = maglev_inputs::load();
  const double v_ft = setup.p.speed;
  const ctl::StateSpace mfilt = maglev_filters(v_ft);
  const std::vector<double> harmonics = rd::span_deflection_harmonics(rd::SpanShape::uniform_load_beam, ride_choices::span_harmonics);
  const double sag = -ride_choices::sag_over_span * ride_choices::span_ft; // z_T up: the track sags down
  const double fundamental = two_pi_ * v_ft / ride_choices::span_ft;
  const ctl::StateSpace direct{MatrixXd::Zero(0, 0), MatrixXd::Zero(0, 1), MatrixXd::Zero(2, 0),
                               (MatrixXd(2, 1) << 1.0, 0.0).finished()}; // z_T as the loop input
  double ls = ride_choices::station_ft;
  std::vector<Result> mres;
  struct MaglevCase {
    std::string name;
    Loop loop, periodic;
    mg::MaglevParameters p;
    bool flexible;
    VectorXd trim;
    MatrixXd A, B, G, Cs, V; // the linear plant and the sensors
    Design design;
  };
  std::vector<MaglevCase> mcases;
  auto maglev_rates = [&](bool flexible) {
    // a = M xdot: z'' - x theta'' (front, centre), rear on the aft half: z'' - x (theta'' - delta'').
    const Eigen::Index n = flexible ? 6 : 4;
    MatrixXd m = MatrixXd::Zero(3, n);
    for (int i = 0; i < 3; ++i) m(i, 1) = 1.0; // w' = z''
    m(0, 3) = -ls;                             // front, x = +ls: -x q'
    m(2, 3) = ls;                              // rear, x = -ls
    if (flexible) m(2, 5) = -ls;               // rear: + x nu' with x = -ls
    return m;
  };
  {
    // Rigid 6-DOF LQR (Section 5.1.3's reference design).
    mg::MaglevParameters p = setup.p;
    const auto lin = mg::linearise_longitudinal(p, mg::MaglevModel::rigid, false);
    VectorXd ym(4);
    ym << setup.v.at("max_z"), setup.v.at("max_w"), setup.v.at("max_theta"), setup.v.at("max_q");
    const auto bw = ctl::bryson_weights(MatrixXd::Identity(4, 4), ym, VectorXd::Constant(2, setup.v.at("max_alpha")), setup.v.at("bryson_rho"));
    const Design d{"LQR rigid 6DOF", static_gain(ctl::lqr(lin.A, lin.B, bw.Q, bw.R).G), true};
    const MatrixXd cs = MatrixXd::Identity(4, 4), vv = MatrixXd::Zero(4, 4);
    mcases.push_back({d.name, assemble(lin.A, lin.B, lin.G, mfilt, d, cs, vv), assemble(lin.A, lin.B, lin.G, direct, d, cs, vv), p, false,
                      mg::longitudinal_trim(p, mg::MaglevModel::rigid), lin.A, lin.B, lin.G, cs, vv, d});
  }
  double gamma_unused = 0.0;
  for (int s = 0; s < 2; ++s) {
    const bool surface = s == 1;
    mg::MaglevParameters p = setup.p;
    p.bending_frequency = two_pi_ * choices::f_design;
    const auto lin = mg::linearise_longitudinal(p, mg::MaglevModel::flexible, surface);
    const Plant pl = maglev_plant(setup.p, choices::f_design, surface);
    MatrixXd q, r;
    maglev_weights(setup.v, pl.B.cols(), q, r);
    for (const Design& d : designs(pl, q, r, choices::maglev_track_intensity, gamma_unused)) {
      const std::string name = d.name + (surface ? " with alpha_B" : " without alpha_B");
      mcases.push_back({name, assemble(lin.A, lin.B, lin.G, mfilt, d, pl.Cs, pl.V), assemble(lin.A, lin.B, lin.G, direct, d, pl.Cs, pl.V), p,
                        true, mg::longitudinal_trim(p, mg::MaglevModel::flexible), lin.A, lin.B, lin.G, pl.Cs, pl.V, d});
    }
  }
  for (const auto& c : mcases) {
    const MatrixXd m = maglev_rates(c.flexible);
    Result r = evaluate(c.name, c.loop, &c.periodic, m, MatrixXd::Zero(3, c.loop.np), ft, fundamental, harmonics, sag);
    // The thesis's measure: the peak of |z/z_T| (closed loop, track input), Section 5.1.3.
    const ctl::StateSpace zt{c.periodic.sys.A, c.periodic.sys.B.col(0), MatrixXd::Identity(c.loop.np, c.periodic.sys.A.rows()).topRows(1),
                             MatrixXd::Zero(1, 1)};
    r.peak_z_db = 20.0 * std::log10(ctl::hinf_norm(zt.A, zt.B, zt.C, zt.D));
    mres.push_back(r);
  }

  // ================================================================================ towed
  const auto in = towed_inputs::read();
  const auto aero = tw::stability_derivatives(in.geometry, in.flight, towed_inputs::dCm_dxi());
  const tw::SteadyFlight sf{in.flight.u0, in.flight.L_v, aero.D_v};
  const Plant tp = towed_plant(in.body, sf, aero.d, choices::k_design);
  const ctl::StateSpace tfilt = towed_filter(in.flight.u0);
  std::vector<std::pair<std::string, Loop>> tcases;
  {
    const tw::StateSpace s = tw::towed_state_space(in.body, sf, aero.d, choices::k_design);
    const auto d1 = tw::modal_lqr(s, tw::nominal_bryson_maxima(), tw::ControlSet::eta_only);
    MatrixXd g = MatrixXd::Zero(2, 6);
    g.row(0) = d1.G.row(0);
    tcases.push_back({"LQR eta only", assemble(tp.A, tp.B, tp.E, tfilt, Design{"", static_gain(g), true}, tp.Cs, tp.V)});
    MatrixXd q, r;
    towed_weights(q, r);
    for (const Design& d : designs(tp, q, r, choices::towed_gust_intensity, gamma_unused))
      tcases.push_back({d.name + " eta and xi", assemble(tp.A, tp.B, tp.E, tfilt, d, tp.Cs, tp.V)});
  }
  std::vector<Result> tres;
  MatrixXd tm = MatrixXd::Zero(3, 6), tn = MatrixXd::Zero(3, 6);
  {
    // Normal acceleration (down) w' - U0 q at the c.g.; fore ring at l_F: - l_F q'; aft ring on
    // the aft body (pitch theta - delta) at l behind: + l (q' - nu').
    const double u0 = in.flight.u0;
    for (int i = 0; i < 3; ++i) tm(i, 1) = 1.0, tn(i, 3) = -u0;
    tm(0, 3) = -in.geometry.l_F;
    tm(2, 3) = in.geometry.l;
    tm(2, 5) = -in.geometry.l;
  }
  for (const auto& [name, loop] : tcases) tres.push_back(evaluate(name, loop, nullptr, tm, tn, 1.0, 1.0, {0.0, 0.0}, 0.0));

  // ============================================================================ records
  std::vector<std::vector<double>> table;
  std::string mtext, ttext;
  for (std::size_t i = 0; i < mres.size(); ++i) {
    const Result& r = mres[i];
    const bool flex = r.state_rms.size() == 6;
    table.push_back({0.0, static_cast<double>(i + 1), r.state_rms(0) * ft * 1000.0, r.state_rms(2) * 1000.0,
                     flex ? r.state_rms(4) * 1000.0 : 0.0, r.u_rms.maxCoeff() * 180.0 / std::numbers::pi, r.acc_rms(0), r.acc_rms(1),
                     r.acc_rms(2), r.acc_periodic.maxCoeff(), r.wk_total(0), r.wk_total(1), r.wk_total(2), band_index(r.worst_wk),
                     r.peak_z_db});
    mtext += std::to_string(i + 1) + " " + r.name + ": W_k rms front/centre/rear " + fmt(r.wk_total(0)) + "/" + fmt(r.wk_total(1)) + "/" +
             fmt(r.wk_total(2)) + " m/s^2 (random " + fmt(r.wk_random.maxCoeff()) + ", sensor noise " + fmt(r.wk_noise.maxCoeff()) +
             ", periodic " + fmt(r.wk_periodic.maxCoeff()) + ") -> " + r.band + "; ||z/z_T||inf " + fmt(r.peak_z_db) + " dB; ";
  }
  for (std::size_t i = 0; i < tres.size(); ++i) {
    const Result& r = tres[i];
    table.push_back({1.0, static_cast<double>(mres.size() + i + 1), r.state_rms(1) * 1000.0, r.state_rms(2) * 1000.0,
                     r.state_rms(4) * 1000.0, r.u_rms.maxCoeff() * 180.0 / std::numbers::pi, r.acc_rms(0), r.acc_rms(1), r.acc_rms(2), 0.0,
                     r.wk_total(0), r.wk_total(1), r.wk_total(2), band_index(r.worst_wk), not_a_number});
    ttext += std::to_string(mres.size() + i + 1) + " " + r.name + ": rms a front/centre/rear " + fmt(r.acc_rms(0)) + "/" + fmt(r.acc_rms(1)) +
             "/" + fmt(r.acc_rms(2)) + " m/s^2, W_k " + fmt(r.worst_wk) + " -> " + r.band + "; ";
  }
  audit.figure("ride_quality_table",
               "Ride quality of every design under the modelled disturbances (covariance analysis; maglev: roughness, turbulence, "
               "periodic deflection; towed: turbulence)",
               {"vehicle", "design", "rms z or w (mm or mm/s)", "rms theta (mrad)", "rms delta (mrad)", "rms control (deg)",
                "rms a front (m/s2)", "rms a centre (m/s2)", "rms a rear (m/s2)", "periodic a (m/s2)", "Wk front (m/s2)",
                "Wk centre (m/s2)", "Wk rear (m/s2)", "ISO band (0..5)", "peak z/zT (dB)"},
               table,
               "set xlabel 'design'\nset ylabel 'W_k-weighted rms acceleration (m/s^2)'\nset style fill solid 0.5\nset boxwidth 0.6\n"
               "plot data u 2:(column(11) > column(13) ? column(11) : column(13)) w boxes t 'worst station'");
  audit.unstated("S4.2/ride/maglev-designs", mres[0].worst_wk, "walters::ride::covariance_response",
                 "value: W_k rms of design 1 (m/s^2). Disturbances (project choices): ISO 8608 G_d(0.1/m) = 16e-6 m^3, cut-on 0.01/m; "
                 "Dryden light (W_20 = 15 kt) at 20 ft; guideway spans 100 ft, sag span/2000; stations +-45 ft. " + mtext);
  audit.unstated("S4.2/ride/towed-designs", tres[0].worst_wk, "walters::ride::covariance_response",
                 "value: W_k rms of the towed LQR (eta only) at the worst ring (m/s^2). Dryden light turbulence at 1000 ft, k = 2742. " + ttext);
  // Bode judgement beside the RMS judgement: alpha_B lowers the |z/z_T| peak and the W_k rms.
  {
    const char* names[4] = {"lqr", "lqg", "ltr", "hinf"};
    for (int i = 0; i < 4; ++i) {
      const Result& no = mres[static_cast<std::size_t>(1 + i)];
      const Result& with = mres[static_cast<std::size_t>(5 + i)];
      const bool bode = with.peak_z_db < no.peak_z_db, rms = with.worst_wk < no.worst_wk;
      audit.finding(std::string("S4.2/ride/bode-and-rms-agree/") + names[i], bode == rms, with.worst_wk / no.worst_wk,
                    "walters::ride::covariance_response",
                    "the Bode judgement (alpha_B lowers ||z/z_T||inf: " + fmt(no.peak_z_db) + " -> " + fmt(with.peak_z_db) + " dB, " +
                        (bode ? "better" : "worse") + ") and the W_k rms judgement (" + fmt(no.worst_wk) + " -> " + fmt(with.worst_wk) +
                        " m/s^2, " + (rms ? "better" : "worse") + ") agree; value: W_k ratio with/without",
                    "Section 4.2 judges ride quality by Bode plots instead of simulating the disturbances; the project tests "
                    "whether that judgement of the bending surface agrees with the ISO 2631-1 weighted RMS under modelled disturbances");
    }
  }

  // ============================================ comfort under the three aerodynamic models
  {
    const slope_models::Scales sc = slope_models::maglev_slope_scales();
    std::string note;
    double lattice_ratio = 0.0;
    for (int m = 0; m < 3; ++m) {
      double wk[2]{};
      for (int s = 0; s < 2; ++s) {
        mg::MaglevParameters p = setup.p;
        p.lift_slope *= sc.scale[m];
        const Plant pl = maglev_plant(p, choices::f_design, s == 1);
        p.bending_frequency = two_pi_ * choices::f_design;
        const auto lin = mg::linearise_longitudinal(p, mg::MaglevModel::flexible, s == 1);
        MatrixXd q, r;
        maglev_weights(setup.v, pl.B.cols(), q, r);
        const Design d{"", static_gain(ctl::lqr(pl.A, pl.B, q, r).G), true};
        const Loop lp = assemble(lin.A, lin.B, lin.G, direct, d, pl.Cs, pl.V);
        const Result full = evaluate("", assemble(lin.A, lin.B, lin.G, mfilt, d, pl.Cs, pl.V), &lp, maglev_rates(true),
                                     MatrixXd::Zero(3, pl.A.rows()), ft, fundamental, harmonics, sag);
        wk[s] = full.worst_wk;
        note += slope_models::names[static_cast<std::size_t>(m)] + (s == 1 ? " with alpha_B: " : " without alpha_B: ") + fmt(full.worst_wk) +
                " m/s^2 (" + full.band + "); ";
      }
      if (m == 2) lattice_ratio = wk[1] / wk[0];
    }
    audit.unstated("A/ride/comfort-under-lattice", lattice_ratio, "walters::ride::covariance_response",
                   "worst-station W_k rms of the thesis's LQR (f = 1.5 Hz) with C_La scaled as in aero_models (empirical 1, lifting line " +
                       fmt(sc.scale[1]) + ", lattice " + fmt(sc.scale[2]) + "); value: with / without alpha_B under the lattice. " + note);
  }

  // ============================================================== PSD and time history
  {
    // One-sided PSD (Hz) of the centre vertical acceleration, unweighted and W_k-weighted, for
    // the LQR without and with alpha_B: 2 sum_j |H_j(j 2 pi f)|^2 over the unit white inputs.
    const VectorXd fhz = ctl::logspace_omega(0.05, 50.0, 300);
    std::vector<std::vector<double>> rows(static_cast<std::size_t>(fhz.size()));
    for (Eigen::Index i = 0; i < fhz.size(); ++i) rows[static_cast<std::size_t>(i)] = {fhz(i)};
    const ctl::StateSpace wk = mg::iso2631_wk_filter();
    for (int idx : {1, 5}) {
      const auto& c = mcases[static_cast<std::size_t>(idx)];
      const ctl::StateSpace out = outputs(c.loop, maglev_rates(true), MatrixXd::Zero(3, c.loop.np));
      const Eigen::Index nu = c.loop.u_c.rows();
      const ctl::StateSpace row{out.A, out.B.leftCols(c.loop.nin_f), out.C.row(c.loop.np + nu + 1), out.D.block(c.loop.np + nu + 1, 0, 1, c.loop.nin_f)};
      const ctl::StateSpace w = rd::cascade(row, wk);
      const auto fr = ctl::frequency_response(row.A, row.B, row.C, row.D, two_pi_ * fhz);
      const auto fw = ctl::frequency_response(w.A, w.B, w.C, w.D, two_pi_ * fhz);
      for (Eigen::Index i = 0; i < fhz.size(); ++i) {
        rows[static_cast<std::size_t>(i)].push_back(2.0 * fr.values[i].cwiseAbs2().sum() * ft * ft);
        rows[static_cast<std::size_t>(i)].push_back(2.0 * fw.values[i].cwiseAbs2().sum() * ft * ft);
      }
    }
    audit.figure("ride_quality_psd", "Maglev (f = 1.5 Hz): PSD of the centre vertical acceleration under roughness and turbulence, LQR",
                 {"f_Hz", "without alpha_B", "without alpha_B; W_k", "with alpha_B", "with alpha_B; W_k"}, rows,
                 "set logscale xy\nset xlabel 'frequency (Hz)'\nset ylabel 'PSD ((m/s^2)^2/Hz)'\nset key bottom left\n"
                 "plot for [c=2:5] data u 1:c w l lw 2 t columnheader(c)");
  }
  {
    // Time history: the (1 - cos) vertical gust met at speed u0, LQR without and with alpha_B.
    const ctl::StateSpace direct_w{MatrixXd::Zero(0, 0), MatrixXd::Zero(0, 1), MatrixXd::Zero(2, 0), (MatrixXd(2, 1) << 0.0, 1.0).finished()};
    const double h = 0.005, t_end = 4.0;
    const auto n = static_cast<Eigen::Index>(t_end / h) + 1;
    MatrixXd gust(n, 1);
    for (Eigen::Index k = 0; k < n; ++k)
      gust(k, 0) = rd::one_minus_cosine_gust(ride_choices::gust_ft_s, ride_choices::gust_gradient_ft, v_ft * (static_cast<double>(k) * h - 0.5));
    std::vector<std::vector<double>> rows(static_cast<std::size_t>(n));
    for (Eigen::Index k = 0; k < n; ++k) rows[static_cast<std::size_t>(k)] = {static_cast<double>(k) * h, gust(k, 0) * ft};
    double peak[2]{};
    int j = 0;
    for (int idx : {1, 5}) {
      const auto& c = mcases[static_cast<std::size_t>(idx)];
      const Loop lw = assemble(c.A, c.B, c.G, direct_w, c.design, c.Cs, c.V);
      const ctl::StateSpace out = outputs(lw, maglev_rates(true), MatrixXd::Zero(3, lw.np));
      const Eigen::Index nu = lw.u_c.rows();
      const MatrixXd cc = (MatrixXd(2, out.C.cols()) << out.C.row(0), out.C.row(lw.np + nu + 1)).finished();
      const MatrixXd dd = (MatrixXd(2, 1) << out.D(0, 0), out.D(lw.np + nu + 1, 0)).finished();
      const auto tr = ctl::simulate_zoh(out.A, out.B.col(0), cc, dd, gust, h);
      for (Eigen::Index k = 0; k < n; ++k) {
        rows[static_cast<std::size_t>(k)].push_back(tr.y(k, 0) * ft * 1000.0);
        rows[static_cast<std::size_t>(k)].push_back(tr.y(k, 1) * ft);
        peak[j] = std::max(peak[j], std::abs(tr.y(k, 1) * ft));
      }
      ++j;
    }
    audit.figure("ride_quality_gust", "Maglev (f = 1.5 Hz): response to a (1 - cos) vertical gust, 10 ft/s over 100 ft, LQR",
                 {"t_s", "gust w_G (m/s)", "z without alpha_B (mm)", "a centre without alpha_B (m/s2)", "z with alpha_B (mm)",
                  "a centre with alpha_B (m/s2)"},
                 rows,
                 "set xlabel 't (s)'\nset ylabel 'centre acceleration (m/s^2)'\nplot data u 1:4 w l lw 2 t columnheader(4), '' u 1:6 w l lw 2 t columnheader(6)");
    audit.unstated("S4.1/gust/peak-acceleration", peak[0], "walters::ride::one_minus_cosine_gust",
                   "peak centre vertical acceleration (m/s^2) of the LQR without alpha_B in the (1 - cos) gust of 10 ft/s over 100 ft "
                   "(with alpha_B: " + fmt(peak[1]) + " m/s^2)");
  }

  // ============================================================ sensitivity to the choices
  {
    struct Case {
      std::string label;
      double psd, cut, wind, sag, station;
    };
    const std::vector<Case> cases{{"roughness x0.25", 0.25, 1, 1, 1, 45}, {"roughness x4", 4, 1, 1, 1, 45},
                                  {"cut-on x0.3", 1, 0.3, 1, 1, 45},     {"cut-on x3", 1, 3, 1, 1, 45},
                                  {"wind 30 kt", 1, 1, 2, 1, 45},        {"sag x0.5", 1, 1, 1, 0.5, 45},
                                  {"sag x2", 1, 1, 1, 2, 45},            {"stations +-35 ft", 1, 1, 1, 1, 35},
                                  {"stations +-55 ft", 1, 1, 1, 1, 55}};
    std::string note;
    int same_band = 0, same_order = 0, total = 0;
    for (const Case& k : cases) {
      ls = k.station;
      const ctl::StateSpace f = maglev_filters(v_ft, k.psd, k.cut, k.wind);
      double wk[2]{};
      std::string bands[2];
      int j = 0;
      for (int idx : {1, 5}) {
        const auto& c = mcases[static_cast<std::size_t>(idx)];
        const Loop l = assemble(c.A, c.B, c.G, f, c.design, c.Cs, c.V);
        const Loop lp = assemble(c.A, c.B, c.G, direct, c.design, c.Cs, c.V);
        const Result res = evaluate("", l, &lp, maglev_rates(true), MatrixXd::Zero(3, l.np), ft, fundamental, harmonics, k.sag * sag);
        wk[j] = res.worst_wk;
        bands[j] = res.band;
        ++j;
      }
      ++total;
      same_band += bands[0] == mres[1].band && bands[1] == mres[5].band;
      same_order += (wk[1] < wk[0]) == (mres[5].worst_wk < mres[1].worst_wk);
      note += k.label + ": " + fmt(wk[0]) + " (" + bands[0] + ") / " + fmt(wk[1]) + " (" + bands[1] + "); ";
    }
    ls = ride_choices::station_ft;
    audit.unstated("S4.2/ride/sensitivity", static_cast<double>(same_band) / total, "walters::ride::covariance_response",
                   "fraction of " + std::to_string(total) + " one-at-a-time changes of the disturbance choices that leave the comfort band "
                   "of both LQR designs (without / with alpha_B) unchanged; the ranking of the two is unchanged in " +
                   std::to_string(same_order) + " of " + std::to_string(total) + ". Worst-station W_k rms (m/s^2), without / with alpha_B: " + note);
  }

  // ========================================================================= simulation
  std::mt19937_64 rng(ride_choices::seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  int sim_ok = 0, sim_total = 0;
  double worst_z = 0.0;
  std::string sim_text;
  auto record_sim = [&](const std::string& name, const SimStats& st, const VectorXd& cov, const std::vector<std::string>& labels) {
    bool ok = true;
    std::string note;
    for (Eigen::Index k = 0; k < cov.size(); ++k) {
      const double zs = std::abs(st.rms(k) - cov(k)) / st.stderr_rms(k);
      worst_z = std::max(worst_z, zs);
      ok = ok && zs < 4.0;
      note += labels[static_cast<std::size_t>(k)] + " " + fmt(st.rms(k)) + " vs " + fmt(cov(k)) + " (" + fmt(zs, 2) + " se); ";
    }
    ++sim_total;
    sim_ok += ok;
    sim_text += name + ": " + note;
  };
  // Maglev: the non-linear longitudinal equations (3.77), (3.78), (3.88)-(3.91) closed by the
  // linear controller, with the shaping filters. The loop is split into its linearisation F and
  // the non-linear remainder r = f(x) - (A x + B u + G d) of the plant rates, and advanced by
  // exponential Euler (exact for the linear part at any stiffness: the LTR and H-infinity
  // controllers have poles far faster than the plant, which an explicit Runge-Kutta step or a
  // sampled controller would distort), x+ = Phi x + Psi (Gamma n / sqrt(h) + r(x)),
  // Phi = e^{Fh}, Psi = int_0^h e^{Ft} dt (Eigen's matrix exponential via zoh_discretise).
  for (const auto& c : mcases) {
    const Loop& l = c.loop;
    const Eigen::Index np = l.np, n = l.sys.A.rows();
    const double h = 0.002;
    const ctl::StateSpace dist_only = inputs_only(l.sys, 0, l.nin_f);
    const LinearStep step = zoh(dist_only.A, MatrixXd::Identity(n, n), h);
    const MatrixXd psi_gamma = step.gamma * dist_only.B;
    const auto model = c.flexible ? mg::MaglevModel::flexible : mg::MaglevModel::rigid;
    const MatrixXd cf = MatrixXd(mfilt.C);
    const Eigen::Index f0 = np + l.nk; // first filter state
    const auto cs = rd::covariance_response({dist_only.A, dist_only.B, MatrixXd::Identity(n, n), MatrixXd::Zero(n, l.nin_f)},
                                            MatrixXd::Identity(l.nin_f, l.nin_f));
    VectorXd x = gaussian_draw(cs.state, rng, normal); // start in the linear loop's stationary state
    const MatrixXd m = maglev_rates(c.flexible);
    const auto steps = static_cast<std::size_t>(std::llround(ride_choices::sim_maglev_s / h));
    std::vector<VectorXd> samples;
    samples.reserve(steps);
    VectorXd r = VectorXd::Zero(n);
    for (std::size_t k = 0; k < steps; ++k) {
      const VectorXd xp = x.head(np);
      const VectorXd u = l.u_c * x;
      const VectorXd d = cf * x.segment(f0, l.nf);
      const VectorXd f = mg::longitudinal_rates(c.p, model, c.trim + xp, u, Eigen::Vector2d(d(0), d(1)));
      r.head(np) = f - (c.A * xp + c.B * u + c.G * d);
      VectorXd out(4);
      out << xp(0), xp(2), (m * f)(0), (m * f)(2);
      samples.push_back(out);
      VectorXd nn(l.nin_f);
      for (Eigen::Index i = 0; i < l.nin_f; ++i) nn(i) = normal(rng);
      x = step.phi * x + psi_gamma * (nn / std::sqrt(h)) + step.gamma * r;
    }
    const SimStats st = batch_stats(samples, ride_choices::batches);
    // Covariance values of the same outputs (disturbances only, ft and ft/s^2).
    const ctl::StateSpace out = outputs(l, m, MatrixXd::Zero(3, np));
    const auto cov = rd::covariance_response(inputs_only(out, 0, l.nin_f), MatrixXd::Identity(l.nin_f, l.nin_f));
    const Eigen::Index nu = l.u_c.rows();
    VectorXd cv(4);
    cv << cov.rms(0), cov.rms(2), cov.rms(np + nu + 0), cov.rms(np + nu + 2);
    record_sim(c.name, st, cv, {"z", "theta", "a_front", "a_rear"});
  }
  // Towed: the linear model (3.75) with each design, same scheme (exact ZOH of the whole loop
  // with the filter noise held over the step).
  for (const auto& [name, l] : tcases) {
    const double h = 0.002;
    const ctl::StateSpace dist_only = inputs_only(l.sys, 0, l.nin_f);
    const LinearStep st = zoh(dist_only.A, dist_only.B, h);
    const Eigen::Index n = l.sys.A.rows();
    const auto cs = rd::covariance_response({dist_only.A, dist_only.B, MatrixXd::Identity(n, n), MatrixXd::Zero(n, l.nin_f)},
                                            MatrixXd::Identity(l.nin_f, l.nin_f));
    VectorXd x = gaussian_draw(cs.state, rng, normal);
    const ctl::StateSpace out = outputs(l, tm, tn);
    const Eigen::Index nu = l.u_c.rows(), np = l.np;
    const auto steps = static_cast<std::size_t>(std::llround(ride_choices::sim_towed_s / h));
    std::vector<VectorXd> samples;
    samples.reserve(steps);
    for (std::size_t k = 0; k < steps; ++k) {
      VectorXd o(4);
      o << x(1), x(4), (out.C.row(np + nu + 0) * x)(0), (out.C.row(np + nu + 2) * x)(0);
      samples.push_back(o);
      VectorXd nn(l.nin_f);
      for (Eigen::Index i = 0; i < l.nin_f; ++i) nn(i) = normal(rng);
      x = st.phi * x + st.gamma * (nn / std::sqrt(h));
    }
    const SimStats ss = batch_stats(samples, ride_choices::batches);
    const auto cov = rd::covariance_response(inputs_only(out, 0, l.nin_f), MatrixXd::Identity(l.nin_f, l.nin_f));
    VectorXd cv(4);
    cv << cov.rms(1), cov.rms(4), cov.rms(np + nu + 0), cov.rms(np + nu + 2);
    record_sim(name, ss, cv, {"w", "delta", "a_front", "a_rear"});
  }
  audit.finding("S4.2/ride/simulation-confirms-covariance", sim_ok == sim_total, worst_z, "walters::ride::covariance_response",
              "seeded simulation (" + fmt(ride_choices::sim_maglev_s) + " s maglev non-linear, " + fmt(ride_choices::sim_towed_s) +
                  " s towed linear; standard error from " + std::to_string(ride_choices::batches) +
                  " batch means) against the covariance RMS, every design, within 4 standard errors: " + std::to_string(sim_ok) + " of " +
                  std::to_string(sim_total) + "; value: largest |difference| in standard errors. " + sim_text,
                "the covariance analysis is the project's; an independent time-domain method, the non-linear maglev equations "
                "included, must give the same RMS within the sampling error");
  return audit.finish();
}
