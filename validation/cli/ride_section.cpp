// Ride quality of the maglev and towed studies (see ride_section.hpp).

#include "ride_section.hpp"

#include "walters/control/frequency_response.hpp"
#include "walters/control/time_response.hpp"
#include "walters/maglev/ride_comfort.hpp"
#include "walters/ride/comfort.hpp"
#include "walters/ride/covariance.hpp"
#include "walters/ride/discrete_gust.hpp"
#include "walters/ride/dryden.hpp"
#include "walters/ride/guideway.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace walters::cli::ride_section {

namespace {

namespace rd = walters::ride;
namespace ctl = walters::control;
using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double ft = 0.3048;                           // m per ft
constexpr double knot_ft_s = 1852.0 / 3600.0 / ft;      // ft/s per knot
constexpr double iso_n0_per_m = 0.1;                    // ISO 8608 reference spatial frequency
constexpr double class_a_top_m3 = 32e-6;                // ISO 8608 upper limit of class A
constexpr int span_harmonics = 40;
constexpr int batches = 20;                             // batch means of the simulation
constexpr double sim_step_s = 0.01;
constexpr double sim_maglev_s = 60.0;                   // 1500 turbulence time constants
constexpr double sim_towed_s = 600.0;                   // 200 time constants L_w/V of the towed gust filter
constexpr std::uint64_t sim_seed = 20261219u;
constexpr Index figure_rows = 2000;                      // 20 s of the simulation in its figure
constexpr Index gust_samples = 1500;                    // over the gust and 5 s after it
constexpr double gust_settle_s = 5.0;
constexpr Index gust_thin = 2;                          // every 4th sample in the figure
const char* const station_names[3] = {"front", "centre", "rear"};

// Turbulence defaults: MIL-F-8785C 3.7.2.3 low-altitude model, light wind W_20 = 15 kt, at the
// height of the maglev guideway (20 ft, the model's reference height) and of the towed body
// (1000 ft, the top of the low-altitude model).
rd::DrydenTurbulence maglev_dryden() { return rd::dryden_low_altitude(20.0, 15.0 * knot_ft_s); }
rd::DrydenTurbulence towed_dryden() { return rd::dryden_low_altitude(1000.0, 15.0 * knot_ft_s); }

std::string unit_len(Vehicle v) { return v == Vehicle::maglev ? "ft" : "m"; }
std::string key_len(Vehicle v) { return v == Vehicle::maglev ? "_ft" : "_m"; }

// ISO 8608 class of G_d(n0): A below 32e-6 m^3, each class above 4 times wider.
std::string iso_class(double psd_m3) {
  double top = class_a_top_m3;
  for (char k = 'A'; k < 'H'; ++k, top *= 4.0)
    if (psd_m3 < top) return std::string(1, k);
  return "H";
}

// Exogenous-input-free closed loop of a design: state [x_p; x_K], u = u_c [x_p; x_K].
struct Core {
  MatrixXd F, u_c;
  Index np = 0, nk = 0;
};

Core core(const Plant& p, const Design& d) {
  Core c;
  c.np = p.A.rows();
  c.nk = d.K.A.rows();
  const MatrixXd kd = d.K.D * d.Cy;
  c.F = MatrixXd::Zero(c.np + c.nk, c.np + c.nk);
  c.F.topLeftCorner(c.np, c.np) = p.A + d.B * kd;
  c.u_c = MatrixXd::Zero(d.B.cols(), c.np + c.nk);
  c.u_c.leftCols(c.np) = kd;
  if (c.nk > 0) {
    c.F.topRightCorner(c.np, c.nk) = d.B * d.K.C;
    c.F.bottomLeftCorner(c.nk, c.np) = d.K.B * d.Cy;
    c.F.bottomRightCorner(c.nk, c.nk) = d.K.A;
    c.u_c.rightCols(c.nk) = d.K.C;
  }
  return c;
}

// The loop driven through the plant's G by `input` (columns of the exogenous input), with
// outputs [states; controls; accelerations].
ctl::StateSpace with_outputs(const Plant& p, const Core& c, const MatrixXd& f, const MatrixXd& b) {
  const Index n = f.rows(), nu = c.u_c.rows();
  ctl::StateSpace s{f, b, MatrixXd::Zero(c.np + nu + 3, n), MatrixXd::Zero(c.np + nu + 3, b.cols())};
  s.C.topLeftCorner(c.np, c.np).setIdentity();
  s.C.block(c.np, 0, nu, c.u_c.cols()) = c.u_c;
  s.C.bottomRows(3) = p.acc_rate * f.topRows(c.np);
  s.C.bottomLeftCorner(3, c.np) += p.acc_state;
  s.D.bottomRows(3) = p.acc_rate * b.topRows(c.np);
  return s;
}

// The loop with the shaping filter appended, driven by unit white noise.
ctl::StateSpace random_loop(const Plant& p, const Core& c, const ctl::StateSpace& filt) {
  const Index m = c.F.rows(), nf = filt.A.rows();
  MatrixXd f = MatrixXd::Zero(m + nf, m + nf), b = MatrixXd::Zero(m + nf, filt.B.cols());
  f.topLeftCorner(m, m) = c.F;
  f.block(0, m, c.np, nf) = p.G * filt.C;
  f.bottomRightCorner(nf, nf) = filt.A;
  b.bottomRows(nf) = filt.B;
  return with_outputs(p, c, f, b);
}

// The loop driven directly by column `channel` of G.
ctl::StateSpace direct_loop(const Plant& p, const Core& c, Index channel) {
  MatrixXd b = MatrixXd::Zero(c.F.rows(), 1);
  b.topRows(c.np) = p.G.col(channel);
  return with_outputs(p, c, c.F, b);
}

ctl::StateSpace row(const ctl::StateSpace& s, Index r) { return {s.A, s.B, s.C.row(r), s.D.row(r)}; }

// The shaping filters of the case's random disturbances: unit white noise -> the columns of G.
ctl::StateSpace disturbance_filter(const Case& c, Vehicle v, const Plant& p, double speed) {
  const std::string lk = key_len(v);
  const double sigma = c.num("turbulence.intensity" + lk + "_s"), scale = c.num("turbulence.scale_length" + lk);
  const ctl::StateSpace fw = rd::dryden_transverse_filter(sigma, scale, speed);
  if (v == Vehicle::towed) return fw; // G = L: the vertical gust w_F alone
  // Maglev: [z_T; w_G] from [n_r; n_w], roughness in feet from the ISO 8608 metric form.
  const rd::GuidewayRoughness r{c.num("roughness.reference_psd_m3") / (ft * ft * ft), iso_n0_per_m * ft,
                                c.num("roughness.cut_on_per_m") * ft};
  const ctl::StateSpace fr = rd::roughness_filter(r, speed);
  ctl::StateSpace s{MatrixXd::Zero(3, 3), MatrixXd::Zero(3, 2), MatrixXd::Zero(p.G.cols(), 3), MatrixXd::Zero(p.G.cols(), 2)};
  s.A(0, 0) = fr.A(0, 0);
  s.A.bottomRightCorner(2, 2) = fw.A;
  s.B(0, 0) = fr.B(0, 0);
  s.B.block(1, 1, 2, 1) = fw.B;
  s.C(p.track_channel, 0) = 1.0;
  s.C.block(p.gust_channel, 1, 1, 2) = fw.C;
  return s;
}

nlohmann::ordered_json named(const std::vector<std::string>& names, const VectorXd& v) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (Index i = 0; i < v.size(); ++i) j[names[static_cast<std::size_t>(i)]] = v(i);
  return j;
}

nlohmann::ordered_json stations(const VectorXd& v) { return named({"front", "centre", "rear"}, v); }

// Batch-means RMS and its standard error (the error of the mean square over the batches,
// carried to the RMS by d sqrt(m) = dm / (2 sqrt(m))).
struct SimStats {
  VectorXd rms, se;
};

SimStats batch_stats(const MatrixXd& samples) {
  const Index per = samples.rows() / batches, p = samples.cols();
  MatrixXd ms(p, batches);
  for (int b = 0; b < batches; ++b) ms.col(b) = samples.middleRows(b * per, per).array().square().colwise().mean().transpose();
  const VectorXd mean = ms.rowwise().mean();
  SimStats s{mean.cwiseSqrt(), VectorXd::Zero(p)};
  const VectorXd var = (ms.colwise() - mean).array().square().rowwise().sum() / (batches - 1);
  for (Index i = 0; i < p; ++i) s.se(i) = s.rms(i) > 0.0 ? std::sqrt(var(i) / batches) / (2.0 * s.rms(i)) : 0.0;
  return s;
}

// Exact discrete equivalent of x' = F x + B n (unit white n) over h by Van Loan's method:
// exp([-F, B B'; 0, F'] h_s) = [., E12; 0, E22], Phi = E22', Q_d = Phi E12 (independent of the
// Lyapunov solution the covariance analysis uses), at a substep h_s = h / 2^k with |F| h_s <= 1
// (e^{-F h} overflows for a fast controller pole), then doubled k times:
// Phi(2h) = Phi(h)^2, Q_d(2h) = Phi(h) Q_d(h) Phi(h)' + Q_d(h).
struct Discrete {
  MatrixXd phi, noise; // x+ = phi x + noise * standard normals
};

Discrete van_loan(const MatrixXd& f, const MatrixXd& b, double h) {
  const Index n = f.rows();
  const double norm = f.cwiseAbs().rowwise().sum().maxCoeff() * h;
  const int doublings = norm > 1.0 ? std::min(60, static_cast<int>(std::ceil(std::log2(norm)))) : 0;
  const double hs = std::ldexp(h, -doublings);
  MatrixXd m = MatrixXd::Zero(2 * n, 2 * n);
  m.topLeftCorner(n, n) = -f;
  m.topRightCorner(n, n) = b * b.transpose();
  m.bottomRightCorner(n, n) = f.transpose();
  const MatrixXd e = ctl::zoh_discretise(m, MatrixXd::Zero(2 * n, 1), hs).Phi;
  Discrete d;
  d.phi = e.bottomRightCorner(n, n).transpose();
  MatrixXd q = d.phi * e.topRightCorner(n, n);
  for (int k = 0; k < doublings; ++k) {
    q = (d.phi * q * d.phi.transpose() + q).eval();
    d.phi = (d.phi * d.phi).eval();
  }
  q = 0.5 * (q + q.transpose()).eval();
  const Eigen::SelfAdjointEigenSolver<MatrixXd> es(q);
  const VectorXd ev = es.eigenvalues();
  Index first = 0; // columns of the (numerically) zero eigenvalues draw nothing
  while (first < n - 1 && ev(first) <= 1e-14 * ev(n - 1)) ++first;
  d.noise = es.eigenvectors().rightCols(n - first) * ev.tail(n - first).cwiseMax(0.0).cwiseSqrt().asDiagonal();
  return d;
}

VectorXd draw(const MatrixXd& factor, std::mt19937_64& rng, std::normal_distribution<double>& normal) {
  VectorXd e(factor.cols());
  for (Index i = 0; i < e.size(); ++i) e(i) = normal(rng);
  return factor * e;
}

MatrixXd covariance_factor(const MatrixXd& x) {
  const Eigen::SelfAdjointEigenSolver<MatrixXd> es(0.5 * (x + x.transpose()));
  return es.eigenvectors() * es.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
}

std::string cell(double v) { return num(v, 4); }

// The frequency response of a single-output loop without feedthrough by its eigen-decomposition
// F = V diag(lambda) V^-1, computed once: H(j omega) = sum_i r_i / (j omega - lambda_i), O(n) per
// frequency. It is checked against walters::control::frequency_response() at two frequencies;
// when the eigenvectors are too ill-conditioned to agree to 1e-8 the exact solves are used.
class Response {
public:
  Response(const ctl::StateSpace& s, double w_lo, double w_hi) : s_(s) {
    const Eigen::ComplexEigenSolver<MatrixXd> es(s.A);
    lambda_ = es.eigenvalues();
    const Eigen::MatrixXcd v = es.eigenvectors();
    right_ = Eigen::PartialPivLU<Eigen::MatrixXcd>(v).solve(s.B.cast<std::complex<double>>());
    left_ = s.C.cast<std::complex<double>>() * v;
    modal_ = es.info() == Eigen::Success;
    const VectorXd ends = (VectorXd(2) << w_lo, w_hi).finished();
    const auto check = ctl::frequency_response(s.A, s.B, s.C, s.D, ends);
    for (Index k = 0; k < 2 && modal_; ++k) {
      const double exact = check.values[static_cast<std::size_t>(k)].cwiseAbs2().sum();
      modal_ = std::abs(power(ends(k)) - exact) <= 1e-8 * exact;
    }
  }
  /// sum_j |H_j(j omega)|^2.
  [[nodiscard]] double power(double w) const {
    if (!modal_) {
      const auto fr = ctl::frequency_response(s_.A, s_.B, s_.C, s_.D, VectorXd::Constant(1, w));
      return fr.values.front().cwiseAbs2().sum();
    }
    Eigen::RowVectorXcd h = Eigen::RowVectorXcd::Zero(s_.B.cols());
    for (Index i = 0; i < lambda_.size(); ++i) h += left_(i) / (std::complex<double>(0.0, w) - lambda_(i)) * right_.row(i);
    return h.cwiseAbs2().sum();
  }
  [[nodiscard]] VectorXd power(const VectorXd& omega) const {
    if (modal_) return omega.unaryExpr([this](double w) { return power(w); });
    const auto fr = ctl::frequency_response(s_.A, s_.B, s_.C, s_.D, omega);
    VectorXd out(omega.size());
    for (Index k = 0; k < omega.size(); ++k) out(k) = fr.values[static_cast<std::size_t>(k)].cwiseAbs2().sum();
    return out;
  }
  /// The peak of |H| over omega >= 0 (single input): the largest of a log grid joined with the
  /// poles' natural and damped frequencies (so no resonance falls between grid points),
  /// refined by golden-section search between the neighbours of the largest.
  [[nodiscard]] double peak() const {
    std::vector<double> w{0.0};
    for (Index i = 0; i < lambda_.size(); ++i) {
      if (std::abs(lambda_(i)) > 0.0) w.push_back(std::abs(lambda_(i)));
      if (std::abs(lambda_(i).imag()) > 0.0) w.push_back(std::abs(lambda_(i).imag()));
    }
    const double top = 10.0 * *std::max_element(w.begin(), w.end()) + 1.0;
    const double bottom = 1e-4 * top;
    for (int k = 0; k <= 120; ++k) w.push_back(bottom * std::pow(top / bottom, k / 120.0));
    std::sort(w.begin(), w.end());
    std::size_t best = 0;
    double p = -1.0;
    for (std::size_t k = 0; k < w.size(); ++k)
      if (const double v = power(w[k]); v > p) p = v, best = k;
    double lo = w[best > 0 ? best - 1 : 0], hi = w[std::min(best + 1, w.size() - 1)];
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = power(x1), f2 = power(x2);
    for (int it = 0; it < 80 && hi - lo > 1e-12 * hi; ++it) {
      if (f1 > f2) {
        hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = power(x1);
      } else {
        lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = power(x2);
      }
    }
    return std::sqrt(std::max({p, f1, f2}));
  }

private:
  ctl::StateSpace s_;
  Eigen::VectorXcd lambda_;
  Eigen::MatrixXcd right_, left_;
  bool modal_ = false;
};

// RMS of the stationary response of the three acceleration rows of a single-input loop `s` to
// the periodic input a sum_k c_k cos(k Omega t), unweighted and W_k-weighted:
// a sqrt(sum_k |H(jk Omega)|^2 c_k^2 / 2), the weighted one with |W_k(k Omega/2 pi)|^2 (ISO 2631-1
// Annex A evaluated directly). H by one eigen-decomposition of the loop; the centre row's
// unweighted value is checked against walters::ride::periodic_rms(), which computes every value
// when they differ by more than 1e-8 (ill-conditioned eigenvectors).
struct PeriodicRms {
  VectorXd plain = VectorXd::Zero(3), weighted = VectorXd::Zero(3);
};

PeriodicRms periodic_response(const ctl::StateSpace& s, const std::vector<double>& c, double amplitude, double fundamental) {
  const ctl::StateSpace wk = walters::maglev::iso2631_wk_filter();
  auto library = [&] {
    PeriodicRms p;
    for (Index i = 0; i < 3; ++i) {
      p.plain(i) = rd::periodic_rms(row(s, i), c, amplitude, fundamental);
      p.weighted(i) = rd::periodic_rms(rd::cascade(row(s, i), wk), c, amplitude, fundamental);
    }
    return p;
  };
  const Eigen::ComplexEigenSolver<MatrixXd> es(s.A);
  if (es.info() != Eigen::Success) return library();
  const Eigen::MatrixXcd v = es.eigenvectors();
  const Eigen::VectorXcd right = Eigen::PartialPivLU<Eigen::MatrixXcd>(v).solve(s.B.cast<std::complex<double>>());
  const Eigen::MatrixXcd left = s.C.cast<std::complex<double>>() * v;
  VectorXd sum = VectorXd::Zero(3), sum_w = VectorXd::Zero(3);
  for (std::size_t k = 1; k < c.size(); ++k) {
    if (c[k] == 0.0) continue;
    const double w = static_cast<double>(k) * fundamental;
    const Eigen::VectorXcd h =
        left * (right.array() / (std::complex<double>(0.0, w) - es.eigenvalues().array())).matrix() + s.D.col(0).cast<std::complex<double>>();
    const VectorXd g = h.cwiseAbs2() * (c[k] * c[k] / 2.0);
    sum += g;
    sum_w += g * std::norm(walters::maglev::iso2631_wk(w / (2.0 * std::numbers::pi)));
  }
  PeriodicRms p{std::abs(amplitude) * sum.cwiseSqrt(), std::abs(amplitude) * sum_w.cwiseSqrt()};
  const double check = rd::periodic_rms(row(s, 1), c, amplitude, fundamental);
  return std::abs(p.plain(1) - check) <= 1e-8 * check ? p : library();
}

} // namespace

Design state_feedback(std::string name, const MatrixXd& B, std::vector<std::string> controls, const MatrixXd& gain) {
  const Index n = gain.cols();
  return {std::move(name), B, std::move(controls),
          ctl::StateSpace{MatrixXd::Zero(0, 0), MatrixXd::Zero(0, n), MatrixXd::Zero(gain.rows(), 0), -gain},
          MatrixXd::Identity(n, n)};
}

void add_to_schema(Schema& s, Vehicle v) {
  const bool maglev = v == Vehicle::maglev;
  const rd::DrydenTurbulence t = maglev ? maglev_dryden() : towed_dryden();
  const double len = maglev ? 1.0 : ft; // ft -> the case's length unit
  const std::string lu = unit_len(v), lk = key_len(v), height = maglev ? "20 ft (the guideway)" : "1000 ft";
  s.keys.push_back(number("turbulence.intensity" + lk + "_s", lu + "/s", {0.0, 100.0 * len, false, false}, t.sigma_w * len,
                          "vertical intensity sigma_w of the Dryden turbulence (MIL-F-8785C 3.7, MIL-HDBK-1797 Appendix A); "
                          "default: the low-altitude model at h = " + height + ", light wind W_20 = 15 kt, sigma_w = 0.1 W_20; "
                          "0: no turbulence"));
  s.keys.push_back(number("turbulence.scale_length" + lk, lu, {0.0, 1e5 * len, true, false}, t.L_w * len,
                          "vertical scale length L_w of the Dryden form, met at the vehicle speed; default L_w = h "
                          "(MIL-F-8785C 3.7.2.3 low-altitude model)"));
  if (maglev) {
    s.keys.push_back(number("roughness.reference_psd_m3", "m^3", {0.0, 1.0, false, false}, 16e-6,
                            "guideway roughness: ISO 8608 displacement PSD G_d(n0) at n0 = 0.1 cycle/m, "
                            "G_d(n) = G_d(n0) n0^2/(n^2 + n_b^2); default 16e-6, the middle of ISO 8608 class A "
                            "(below 32e-6; each class above 4 times wider); 0: no roughness"));
    s.keys.push_back(number("roughness.cut_on_per_m", "cycle/m", {0.0, 0.1, true, false}, 0.01,
                            "cut-on n_b of the roughness spectrum, which makes its variance finite (project choice: "
                            "0.01, a 100 m wavelength)"));
    s.keys.push_back(number("guideway.span_ft", "ft", {0.0, 1e4, true, false}, 100.0,
                            "support spacing L_s of the guideway (Section 4.1 names the deflection between supports "
                            "without numbers; project choice 100 ft); the vehicle meets it at u0/L_s Hz"));
    s.keys.push_back(number("guideway.sag_ft", "ft", {0.0, 10.0, false, false}, 0.05,
                            "mid-span sag of each span (project choice L_s/2000, a common static deflection limit for "
                            "elevated guideways); 0: no periodic input"));
    s.keys.push_back(text("guideway.span_shape", {"uniform_load_beam", "one_minus_cosine"}, "uniform_load_beam",
                          "shape of each span's sag: the elastic curve of a simply supported beam under uniform load "
                          "(40 harmonics), or one harmonic (1 - cos)"));
  }
  s.keys.push_back(number("gust.amplitude" + lk + "_s", lu + "/s", {maglev ? -200.0 : -60.0, maglev ? 200.0 : 60.0, false, false}, 10.0 * len,
                          "amplitude U_m of the discrete vertical gust U(s) = U_m/2 (1 - cos(pi s/H)), 0 <= s <= 2H "
                          "(FAR 25.341(a) shape; project choice 10 ft/s)"));
  s.keys.push_back(number("gust.gradient_distance" + lk, lu, {1.0 * len, 1e4 * len, false, false}, 100.0 * len,
                          "gradient distance H of the discrete gust (FAR 25.341: 30 to 350 ft; project choice 100 ft)"));
  if (maglev)
    s.keys.push_back(number("ride.station_ft", "ft", {0.0, 100.0, false, false}, 45.0,
                            "passenger stations at the c.g. and this far ahead of and behind it (project choice 45 ft: "
                            "a 90 ft cabin in the 110 ft body of Section 5.1.2)"));
  s.keys.push_back(text("ride.simulation", {"off", "on"}, "off",
                        "on: a seeded simulation of every loop (exact discretisation, 0.01 s samples, " +
                            std::string(maglev ? "60" : "600") + " s, seed " + std::to_string(sim_seed) +
                            ") confirms the covariance RMS within its sampling error and gives the figure "
                            "ride_time_history; off (the default, so that sweeps stay fast): none"));

  const std::string st = maglev ? "the passengers: front +ride.station_ft, centre at the c.g., rear -ride.station_ft on "
                                  "the aft half, which bends"
                                : "fore ring (l_F ahead), c.g. and aft ring (l behind, on the aft body) as front, centre, rear";
  s.results.push_back(
      {"ride", "m/s^2, case units",
       "ride quality under the disturbance sections, by covariance analysis (shaping filters appended to each closed "
       "loop, Lyapunov equation): `disturbances` (the inputs as used" +
           std::string(maglev ? ", the ISO 8608 class, the roughness RMS and the span passing frequency" : "") +
           "), `stations` (" + st + "), `W_d` (computed: false, with the reason), `designs`, `judgements`"});
  s.results.push_back(
      {"ride.designs.NAME", "case units, rad, m/s^2",
       "per design (" + std::string(maglev ? "lqr; robust with the flexible model" : "eta_only, eta_and_xi, robust") +
           "; `not_available` with the reason when its loop is not stable): state_rms, control_rms_rad, "
           "acceleration_rms_m_s2 (random part" + std::string(maglev ? "; periodic_acceleration_rms_m_s2 the guideway deflection" : "") +
           "), wk_rms_m_s2 (ISO 2631-1 W_k-weighted, random and periodic together; also wk_random_rms_m_s2" +
           std::string(maglev ? ", wk_periodic_rms_m_s2" : "") +
           "), worst_station, worst_wk_rms_m_s2, comfort_band (ISO 2631-1 Annex C), bode_peak_dB (the thesis's "
           "judgement: the peak of the " + std::string(maglev ? "z/z_T" : "w/w_F") + " Bode magnitude" +
           "), gust_peak_acceleration_m_s2 (the discrete gust), simulation (rms, standard_error from " +
           std::to_string(batches) + " batch means, largest_deviation_in_standard_errors; null when ride.simulation is off)"});
  s.results.push_back({"ride.judgements", "-",
                       "best_by_bode and best_by_wk (the design with the lowest Bode peak and the lowest worst-station W_k "
                       "RMS) and agree (null with fewer than two designs)"});
}

std::vector<std::string> cross_check(const Case& c, Vehicle v) {
  std::vector<std::string> p;
  if (v == Vehicle::maglev && c.num("guideway.sag_ft") > 0.01 * c.num("guideway.span_ft"))
    p.push_back(c.where("guideway.sag_ft") + " must be <= guideway.span_ft / 100 = " + num(0.01 * c.num("guideway.span_ft")) +
                " (a small deflection of the span), got " + num(c.num("guideway.sag_ft")));
  return p;
}

RideOutcome evaluate(const Case& c, Vehicle v, const Plant& p, const std::vector<Design>& designs, double speed) {
  const bool maglev = v == Vehicle::maglev;
  const std::string lk = key_len(v), lu = unit_len(v);
  const double to_si = p.acc_to_m_s2;
  RideOutcome out;
  auto& j = out.json;
  const ctl::StateSpace filt = disturbance_filter(c, v, p, speed);
  const ctl::StateSpace wk = walters::maglev::iso2631_wk_filter();

  // Disturbances as used.
  nlohmann::ordered_json dist;
  dist["turbulence"] = {{"model", "Dryden, vertical component (MIL-F-8785C 3.7)"},
                        {"intensity" + lk + "_s", c.num("turbulence.intensity" + lk + "_s")},
                        {"scale_length" + lk, c.num("turbulence.scale_length" + lk)},
                        {"time_constant_s", c.num("turbulence.scale_length" + lk) / speed}};
  std::vector<double> harmonics;
  double sag = 0.0, fundamental = 0.0;
  if (maglev) {
    const rd::GuidewayRoughness r{c.num("roughness.reference_psd_m3"), iso_n0_per_m, c.num("roughness.cut_on_per_m")};
    dist["roughness"] = {{"model", "ISO 8608, G_d(n) = G_d(n0) n0^2/(n^2 + n_b^2)"},
                         {"reference_psd_m3", r.reference_psd},
                         {"reference_wavenumber_per_m", iso_n0_per_m},
                         {"cut_on_per_m", r.cut_on_wavenumber},
                         {"iso_8608_class", iso_class(r.reference_psd)},
                         {"rms_m", std::sqrt(rd::roughness_variance(r))}};
    const bool beam = c.text("guideway.span_shape") == "uniform_load_beam";
    harmonics = rd::span_deflection_harmonics(beam ? rd::SpanShape::uniform_load_beam : rd::SpanShape::one_minus_cosine,
                                              beam ? span_harmonics : 1);
    sag = -c.num("guideway.sag_ft"); // z_T up: the guideway sags down
    fundamental = 2.0 * std::numbers::pi * speed / c.num("guideway.span_ft");
    dist["guideway"] = {{"span_ft", c.num("guideway.span_ft")},
                        {"sag_ft", c.num("guideway.sag_ft")},
                        {"span_shape", c.text("guideway.span_shape")},
                        {"harmonics", static_cast<int>(harmonics.size()) - 1},
                        {"passing_frequency_hz", fundamental / (2.0 * std::numbers::pi)}};
  }
  const double gust_u = c.num("gust.amplitude" + lk + "_s"), gust_h = c.num("gust.gradient_distance" + lk);
  dist["gust"] = {{"shape", "1 - cos (FAR 25.341(a))"},
                  {"amplitude" + lk + "_s", gust_u},
                  {"gradient_distance" + lk, gust_h},
                  {"duration_s", 2.0 * gust_h / speed}};
  j["method"] = "covariance analysis: shaping filters driven by unit white noise appended to each closed loop, "
                "stationary covariance from the Lyapunov equation (walters::ride::covariance_response); sensor noise "
                "not included";
  j["disturbances"] = dist;
  const std::vector<double> st = maglev ? std::vector<double>{c.num("ride.station_ft"), 0.0, -c.num("ride.station_ft")}
                                        : std::vector<double>{};
  j["stations"] = maglev ? nlohmann::ordered_json{{"front_ft", st[0]}, {"centre_ft", st[1]}, {"rear_ft", st[2]}}
                         : nlohmann::ordered_json{{"front", "fore ring"}, {"centre", "c.g."}, {"rear", "aft ring"}};
  j["W_d"] = {{"computed", false},
              {"reason", p.w_d_reason}};

  // Frequency grid of the PSD figure and the simulation's settings.
  const VectorXd f_hz = ctl::logspace_omega(0.05, 50.0, 150);
  Figure psd{"ride_psd",
             "W_k-weighted PSD of the centre vertical acceleration (random disturbances; the CSV also holds the unweighted PSD)",
             {"f_Hz"}, {}, 0, {}, "", "l", {}};
  const double sim_s = c.text("ride.simulation") == "on" ? (maglev ? sim_maglev_s : sim_towed_s) : 0.0;
  const auto steps = static_cast<Index>(std::llround(sim_s / sim_step_s));
  const Index shown = std::min<Index>(steps, figure_rows); // the first figure_rows samples, unthinned
  Figure hist{"ride_time_history", "Seeded simulation: centre vertical acceleration (random disturbances, first 20 s)",
              {"t_s"}, {}, 0, {}, "set xlabel 'time (s)'\nset ylabel 'acceleration (m/s^2)'\nset key top right", "l", {}};
  for (Index k = 0; k < shown; ++k) hist.rows.push_back({static_cast<double>(k) * sim_step_s});
  Figure gust_fig{"ride_gust_response", "Discrete (1 - cos) gust met from rest: centre vertical acceleration",
                  {"t_s", "gust (" + lu + "/s)"}, {}, 0, {},
                  "set xlabel 'time (s)'\nset ylabel 'acceleration (m/s^2)'\nset key top right", "l", {}};
  std::mt19937_64 rng(sim_seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  double psd_max = 0.0;

  nlohmann::ordered_json dj = nlohmann::ordered_json::object();
  std::string md = "### Ride quality (covariance analysis; ISO 2631-1 W_k)\n\n";
  md += "| design | RMS a front / centre / rear (m/s²) | W_k RMS front / centre / rear (m/s²) | comfort band (worst station) | peak of " +
        p.bode_name + " (dB) | gust peak a (m/s²) | simulation / covariance (worst station) |\n|---|---|---|---|---|---|---|\n";
  std::string best_bode, best_wk;
  double best_bode_db = HUGE_VAL, best_wk_v = HUGE_VAL;
  int available = 0;
  for (const Design& d : designs) {
    nlohmann::ordered_json r;
    const Core cr = core(p, d);
    const double re = cr.F.eigenvalues().real().maxCoeff();
    if (!(re < 0.0)) {
      r["not_available"] = "the closed loop is not stable (largest real part " + num(re) + " 1/s)";
      dj[d.name] = r;
      md += "| " + d.name + " | not available: closed loop unstable | | | | | |\n";
      continue;
    }
    const ctl::StateSpace loop = random_loop(p, cr, filt);
    const Index np = cr.np, nu = cr.u_c.rows(), acc0 = np + nu;
    const auto cov = rd::covariance_response(loop, MatrixXd::Identity(loop.B.cols(), loop.B.cols()));
    const VectorXd acc = cov.rms.tail(3) * to_si;
    VectorXd wk_rand(3), wk_per = VectorXd::Zero(3), acc_per = VectorXd::Zero(3), gust_peak(3);
    for (Index i = 0; i < 3; ++i)
      wk_rand(i) = to_si * rd::covariance_response(rd::cascade(row(loop, acc0 + i), wk), MatrixXd::Identity(loop.B.cols(), loop.B.cols())).rms(0);
    if (maglev) {
      const ctl::StateSpace track = direct_loop(p, cr, p.track_channel);
      const PeriodicRms pr = periodic_response({track.A, track.B, track.C.bottomRows(3), track.D.bottomRows(3)}, harmonics, sag, fundamental);
      acc_per = to_si * pr.plain;
      wk_per = to_si * pr.weighted;
    }
    const VectorXd wk_total = (wk_rand.array().square() + wk_per.array().square()).sqrt();
    Index worst = 0;
    const double worst_wk = wk_total.maxCoeff(&worst);
    const std::string band = rd::iso2631_comfort_band(worst_wk);
    // The thesis's Bode measure: the peak of |z/z_T| (maglev) or |w/w_F| (towed) of the loop.
    MatrixXd bb = MatrixXd::Zero(cr.F.rows(), 1), bc = MatrixXd::Zero(1, cr.F.rows());
    bb.topRows(np) = p.G.col(p.bode_channel);
    bc(0, p.bode_state) = 1.0;
    const double bode_db = 20.0 * std::log10(Response({cr.F, bb, bc, MatrixXd::Zero(1, 1)}, 0.1, 100.0).peak());
    // The discrete gust met at the vehicle speed, from rest.
    const ctl::StateSpace gl = direct_loop(p, cr, p.gust_channel);
    const double gust_s = 2.0 * gust_h / speed;
    const Index ng = gust_samples;
    const double h = (gust_s + gust_settle_s) / static_cast<double>(ng - 1);
    MatrixXd ug(ng, 1);
    for (Index k = 0; k < ng; ++k) ug(k, 0) = rd::one_minus_cosine_gust(gust_u, gust_h, speed * static_cast<double>(k) * h);
    const auto tr = ctl::simulate_zoh(gl.A, gl.B, gl.C.bottomRows(3), gl.D.bottomRows(3), ug, h);
    gust_peak = tr.y.cwiseAbs().colwise().maxCoeff().transpose() * to_si;
    if (gust_fig.rows.empty())
      for (Index k = 0; k < ng; k += gust_thin) gust_fig.rows.push_back({static_cast<double>(k) * h, ug(k, 0)});
    gust_fig.columns.push_back(d.name + ": a centre (m/s^2)");
    gust_fig.y.push_back(static_cast<int>(gust_fig.columns.size() - 1));
    for (Index k = 0, i = 0; k < ng; k += gust_thin, ++i) gust_fig.rows[static_cast<std::size_t>(i)].push_back(tr.y(k, 1) * to_si);

    r["state_rms"] = named(p.states, cov.rms.head(np));
    r["control_rms_rad"] = named(d.controls, cov.rms.segment(np, nu));
    r["acceleration_rms_m_s2"] = stations(acc);
    if (maglev) r["periodic_acceleration_rms_m_s2"] = stations(acc_per);
    r["wk_random_rms_m_s2"] = stations(wk_rand);
    if (maglev) r["wk_periodic_rms_m_s2"] = stations(wk_per);
    r["wk_rms_m_s2"] = stations(wk_total);
    r["worst_station"] = station_names[worst];
    r["worst_wk_rms_m_s2"] = worst_wk;
    r["comfort_band"] = band;
    r["bode_peak_dB"] = bode_db;
    r["gust_peak_acceleration_m_s2"] = stations(gust_peak);

    // PSD of the centre acceleration: 2 sum_j |H_j(j 2 pi f)|^2 per Hz for unit white inputs.
    const ctl::StateSpace centre = row(loop, acc0 + 1);
    const VectorXd gain = Response(centre, 2.0 * std::numbers::pi * f_hz(0), 2.0 * std::numbers::pi * f_hz(f_hz.size() - 1))
                              .power(2.0 * std::numbers::pi * f_hz);
    const std::size_t col = psd.columns.size();
    psd.columns.push_back(d.name + ": a centre");
    psd.columns.push_back(d.name + ": W_k a centre");
    psd.y.push_back(static_cast<int>(col + 1)); // the weighted curve drawn (a sweep overlays 8 runs), both in the CSV
    for (Index k = 0; k < f_hz.size(); ++k) {
      if (psd.rows.size() <= static_cast<std::size_t>(k)) psd.rows.push_back({f_hz(k)});
      const double s = 2.0 * gain(k) * to_si * to_si;
      psd.rows[static_cast<std::size_t>(k)].push_back(s);
      psd.rows[static_cast<std::size_t>(k)].push_back(s * std::norm(walters::maglev::iso2631_wk(f_hz(k))));
      psd_max = std::max(psd_max, s);
    }

    // Seeded simulation of the same loop.
    std::string sim_cell = "-";
    if (steps > 0) {
      const Discrete dd = van_loan(loop.A, loop.B, sim_step_s);
      const MatrixXd cacc = loop.C.bottomRows(3);
      VectorXd x = draw(covariance_factor(cov.state), rng, normal); // start in the stationary state
      MatrixXd samples(steps, 3);
      const std::size_t hcol = hist.columns.size();
      hist.columns.push_back(d.name + ": a centre (m/s^2)");
      hist.y.push_back(static_cast<int>(hcol));
      VectorXd e(dd.noise.cols()), next(x.size());
      Eigen::Vector3d a;
      for (Index k = 0; k < steps; ++k) {
        a.noalias() = cacc * x;
        samples.row(k) = a.transpose() * to_si;
        if (k < shown) hist.rows[static_cast<std::size_t>(k)].push_back(samples(k, 1));
        for (Index i = 0; i < e.size(); ++i) e(i) = normal(rng);
        next.noalias() = dd.phi * x;
        next.noalias() += dd.noise * e;
        x.swap(next);
      }
      const SimStats ss = batch_stats(samples);
      double zmax = 0.0;
      for (Index i = 0; i < 3; ++i) {
        const double diff = std::abs(ss.rms(i) - acc(i));
        zmax = std::max(zmax, ss.se(i) > 0.0 ? diff / ss.se(i) : (diff == 0.0 ? 0.0 : HUGE_VAL));
      }
      r["simulation"] = {{"duration_s", sim_s},
                         {"step_s", sim_step_s},
                         {"seed", sim_seed},
                         {"batches", batches},
                         {"acceleration_rms_m_s2", stations(ss.rms)},
                         {"standard_error_m_s2", stations(ss.se)},
                         {"largest_deviation_in_standard_errors", std::isfinite(zmax) ? nlohmann::ordered_json(zmax) : nlohmann::ordered_json()}};
      sim_cell = cell(ss.rms(worst)) + " / " + cell(acc(worst)) + " (" + num(zmax, 2) + " s.e.)";
    } else {
      r["simulation"] = nullptr;
    }
    dj[d.name] = r;
    ++available;
    if (bode_db < best_bode_db) best_bode_db = bode_db, best_bode = d.name;
    if (worst_wk < best_wk_v) best_wk_v = worst_wk, best_wk = d.name;
    out.summary.push_back({"ride_" + d.name + "_worst_wk_rms", "m/s^2", worst_wk});
    out.summary.push_back({"ride_" + d.name + "_centre_acceleration_rms", "m/s^2", acc(1)});
    md += "| " + d.name + " | " + cell(acc(0)) + " / " + cell(acc(1)) + " / " + cell(acc(2)) + " | " + cell(wk_total(0)) + " / " +
          cell(wk_total(1)) + " / " + cell(wk_total(2)) + " | " + band + " (" + station_names[worst] + ") | " + cell(bode_db) +
          " | " + cell(gust_peak.maxCoeff()) + " | " + sim_cell + " |\n";
  }
  j["designs"] = dj;
  j["judgements"] = {{"best_by_bode", available ? nlohmann::ordered_json(best_bode) : nlohmann::ordered_json()},
                     {"best_by_wk", available ? nlohmann::ordered_json(best_wk) : nlohmann::ordered_json()},
                     {"agree", available > 1 ? nlohmann::ordered_json(best_bode == best_wk) : nlohmann::ordered_json()}};
  psd.setup = std::string(psd_max > 0.0 ? "set logscale xy\n" : "set logscale x\n") +
              "set xlabel 'frequency (Hz)'\nset ylabel 'PSD ((m/s^2)^2/Hz)'\nset key bottom left";
  if (available > 0) out.figures.push_back(psd);
  if (available > 0) out.figures.push_back(gust_fig);
  if (available > 0 && steps > 0) out.figures.push_back(hist);
  md += "\nRandom part: " + std::string(maglev ? "ISO 8608 roughness and " : "") + "Dryden vertical turbulence" +
        (maglev ? "; periodic part: the guideway sag between supports, at " + num(fundamental / (2.0 * std::numbers::pi), 4) + " Hz" : "") +
        ". W_k is ISO 2631-1's vertical weighting; W_d (lateral) is not computed: " + j["W_d"]["reason"].get<std::string>() +
        ". Gust: the (1 − cos) vertical gust of " + num(gust_u) + " " + lu + "/s over " + num(gust_h) + " " + lu +
        ". Figures: `figures/ride_psd`, `figures/ride_gust_response`" +
        (steps > 0 ? ", `figures/ride_time_history`" : " (no seeded simulation: ride.simulation = \"off\")") + ".\n";
  out.markdown = md;
  return out;
}

} // namespace walters::cli::ride_section
