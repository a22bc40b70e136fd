#pragma once
// LAPACK kernels for the library's own hot paths (not installed; see walters/linalg/lapack.hpp).

#include "walters/linalg/lapack.hpp"

namespace walters::linalg::detail {

/// ordered_real_schur() computed in the storage of `m` (moved from: no copy of the matrix), for
/// callers that can handle LAPACK's info = n + 2 themselves: instead of the exception,
/// `perturbed` is then set and U, T hold the real Schur form LAPACK returned (reordered as far
/// as it went; its leading block need not be exactly the selected eigenvalues). Otherwise the
/// same results and exceptions as ordered_real_schur(). For 75 <= n <= 150 with a selection it
/// first tries dgees's steps with the double-shift QR (dlahqr) in place of dhseqr's multishift
/// QR, which is faster at these orders; dgees runs when that does not succeed.
[[nodiscard]] RealSchur ordered_real_schur_in_place(Eigen::MatrixXd&& m, SchurSelect select,
                                                    bool& perturbed);

} // namespace walters::linalg::detail
