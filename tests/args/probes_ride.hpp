#pragma once
// Probes and fuzz cases of walters::ride (disturbance models, covariance analysis, ISO 2631-1
// comfort scale).
#include "arg_probes.hpp"

#include "walters/ride/comfort.hpp"
#include "walters/ride/covariance.hpp"
#include "walters/ride/discrete_gust.hpp"
#include "walters/ride/dryden.hpp"
#include "walters/ride/guideway.hpp"

namespace walters::args {

inline Table ride_table() {
  namespace rd = walters::ride;
  using Eigen::MatrixXd;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const rd::GuidewayRoughness rough{16e-6, 0.1, 0.01};
  const control::StateSpace lag{MatrixXd::Constant(1, 1, -2.0), MatrixXd::Constant(1, 1, 1.0),
                                MatrixXd::Constant(1, 1, 1.0), MatrixXd::Zero(1, 1)};
  const control::StateSpace osc{(MatrixXd(2, 2) << 0, 1, -4, -0.4).finished(), (MatrixXd(2, 1) << 0, 1).finished(),
                                MatrixXd::Identity(2, 2), MatrixXd::Zero(2, 1)};
  Table t{"ride", {}, {}};
  t.probes = {
      {"walters::ride::dryden_low_altitude", "MIL-F-8785C", {"altitude h (ft)", "got 5"}, [] { (void)rd::dryden_low_altitude(5.0, 10.0); }},
      {"walters::ride::dryden_low_altitude", "MIL-F-8785C", {"W_20", "got nan"}, [=] { (void)rd::dryden_low_altitude(100.0, nan); }},
      {"walters::ride::dryden_longitudinal_psd", "MIL-F-8785C", {"frequency omega", "got -1"}, [] { (void)rd::dryden_longitudinal_psd(1, 100, 100, -1); }},
      {"walters::ride::dryden_transverse_psd", "MIL-F-8785C", {"scale length L", "got 0"}, [] { (void)rd::dryden_transverse_psd(1, 0, 100, 1); }},
      {"walters::ride::dryden_longitudinal_filter", "MIL-F-8785C", {"speed V", "got inf"}, [=] { (void)rd::dryden_longitudinal_filter(1, 100, inf); }},
      {"walters::ride::dryden_transverse_filter", "MIL-F-8785C", {"intensity sigma", "got -1"}, [] { (void)rd::dryden_transverse_filter(-1, 100, 100); }},
      {"walters::ride::roughness_psd", "ISO 8608", {"roughness.cut_on_wavenumber n_b", "got 0"}, [] { (void)rd::roughness_psd({1e-6, 0.1, 0.0}, 1.0); }},
      {"walters::ride::roughness_variance", "ISO 8608", {"roughness.reference_psd G_d(n0)", "got nan"}, [=] { (void)rd::roughness_variance({nan, 0.1, 0.01}); }},
      {"walters::ride::roughness_filter", "ISO 8608", {"speed V", "got -1"}, [=] { (void)rd::roughness_filter(rough, -1.0); }},
      {"walters::ride::span_deflection", "Section 4.1", {"position xi", "got nan"}, [=] { (void)rd::span_deflection(rd::SpanShape::uniform_load_beam, nan); }},
      {"walters::ride::span_deflection_harmonics", "Section 4.1", {"number of harmonics K", "got 0"}, [] { (void)rd::span_deflection_harmonics(rd::SpanShape::one_minus_cosine, 0); }},
      {"walters::ride::one_minus_cosine_gust", "FAR 25.341", {"gradient distance H", "got 0"}, [] { (void)rd::one_minus_cosine_gust(1.0, 0.0, 1.0); }},
      {"walters::ride::covariance_response", "covariance analysis", {"intensity W must be 1x1", "got 2x2"}, [=] { (void)rd::covariance_response(lag, MatrixXd::Identity(2, 2)); }},
      {"walters::ride::covariance_response", "covariance analysis", {"sys.A must be Hurwitz", "got largest real part 2"}, [=] { auto s = lag; s.A(0, 0) = 2.0; (void)rd::covariance_response(s, MatrixXd::Identity(1, 1)); }},
      {"walters::ride::covariance_response", "covariance analysis", {"sys.B(0) must be finite", "got nan"}, [=] { auto s = lag; s.B(0, 0) = nan; (void)rd::covariance_response(s, MatrixXd::Identity(1, 1)); }},
      {"walters::ride::acceleration_output", "covariance analysis", {"positions H must not be driven directly"}, [=] { (void)rd::acceleration_output(osc, (MatrixXd(1, 2) << 0, 1).finished()); }},
      {"walters::ride::cascade", "covariance analysis", {"second must have as many inputs as first has outputs (2)", "got 1"}, [=] { (void)rd::cascade(osc, lag); }},
      {"walters::ride::periodic_rms", "covariance analysis", {"fundamental Omega", "got 0"}, [=] { (void)rd::periodic_rms(lag, {0.0, 1.0}, 1.0, 0.0); }},
      {"walters::ride::iso2631_comfort_band", "ISO 2631-1 Annex C", {"weighted rms a_w", "got -1"}, [] { (void)rd::iso2631_comfort_band(-1.0); }},
      {"walters::ride::iso2631_total_value", "ISO 2631-1", {"a_wy", "got inf"}, [=] { (void)rd::iso2631_total_value(0.1, inf, 0.1); }},
  };
  const auto fuzz_sys = [=](Fuzz& f) { return control::StateSpace{f.m(osc.A), f.m(osc.B), f.m(osc.C), f.m(osc.D)}; };
  const auto put = [](Result& r, const control::StateSpace& s) { r(s.A), r(s.B), r(s.C), r(s.D); };
  t.fuzz = {
      {"walters::ride::dryden_low_altitude", [](Fuzz& f, Result& r) { const auto d = rd::dryden_low_altitude(f.d(100.0), f.d(25.0)); r(d.sigma_u), r(d.sigma_w), r(d.L_u), r(d.L_w); }},
      {"walters::ride::dryden_longitudinal_psd", [](Fuzz& f, Result& r) { r(rd::dryden_longitudinal_psd(f.d(1.0), f.d(100.0), f.d(100.0), f.d(1.0))); }},
      {"walters::ride::dryden_transverse_psd", [](Fuzz& f, Result& r) { r(rd::dryden_transverse_psd(f.d(1.0), f.d(100.0), f.d(100.0), f.d(1.0))); }},
      {"walters::ride::dryden_longitudinal_filter", [=](Fuzz& f, Result& r) { put(r, rd::dryden_longitudinal_filter(f.d(1.0), f.d(100.0), f.d(100.0))); }},
      {"walters::ride::dryden_transverse_filter", [=](Fuzz& f, Result& r) { put(r, rd::dryden_transverse_filter(f.d(1.0), f.d(100.0), f.d(100.0))); }},
      {"walters::ride::roughness_psd", [](Fuzz& f, Result& r) { r(rd::roughness_psd({f.d(16e-6), f.d(0.1), f.d(0.01)}, f.d(0.5))); }},
      {"walters::ride::roughness_variance", [](Fuzz& f, Result& r) { r(rd::roughness_variance({f.d(16e-6), f.d(0.1), f.d(0.01)})); }},
      {"walters::ride::roughness_filter", [=](Fuzz& f, Result& r) { put(r, rd::roughness_filter({f.d(16e-6), f.d(0.1), f.d(0.01)}, f.d(150.0))); }},
      {"walters::ride::span_deflection", [](Fuzz& f, Result& r) { r(rd::span_deflection(f.choose(2) == 0 ? rd::SpanShape::uniform_load_beam : rd::SpanShape::one_minus_cosine, f.d(0.3))); }},
      {"walters::ride::span_deflection_harmonics", [](Fuzz& f, Result& r) { r(rd::span_deflection_harmonics(f.choose(2) == 0 ? rd::SpanShape::uniform_load_beam : rd::SpanShape::one_minus_cosine, f.i(8))); }},
      {"walters::ride::one_minus_cosine_gust", [](Fuzz& f, Result& r) { r(rd::one_minus_cosine_gust(f.d(10.0), f.d(100.0), f.d(50.0))); }},
      {"walters::ride::covariance_response", [=](Fuzz& f, Result& r) { const auto c = rd::covariance_response(fuzz_sys(f), f.m(MatrixXd::Identity(1, 1))); r(c.state), r(c.output), r(c.rms); }},
      {"walters::ride::acceleration_output", [=](Fuzz& f, Result& r) { put(r, rd::acceleration_output(fuzz_sys(f), f.m((MatrixXd(1, 2) << 1, 0).finished()))); }},
      {"walters::ride::cascade", [=](Fuzz& f, Result& r) { put(r, rd::cascade(control::StateSpace{f.m(lag.A), f.m(lag.B), f.m(lag.C), f.m(lag.D)}, control::StateSpace{f.m(lag.A), f.m(lag.B), f.m(lag.C), f.m(lag.D)})); }},
      {"walters::ride::periodic_rms", [=](Fuzz& f, Result& r) { r(rd::periodic_rms(control::StateSpace{f.m(lag.A), f.m(lag.B), f.m(lag.C), f.m(lag.D)}, {f.d(0.5), f.d(-0.5), f.d(0.1)}, f.d(1.0), f.d(3.0))); }},
      {"walters::ride::iso2631_comfort_band", [](Fuzz& f, Result&) { (void)rd::iso2631_comfort_band(f.d(0.4)); }},
      {"walters::ride::iso2631_total_value", [](Fuzz& f, Result& r) { r(rd::iso2631_total_value(f.d(0.1), f.d(0.2), f.d(0.3))); }},
  };
  return t;
}

} // namespace walters::args
