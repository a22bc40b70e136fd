// Test: the `ride` field of result.json (maglev and towed studies).
//  1. Its RMS accelerations and states equal the library's covariance analysis
//     (walters::ride::covariance_response) of the closed loop rebuilt here from the run's own
//     result.json matrices (A, B, G or L, K) and the case's disturbance inputs (relative 1e-9:
//     the same Lyapunov equation assembled independently, rounding only).
//     Its Bode peak equals walters::control::hinf_norm() of the same loop's |w/w_F| or |z/z_T|
//     (1e-6 dB: a grid search refined by golden section against the exact norm).
//  2. The seeded simulation agrees with the covariance within 4 of its standard errors at every
//     station of every design (batch means; the bound of validation/programs/ride_quality.cpp).
//  3. Metamorphic (linearity of the loop in the disturbance): zero intensity gives zero RMS;
//     doubling the turbulence intensity doubles the turbulence RMS, doubling the sag doubles the
//     periodic RMS, four times the roughness PSD doubles the roughness RMS (relative 1e-9).
//   walters_cli_ride CASES_DIR

#include "case.hpp"
#include "study.hpp"

#include "walters/control/hinf.hpp"
#include "walters/ride/covariance.hpp"
#include "walters/ride/dryden.hpp"
#include "walters/ride/guideway.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>

using namespace walters::cli;
using Eigen::MatrixXd;

namespace {

int failures = 0;

std::string text(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

void expect(bool ok, const std::string& what) {
  std::cout << (ok ? "ok   " : "FAIL ") << what << '\n';
  if (!ok) ++failures;
}

void expect_near(double got, double want, double rel, const std::string& what) {
  const bool ok = std::abs(got - want) <= rel * std::abs(want);
  expect(ok, what + ": got " + std::to_string(got) + ", expected " + std::to_string(want));
}

MatrixXd matrix(const nlohmann::ordered_json& rows) {
  MatrixXd m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows.at(0).size()));
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) m(i, j) = rows.at(static_cast<std::size_t>(i)).at(static_cast<std::size_t>(j)).get<double>();
  return m;
}

nlohmann::ordered_json run(const std::filesystem::path& file, const std::vector<Override>& set) {
  return run_study(load_case(file, set)).result;
}

double acc(const nlohmann::ordered_json& r, const std::string& design, const std::string& field, const std::string& station) {
  return r.at("ride").at("designs").at(design).at(field).at(station).get<double>();
}

// The RMS of the centre acceleration a = m_rate x' + m_state x of x' = F x + Bn n by the
// library, and of state `s`.
std::pair<double, double> library_rms(const MatrixXd& f, const MatrixXd& bn, const MatrixXd& m_rate, const MatrixXd& m_state,
                                      Eigen::Index s) {
  const Eigen::Index n = f.rows();
  MatrixXd c = MatrixXd::Zero(2, n);
  c.row(0) = m_rate * f.topRows(m_rate.cols());
  c.block(0, 0, 1, m_state.cols()) += m_state;
  c(1, s) = 1.0;
  const auto cov = walters::ride::covariance_response({f, bn, c, MatrixXd::Zero(2, bn.cols())}, MatrixXd::Identity(bn.cols(), bn.cols()));
  return {cov.rms(0), cov.rms(1)};
}

void check_simulation(const nlohmann::ordered_json& r, const std::string& study) {
  for (const auto& [name, d] : r.at("ride").at("designs").items()) {
    if (d.contains("not_available")) continue;
    const auto& z = d.at("simulation").at("largest_deviation_in_standard_errors");
    expect(z.is_number() && z.get<double>() < 4.0,
           study + " " + name + ": simulation within 4 standard errors of the covariance (" + z.dump() + ")");
  }
}

void towed(const std::filesystem::path& file) {
  const std::vector<Override> base_set{{"ride.simulation", "on"}};
  const Case c = load_case(file, base_set);
  const auto r = run_study(c).result;
  const MatrixXd a = matrix(r.at("A")), b = matrix(r.at("B")), l = matrix(r.at("L"));
  const MatrixXd k = matrix(r.at("designs").at("eta_and_xi").at("K"));
  const double u0 = c.num("flight.speed_m_s");
  const auto filt = walters::ride::dryden_transverse_filter(c.num("turbulence.intensity_m_s"), c.num("turbulence.scale_length_m"), u0);
  MatrixXd f = MatrixXd::Zero(8, 8), bn = MatrixXd::Zero(8, 1);
  f.topLeftCorner(6, 6) = a - b * k;
  f.topRightCorner(6, 2) = l * filt.C;
  f.bottomRightCorner(2, 2) = filt.A;
  bn.bottomRows(2) = filt.B;
  MatrixXd m_rate = MatrixXd::Zero(1, 6), m_state = MatrixXd::Zero(1, 6);
  m_rate(0, 1) = 1.0;     // w'
  m_state(0, 3) = -u0;    // - U0 q: normal acceleration at the c.g.
  const auto [a_c, w_rms] = library_rms(f, bn, m_rate, m_state, 1);
  expect_near(acc(r, "eta_and_xi", "acceleration_rms_m_s2", "centre"), a_c, 1e-9, "towed eta_and_xi centre acceleration RMS = library");
  expect_near(r.at("ride").at("designs").at("eta_and_xi").at("state_rms").at("w").get<double>(), w_rms, 1e-9,
              "towed eta_and_xi w RMS = library");
  MatrixXd e_w = MatrixXd::Zero(1, 6);
  e_w(0, 1) = 1.0;
  const double bode = 20.0 * std::log10(walters::control::hinf_norm(a - b * k, l, e_w, MatrixXd::Zero(1, 1)));
  const double got = r.at("ride").at("designs").at("eta_and_xi").at("bode_peak_dB").get<double>();
  expect(std::abs(got - bode) < 1e-6, "towed eta_and_xi Bode peak " + std::to_string(got) + " dB = hinf_norm " + std::to_string(bode));
  check_simulation(r, "towed");

  const auto zero = run(file, {{"turbulence.intensity_m_s", "0"}, {"ride.simulation", "off"}});
  for (const char* st : {"front", "centre", "rear"})
    expect(acc(zero, "eta_only", "wk_rms_m_s2", st) == 0.0 && acc(zero, "eta_only", "acceleration_rms_m_s2", st) == 0.0,
           std::string("towed: zero turbulence gives zero RMS at ") + st);
  const auto twice = run(file, {{"turbulence.intensity_m_s", text(2.0 * c.num("turbulence.intensity_m_s"))},
                                {"ride.simulation", "off"}});
  for (const char* st : {"front", "centre", "rear"})
    expect_near(acc(twice, "eta_only", "wk_rms_m_s2", st), 2.0 * acc(r, "eta_only", "wk_rms_m_s2", st), 1e-9,
                std::string("towed: doubled turbulence doubles the W_k RMS at ") + st);
}

void maglev(const std::filesystem::path& file) {
  const Case c = load_case(file, {{"ride.simulation", "on"}});
  const auto r = run_study(c).result;
  const MatrixXd a = matrix(r.at("A")), b = matrix(r.at("B")), g = matrix(r.at("G")), k = matrix(r.at("K"));
  const double v = c.num("vehicle.speed_ft_s"), ft = 0.3048;
  const auto fw = walters::ride::dryden_transverse_filter(c.num("turbulence.intensity_ft_s"), c.num("turbulence.scale_length_ft"), v);
  const walters::ride::GuidewayRoughness rough{c.num("roughness.reference_psd_m3") / (ft * ft * ft), 0.1 * ft,
                                               c.num("roughness.cut_on_per_m") * ft};
  const auto fr = walters::ride::roughness_filter(rough, v);
  const Eigen::Index n = a.rows();
  MatrixXd f = MatrixXd::Zero(n + 3, n + 3), bn = MatrixXd::Zero(n + 3, 2);
  f.topLeftCorner(n, n) = a - b * k;
  f.block(0, n, n, 1) = g.col(0) * fr.C;      // z_T from the roughness filter
  f.block(0, n + 1, n, 2) = g.col(1) * fw.C;  // w_G from the Dryden filter
  f(n, n) = fr.A(0, 0);
  f.bottomRightCorner(2, 2) = fw.A;
  bn(n, 0) = fr.B(0, 0);
  bn.block(n + 1, 1, 2, 1) = fw.B;
  MatrixXd m_rate = MatrixXd::Zero(1, n);
  m_rate(0, 1) = 1.0; // z'' at the c.g.
  const auto [a_c, z_rms] = library_rms(f, bn, m_rate, MatrixXd::Zero(1, n), 0);
  expect_near(acc(r, "lqr", "acceleration_rms_m_s2", "centre"), a_c * ft, 1e-9, "maglev lqr centre acceleration RMS = library");
  expect_near(r.at("ride").at("designs").at("lqr").at("state_rms").at("z").get<double>(), z_rms, 1e-9, "maglev lqr z RMS = library");
  // The periodic part: walters::ride::periodic_rms() of the acceleration z'' = (A - B K)_w x + G_w z_T
  // at the c.g. for the guideway sag (1e-9).
  const bool beam = c.text("guideway.span_shape") == "uniform_load_beam";
  const auto harm = walters::ride::span_deflection_harmonics(beam ? walters::ride::SpanShape::uniform_load_beam
                                                                  : walters::ride::SpanShape::one_minus_cosine, beam ? 40 : 1);
  const MatrixXd acl = a - b * k;
  const walters::control::StateSpace track{acl, g.col(0), acl.row(1), g.block(1, 0, 1, 1)};
  const double per = walters::ride::periodic_rms(track, harm, -c.num("guideway.sag_ft"), 2.0 * std::acos(-1.0) * v / c.num("guideway.span_ft"));
  expect_near(acc(r, "lqr", "periodic_acceleration_rms_m_s2", "centre"), per * ft, 1e-9, "maglev lqr centre periodic RMS = library");
  MatrixXd e_z = MatrixXd::Zero(1, n);
  e_z(0, 0) = 1.0;
  const double bode = 20.0 * std::log10(walters::control::hinf_norm(a - b * k, g.col(0), e_z, MatrixXd::Zero(1, 1)));
  const double got = r.at("ride").at("designs").at("lqr").at("bode_peak_dB").get<double>();
  expect(std::abs(got - bode) < 1e-6, "maglev lqr Bode peak " + std::to_string(got) + " dB = hinf_norm " + std::to_string(bode));
  check_simulation(r, "maglev");

  const std::vector<Override> quiet{{"ride.simulation", "off"}};
  auto with = [&](std::vector<Override> o) {
    o.insert(o.end(), quiet.begin(), quiet.end());
    return run(file, o);
  };
  const auto none = with({{"turbulence.intensity_ft_s", "0"}, {"roughness.reference_psd_m3", "0"}, {"guideway.sag_ft", "0"}});
  for (const char* st : {"front", "centre", "rear"})
    expect(acc(none, "lqr", "wk_rms_m_s2", st) == 0.0 && acc(none, "lqr", "acceleration_rms_m_s2", st) == 0.0 &&
               acc(none, "lqr", "periodic_acceleration_rms_m_s2", st) == 0.0,
           std::string("maglev: no disturbance gives zero RMS at ") + st);
  const double sigma = c.num("turbulence.intensity_ft_s"), psd = c.num("roughness.reference_psd_m3"), sag = c.num("guideway.sag_ft");
  const auto both_twice = with({{"turbulence.intensity_ft_s", text(2.0 * sigma)}, {"roughness.reference_psd_m3", text(4.0 * psd)}});
  const auto sag_twice = with({{"guideway.sag_ft", text(2.0 * sag)}});
  for (const char* st : {"front", "centre", "rear"}) {
    expect_near(acc(both_twice, "lqr", "acceleration_rms_m_s2", st), 2.0 * acc(r, "lqr", "acceleration_rms_m_s2", st), 1e-9,
                std::string("maglev: 2x turbulence and 4x roughness PSD double the random RMS at ") + st);
    expect_near(acc(sag_twice, "lqr", "periodic_acceleration_rms_m_s2", st), 2.0 * acc(r, "lqr", "periodic_acceleration_rms_m_s2", st),
                1e-9, std::string("maglev: doubled sag doubles the periodic RMS at ") + st);
  }
}

} // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: walters_cli_ride CASES_DIR\n";
    return 2;
  }
  const std::filesystem::path cases = argv[1];
  try {
    towed(cases / "towed.toml");
    maglev(cases / "maglev.toml");
  } catch (const std::exception& e) {
    std::cerr << "FAIL exception: " << e.what() << '\n';
    return 1;
  }
  std::cout << failures << " failures\n";
  return failures == 0 ? 0 : 1;
}
