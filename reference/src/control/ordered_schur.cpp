#include "walters/control/ordered_schur.hpp"

#include "care_internal.hpp"
#include "validate.hpp"
#include "walters/linalg/lapack.hpp"
#include "../linalg/lapack_internal.hpp"

#include <cmath>
#include <limits>
#include <utility>

namespace walters::control {

namespace {

constexpr const char* ordered_schur_ref = "Section 3.3.3 ordered Schur form";

OrderedSchur finish(linalg::RealSchur&& schur, bool at_axis) {
  if (at_axis) schur.selected = (schur.values.real().array() < 0.0).count();
  OrderedSchur out;
  out.U = std::move(schur.U);
  out.T = std::move(schur.T);
  out.stable = schur.selected;
  out.values = std::move(schur.values);
  out.min_abs_real = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < out.values.size(); ++i)
    out.min_abs_real = std::min(out.min_abs_real, std::abs(out.values(i).real()));
  if (at_axis) out.min_abs_real = 0.0;
  detail::require_finite_result(ordered_schur_ref, "Schur factor U", out.U);
  detail::require_finite_result(ordered_schur_ref, "Schur form T", out.T);
  return out;
}

} // namespace

OrderedSchur stable_ordered_schur(const Eigen::MatrixXd& m) {
  detail::require_nonempty_square(ordered_schur_ref, "M", m);
  detail::require_finite(ordered_schur_ref, "M", m);
  linalg::RealSchur schur;
  bool at_axis = false;
  try {
    schur = linalg::ordered_real_schur(m, linalg::SchurSelect::open_left);
  } catch (const linalg::lapack_error& e) {
    // info = n + 2: after reordering, rounding moved an eigenvalue across the imaginary axis,
    // i.e. an eigenvalue lies on the axis at working precision. Report that as distance 0
    // (callers refuse it as an imaginary-axis case) with the unordered Schur form.
    if (e.info() != m.rows() + 2) throw convergence_error(ordered_schur_ref, "real Schur form not computed", e.what());
    try {
      schur = linalg::ordered_real_schur(m);
    } catch (const linalg::lapack_error& e2) {
      throw convergence_error(ordered_schur_ref, "real Schur form not computed", e2.what());
    }
    at_axis = true;
  }
  return finish(std::move(schur), at_axis);
}

namespace detail {

OrderedSchur stable_ordered_schur_in_place(Eigen::MatrixXd&& m) {
  require_nonempty_square(ordered_schur_ref, "M", m);
  require_finite(ordered_schur_ref, "M", m);
  linalg::RealSchur schur;
  bool perturbed = false;
  try {
    schur = linalg::detail::ordered_real_schur_in_place(std::move(m), linalg::SchurSelect::open_left,
                                                        perturbed);
  } catch (const linalg::lapack_error& e) {
    throw convergence_error(ordered_schur_ref, "real Schur form not computed", e.what());
  }
  // info = n + 2 (see stable_ordered_schur()): distance 0, with the Schur form LAPACK returned.
  return finish(std::move(schur), perturbed);
}

} // namespace detail

} // namespace walters::control
