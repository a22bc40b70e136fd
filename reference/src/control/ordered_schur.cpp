#include "walters/control/ordered_schur.hpp"

#include "validate.hpp"
#include "walters/linalg/lapack.hpp"

#include <cmath>
#include <limits>

namespace walters::control {

OrderedSchur stable_ordered_schur(const Eigen::MatrixXd& m) {
  constexpr const char* ref = "Section 3.3.3 ordered Schur form";
  detail::require_nonempty_square(ref, "M", m);
  detail::require_finite(ref, "M", m);
  linalg::RealSchur schur;
  try {
    schur = linalg::ordered_real_schur(m, linalg::SchurSelect::open_left);
  } catch (const linalg::lapack_error& e) {
    throw convergence_error(ref, "real Schur form not computed", e.what());
  }
  OrderedSchur out;
  out.U = std::move(schur.U);
  out.T = std::move(schur.T);
  out.stable = schur.selected;
  out.min_abs_real = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < schur.values.size(); ++i)
    out.min_abs_real = std::min(out.min_abs_real, std::abs(schur.values(i).real()));
  return out;
}

} // namespace walters::control
