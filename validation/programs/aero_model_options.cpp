// The aero.model option of the vehicle studies (aero_model.hpp), checked: the empirical model
// builds exactly the state spaces the other programs build today; the lifting-surface models
// change only the aerodynamic terms, in the proportion aero_models reports; bad options throw.
// Ledger: validation/ledger/aero_model_options.tsv.

#include "aero_model.hpp"
#include "audit.hpp"
#include "maglev_inputs.hpp"
#include "towed_inputs.hpp"

#include "walters/annular/vortex_ring_lattice.hpp"
#include "walters/maglev/maglev_state_space.hpp"
#include "walters/towed/towed_state_space.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

namespace {
namespace mg = walters::maglev;
namespace tw = walters::towed;
using aero_model::Model;
using aero_model::Options;

std::string fmt(double v, int digits = 4) { return walters::audit::format_number(v, digits); }

tw::StateSpace towed(const towed_inputs::Inputs& in, const tw::TowedAerodynamics& aero) {
  return tw::towed_state_space(in.body, tw::SteadyFlight{in.flight.u0, in.flight.L_v, aero.D_v}, aero.d, in.k_nominal);
}

Eigen::MatrixXd stacked(const tw::StateSpace& s) {
  Eigen::MatrixXd m(6, 9);
  m << s.A, s.B, s.L;
  return m;
}

Eigen::MatrixXd stacked(const mg::LongitudinalModel& l) {
  Eigen::MatrixXd m(l.A.rows(), l.A.cols() + l.B.cols() + l.G.cols());
  m << l.A, l.B, l.G;
  return m;
}

// Whether `f` throws std::invalid_argument whose message contains `words`.
bool rejects(const std::function<void()>& f, const std::string& words) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return std::string(e.what()).find(words) != std::string::npos;
  }
  return false;
}

} // namespace

int main(int argc, char** argv) {
  walters::audit::Session audit("aero_model_options", argc, argv);
  const auto in = towed_inputs::read();
  const auto setup = maglev_inputs::load();
  const std::string basis = "the option is the project's (Section 6.2 asks for a lifting-surface analysis); the check guards it";

  // Empirical: bit-for-bit the state spaces of towed_control.cpp and maglev_modal_control.cpp.
  {
    const Eigen::MatrixXd today = stacked(towed(in, tw::stability_derivatives(in.geometry, in.flight, towed_inputs::dCm_dxi())));
    const Eigen::MatrixXd opt = stacked(towed(in, aero_model::towed_derivatives(in, Options{})));
    const double d = (opt - today).cwiseAbs().maxCoeff();
    audit.finding("AO/empirical/towed-exact", d == 0.0, d, "aero_model::towed_derivatives",
                  "largest |difference| of the towed A, B, L (k = " + fmt(in.k_nominal) +
                      " N m) built with aero.model = empirical from those of stability_derivatives(geometry, flight, dCm/dxi)",
                  basis);
  }
  double maglev_rel = 0.0;
  {
    for (bool surface : {false, true}) {
      const Eigen::MatrixXd today = stacked(mg::linearise_longitudinal(setup.p, mg::MaglevModel::flexible, surface));
      const Eigen::MatrixXd opt =
          stacked(mg::linearise_longitudinal(aero_model::maglev_parameters(setup.p, Options{}), mg::MaglevModel::flexible, surface));
      maglev_rel = std::max(maglev_rel, (opt - today).cwiseAbs().maxCoeff());
    }
    audit.finding("AO/empirical/maglev-exact", maglev_rel == 0.0, maglev_rel, "aero_model::maglev_parameters",
                  "largest |difference| of the 7-DOF A, B, G (with and without alpha_B) built with aero.model = empirical "
                  "from those of the case's parameters (C_La = " + fmt(setup.p.lift_slope) + ")",
                  basis);
  }

  // Lifting-surface models, Magneplane: the linearisation is nearly affine in C_La, so the change from
  // the empirical model is (s - 1) times the change that doubling C_La makes, with s the scale
  // aero_models reports (A/maglev/lift-slope-scale).
  {
    const auto lin = [&](const mg::MaglevParameters& p) { return stacked(mg::linearise_longitudinal(p, mg::MaglevModel::flexible, true)); };
    const Eigen::MatrixXd base = lin(setup.p);
    mg::MaglevParameters doubled = setup.p;
    doubled.lift_slope *= 2.0;
    const Eigen::MatrixXd aero_part = lin(doubled) - base;
    double worst = 0.0;
    std::string note;
    for (Model m : {Model::lifting_line, Model::vortex_lattice}) {
      const double s = aero_model::maglev_lift_slope_scale(m);
      const Eigen::MatrixXd change = lin(aero_model::maglev_parameters(setup.p, {m})) - base;
      const double err = (change - (s - 1.0) * aero_part).cwiseAbs().maxCoeff() / aero_part.cwiseAbs().maxCoeff();
      worst = std::max(worst, err);
      note += aero_model::name(m) + ": C_La x " + fmt(s) + ", largest change of an entry " + fmt(change.cwiseAbs().maxCoeff(), 3) +
              ", departure from (s - 1) x the C_La part " + fmt(err, 2) + "; ";
    }
    audit.finding("AO/maglev/aero-terms-scaled", worst < 1e-4, worst, "aero_model::maglev_parameters",
                  "the 7-DOF A, B, G under lifting line and vortex lattice differ from the empirical ones by (s - 1) times the "
                  "aerodynamic part (A(2 C_La) - A(C_La)), relative to its largest entry, within 1e-4 (the model is affine in "
                  "C_La up to the trim's own change with C_La and the central differences of linearise_longitudinal): " + note,
                  basis);
  }

  // Lifting-surface models, towed body: lifting line is the thesis's ring model; the lattice's
  // slopes are those of the ring lattice aero_models uses (A/towed/ring-slopes), and the
  // derivatives with Eq. (3.59) slopes passed explicitly equal the thesis's own.
  {
    const auto ll = aero_model::towed_derivatives(in, {Model::lifting_line});
    const auto vl = aero_model::towed_derivatives(in, {Model::vortex_lattice});
    const auto sl = aero_model::ring_slopes(in, {Model::lifting_line});
    const auto explicit_ll = tw::stability_derivatives(in.geometry, in.flight, sl.aft, sl.fore, towed_inputs::dCm_dxi(),
                                                       tw::polar_induced_drag_factor(2.0 * in.geometry.R / in.geometry.c));
    const double same = (stacked(towed(in, explicit_ll)) - stacked(towed(in, ll))).cwiseAbs().maxCoeff() /
                        stacked(towed(in, ll)).cwiseAbs().maxCoeff();
    const double ratio = vl.slope_aft / ll.slope_aft;
    const double ss_change = (stacked(towed(in, vl)) - stacked(towed(in, ll))).cwiseAbs().maxCoeff() / stacked(towed(in, ll)).cwiseAbs().maxCoeff();
    audit.finding("AO/towed/lattice-slopes", same < 1e-12 && std::abs(ratio - 1.0) > 0.05 && ss_change > 0.0, ratio,
                  "aero_model::towed_derivatives",
                  "value: aft ring slope, vortex lattice / Eq. (3.59) (aero_models' A/towed/ring-slopes): " + fmt(ratio) +
                      "; fore " + fmt(vl.slope_fore / ll.slope_fore) + "; largest change of a towed A, B, L entry " +
                      fmt(ss_change, 3) + " of the largest; the derivatives with the Eq. (3.59) slopes passed in differ from the "
                      "thesis's by " + fmt(same, 2) + " (rounding)",
                  basis);
  }

  // The lattice's lift arms: each ring's lift at the lattice's centre of pressure, recomputed here
  // from an independent lattice solve: M_delta = q S l' a_A gives the aft arm, M_w and M_q the
  // fore arm (two equations, l_F' solved from M_q), and M_eta keeps the printed arm.
  {
    const auto vl = aero_model::towed_model(in, {Model::vortex_lattice});
    const auto ll = aero_model::towed_model(in, {Model::lifting_line});
    namespace an = walters::annular;
    const auto aft = an::solve_vortex_ring_lattice(2.0 * in.geometry.R / in.geometry.c, 12, 96);
    const auto fore = an::solve_vortex_ring_lattice(2.0 * in.geometry.R_F / in.geometry.c_F, 12, 96);
    const double arm_aft = in.geometry.l + (aft.chordwise_centre - 0.25) * in.geometry.c;
    const double arm_fore = in.geometry.l_F - (fore.chordwise_centre - 0.25) * in.geometry.c_F;
    const auto& a = vl.aero;
    const double q = 0.5 * in.flight.rho * in.flight.u0 * in.flight.u0, h = 0.5 * in.flight.rho * in.flight.u0;
    const double from_m_delta = a.d.M_delta / (q * a.S * a.slope_aft);
    // M_q = -h S l'^2 [a_A + (l_F'/l')^2 (S_F/S) a_F]  ->  l_F'
    const double from_m_q = std::sqrt((-a.d.M_q / (h * a.S) - from_m_delta * from_m_delta * a.slope_aft) / (a.S_F / a.S * a.slope_fore));
    const double worst = std::max({std::abs(from_m_delta / arm_aft - 1.0), std::abs(from_m_q / arm_fore - 1.0),
                                   std::abs(a.d.M_eta / ll.aero.d.M_eta - 1.0), std::abs(a.d.M_xi / ll.aero.d.M_xi - 1.0)});
    audit.finding("AO/towed/lift-arms-at-centre-of-pressure", worst < 1e-10 && std::abs(arm_aft / in.geometry.l - 1.0) > 1e-4, worst,
                  "walters::cli::towed_model",
                  "with the lattice, M_delta gives the aft lift arm " + fmt(from_m_delta) + " m and M_q the fore arm " + fmt(from_m_q) +
                      " m; an independent ring-lattice solve (12 x 96) puts the centres of pressure at x_cp/c = " + fmt(aft.chordwise_centre) +
                      " and " + fmt(fore.chordwise_centre) + ", i.e. arms l + (x_cp/c - 1/4) c = " + fmt(arm_aft) + " and l_F - (x_cp/c - 1/4) c_F = " +
                      fmt(arm_fore) + " m; M_eta and M_xi keep the printed arms. Largest relative difference " + fmt(worst, 2),
                  basis);
  }

  // Bad options throw, naming the option.
  {
    const bool ok = rejects([] { (void)aero_model::parse("vortex_lattice"); }, "aero.model") &&
                    rejects([] { (void)aero_model::parse(""); }, "aero.model") &&
                    rejects([] { aero_model::validate({Model::vortex_lattice, 0, 96}); }, "aero.ring_lattice.chordwise") &&
                    rejects([] { aero_model::validate({Model::vortex_lattice, 12, 98}); }, "aero.ring_lattice.round") &&
                    rejects([] { aero_model::validate({static_cast<Model>(7), 12, 96}); }, "aero.model") &&
                    aero_model::parse("lifting-line") == Model::lifting_line && aero_model::parse("vortex-lattice") == Model::vortex_lattice &&
                    aero_model::parse("empirical") == Model::empirical;
    audit.finding("AO/options/validated", ok, ok ? 1.0 : 0.0, "aero_model::parse",
                  "the three names parse; 'vortex_lattice', '', 0 chordwise panels, 98 facets and an enum value out of range "
                  "throw std::invalid_argument naming aero.model, aero.ring_lattice.chordwise or aero.ring_lattice.round",
                  basis);
  }
  return audit.finish();
}
