#include "walters/linalg/lapack.hpp"
#include "lapack_internal.hpp"

#include "walters/error.hpp"

#include <complex>
#define lapack_complex_float std::complex<float>
#define lapack_complex_double std::complex<double>
#include <lapacke.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace walters::linalg {

lapack_error::lapack_error(std::string_view routine, int info, std::string_view meaning)
    : std::runtime_error("LAPACK " + std::string(routine) + ": info = " + std::to_string(info) +
                         " (" + std::string(meaning) + ")"),
      routine_(routine), info_(info) {}

namespace {

// A column-major copy of `a` followed by one spare column of zeros (at least 8 elements). The
// Haswell zgemv_n kernel of OpenBLAS 0.3.21 (Debian 12) reads past the last column of the matrix
// it is given (OpenBLAS issue #4013); zgebrd, inside zgesdd, calls it on trailing blocks of the
// matrix, so without the spare column the read can cross into an unmapped page (seen as a SEGV
// under AddressSanitizer in the H-infinity tests). The spare column is never referenced by LAPACK.
std::vector<std::complex<double>> padded_copy(const Eigen::MatrixXcd& a) {
  const std::size_t m = static_cast<std::size_t>(a.rows()), n = static_cast<std::size_t>(a.cols());
  std::vector<std::complex<double>> w(m * n + std::max<std::size_t>(m, 8));
  Eigen::Map<Eigen::MatrixXcd>(w.data(), a.rows(), a.cols()) = a;
  return w;
}

std::string where(Eigen::Index i, Eigen::Index j) {
  return "(" + std::to_string(i) + ", " + std::to_string(j) + ")";
}

template <class Matrix>
void require_finite(std::string_view fn, std::string_view name, const Matrix& a) {
  for (Eigen::Index j = 0; j < a.cols(); ++j)
    for (Eigen::Index i = 0; i < a.rows(); ++i)
      if (!std::isfinite(std::abs(a(i, j))))
        throw domain_error(fn, std::string(name) + " must be finite, got " +
                                   format_value(std::abs(a(i, j))) + " at " + where(i, j));
}

template <class Matrix>
void require_square(std::string_view fn, std::string_view name, const Matrix& a) {
  if (a.rows() == 0 || a.rows() != a.cols())
    throw domain_error(fn, std::string(name) + " must be square and non-empty, got " +
                               std::to_string(a.rows()) + "x" + std::to_string(a.cols()));
  require_finite(fn, name, a);
}

lapack_int as_int(Eigen::Index n) { return static_cast<lapack_int>(n); }

void check_info(const char* routine, lapack_int info, const char* positive_meaning) {
  if (info < 0) throw lapack_error(routine, static_cast<int>(info), "illegal argument (a library bug)");
  if (info > 0) throw lapack_error(routine, static_cast<int>(info), positive_meaning);
}

lapack_logical select_open_left(const double* re, const double* /*im*/) { return *re < 0.0; }
lapack_logical select_inside_unit(const double* re, const double* im) {
  return std::hypot(*re, *im) < 1.0;
}

} // namespace

Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& a) {
  require_square("linalg::eigenvalues", "A", a);
  Eigen::MatrixXd w = a;
  const lapack_int n = as_int(a.rows());
  Eigen::VectorXd wr(n), wi(n);
  const lapack_int info = LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'N', n, w.data(), n, wr.data(),
                                        wi.data(), nullptr, 1, nullptr, 1);
  check_info("dgeev", info, "QR iteration failed to converge");
  Eigen::VectorXcd out(n);
  for (lapack_int i = 0; i < n; ++i) out(i) = {wr(i), wi(i)};
  return out;
}

GeneralizedEigenvalues generalized_eigenvalues(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  constexpr const char* fn = "linalg::generalized_eigenvalues";
  require_square(fn, "A", a);
  require_square(fn, "B", b);
  if (b.rows() != a.rows())
    throw domain_error(fn, "B must have the order of A (" + std::to_string(a.rows()) + "), got " +
                               std::to_string(b.rows()) + "x" + std::to_string(b.cols()));
  Eigen::MatrixXd wa = a, wb = b;
  const lapack_int n = as_int(a.rows());
  Eigen::VectorXd ar(n), ai(n), be(n);
  const lapack_int info = LAPACKE_dggev(LAPACK_COL_MAJOR, 'N', 'N', n, wa.data(), n, wb.data(), n,
                                        ar.data(), ai.data(), be.data(), nullptr, 1, nullptr, 1);
  check_info("dggev", info, "QZ iteration failed to converge");
  GeneralizedEigenvalues out{Eigen::VectorXcd(n), be};
  for (lapack_int i = 0; i < n; ++i) out.alpha(i) = {ar(i), ai(i)};
  return out;
}

Balanced balance(const Eigen::MatrixXd& a) {
  require_square("linalg::balance", "A", a);
  Balanced out{a, Eigen::VectorXd(a.rows())};
  const lapack_int n = as_int(a.rows());
  lapack_int ilo = 0, ihi = 0;
  const lapack_int info = LAPACKE_dgebal(LAPACK_COL_MAJOR, 'S', n, out.A.data(), n, &ilo, &ihi, out.scale.data());
  check_info("dgebal", info, "unexpected positive info");
  return out;
}

Eigen::VectorXcd complex_eigenvalues(const Eigen::MatrixXcd& a) {
  require_square("linalg::complex_eigenvalues", "A", a);
  Eigen::MatrixXcd w = a;
  const lapack_int n = as_int(a.rows());
  Eigen::VectorXcd out(n);
  const lapack_int info = LAPACKE_zgeev(LAPACK_COL_MAJOR, 'N', 'N', n, w.data(), n, out.data(),
                                        nullptr, 1, nullptr, 1);
  check_info("zgeev", info, "QR iteration failed to converge");
  return out;
}

EigenDecomposition eigen_decomposition(const Eigen::MatrixXd& a) {
  require_square("linalg::eigen_decomposition", "A", a);
  Eigen::MatrixXd w = a;
  const lapack_int n = as_int(a.rows());
  Eigen::VectorXd wr(n), wi(n);
  Eigen::MatrixXd vr(n, n);
  const lapack_int info = LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'V', n, w.data(), n, wr.data(),
                                        wi.data(), nullptr, 1, vr.data(), n);
  check_info("dgeev", info, "QR iteration failed to converge");
  EigenDecomposition out{Eigen::VectorXcd(n), Eigen::MatrixXcd(n, n)};
  for (lapack_int j = 0; j < n;) {
    if (wi(j) == 0.0) {
      out.values(j) = wr(j);
      out.vectors.col(j) = vr.col(j).cast<std::complex<double>>();
      ++j;
    } else { // columns j, j+1 hold the real and imaginary parts of the pair's vector
      out.values(j) = {wr(j), wi(j)};
      out.values(j + 1) = {wr(j + 1), wi(j + 1)};
      for (lapack_int i = 0; i < n; ++i) {
        out.vectors(i, j) = {vr(i, j), vr(i, j + 1)};
        out.vectors(i, j + 1) = {vr(i, j), -vr(i, j + 1)};
      }
      j += 2;
    }
  }
  return out;
}

Eigen::VectorXd symmetric_eigenvalues(const Eigen::MatrixXd& a) {
  require_square("linalg::symmetric_eigenvalues", "A", a);
  Eigen::MatrixXd w = 0.5 * (a + a.transpose());
  const lapack_int n = as_int(a.rows());
  Eigen::VectorXd out(n);
  const lapack_int info = LAPACKE_dsyevd(LAPACK_COL_MAJOR, 'N', 'L', n, w.data(), n, out.data());
  check_info("dsyevd", info, "eigenvalue iteration failed to converge");
  return out;
}

Eigen::VectorXd singular_values(const Eigen::MatrixXd& a) {
  require_finite("linalg::singular_values", "A", a);
  if (a.size() == 0) return Eigen::VectorXd(0);
  Eigen::MatrixXd w = a;
  const lapack_int m = as_int(a.rows()), n = as_int(a.cols());
  Eigen::VectorXd s(std::min(m, n));
  const lapack_int info =
      LAPACKE_dgesdd(LAPACK_COL_MAJOR, 'N', m, n, w.data(), m, s.data(), nullptr, 1, nullptr, 1);
  check_info("dgesdd", info, "bidiagonal SVD failed to converge");
  return s;
}

Eigen::VectorXd complex_singular_values(const Eigen::MatrixXcd& a) {
  require_finite("linalg::complex_singular_values", "A", a);
  if (a.size() == 0) return Eigen::VectorXd(0);
  const lapack_int m = as_int(a.rows()), n = as_int(a.cols());
  std::vector<std::complex<double>> w = padded_copy(a);
  Eigen::VectorXd s(std::min(m, n));
  const lapack_int info =
      LAPACKE_zgesdd(LAPACK_COL_MAJOR, 'N', m, n, w.data(), m, s.data(), nullptr, 1, nullptr, 1);
  check_info("zgesdd", info, "bidiagonal SVD failed to converge");
  return s;
}

ThinSvd thin_svd(const Eigen::MatrixXd& a) {
  require_finite("linalg::thin_svd", "A", a);
  if (a.size() == 0)
    throw domain_error("linalg::thin_svd", "A must be non-empty, got " + std::to_string(a.rows()) +
                                               "x" + std::to_string(a.cols()));
  Eigen::MatrixXd w = a;
  const lapack_int m = as_int(a.rows()), n = as_int(a.cols()), k = std::min(m, n);
  ThinSvd out{Eigen::MatrixXd(m, k), Eigen::VectorXd(k), Eigen::MatrixXd(n, k)};
  Eigen::MatrixXd vt(k, n);
  const lapack_int info = LAPACKE_dgesdd(LAPACK_COL_MAJOR, 'S', m, n, w.data(), m, out.s.data(),
                                         out.U.data(), m, vt.data(), k);
  check_info("dgesdd", info, "bidiagonal SVD failed to converge");
  out.V = vt.transpose();
  return out;
}

Hessenberg hessenberg(const Eigen::MatrixXd& a) {
  require_square("linalg::hessenberg", "A", a);
  const lapack_int n = as_int(a.rows());
  Hessenberg out{a, Eigen::MatrixXd()};
  Eigen::VectorXd tau(std::max<lapack_int>(n - 1, 1));
  check_info("dgehrd", LAPACKE_dgehrd(LAPACK_COL_MAJOR, n, 1, n, out.H.data(), n, tau.data()),
             "unexpected positive info");
  out.Q = out.H;
  check_info("dorghr", LAPACKE_dorghr(LAPACK_COL_MAJOR, n, 1, n, out.Q.data(), n, tau.data()),
             "unexpected positive info");
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j + 2; i < n; ++i) out.H(i, j) = 0.0;
  return out;
}

Eigen::Index rank(const Eigen::MatrixXd& a, double tol) {
  if (std::isnan(tol))
    throw domain_error("linalg::rank", "tol must be >= 0 (or negative for the default), got nan");
  const Eigen::VectorXd s = singular_values(a);
  if (s.size() == 0 || s(0) == 0.0) return 0;
  const double t = tol >= 0.0 ? tol
                              : static_cast<double>(std::max(a.rows(), a.cols())) *
                                    std::numeric_limits<double>::epsilon();
  return (s.array() > t * s(0)).count();
}

namespace {

// LAPACK's double-shift QR sweep on the Hessenberg rows/columns ilo..ihi (Fortran interface;
// LAPACKE has no wrapper for this auxiliary routine).
extern "C" void dlahqr_(const lapack_logical* wantt, const lapack_logical* wantz,
                        const lapack_int* n, const lapack_int* ilo, const lapack_int* ihi,
                        double* h, const lapack_int* ldh, double* wr, double* wi,
                        const lapack_int* iloz, const lapack_int* ihiz, double* z,
                        const lapack_int* ldz, lapack_int* info);

// The steps of dgees (permutation balancing, Hessenberg reduction, QR iteration, dtrsen, back
// permutation) with the double-shift QR dlahqr in place of dhseqr. dhseqr itself uses dlahqr
// below order 75 (its crossover NMIN) and the multishift QR with aggressive early deflation
// above; for the 2n x 2n Hamiltonians of solve_care() at n = 38..75 the double-shift sweep is
// the faster (about 10% of the Schur step at n = 50, tests/benchmarks/bench_care.cpp). Empty
// when dgees should run instead: a matrix its norm scaling would touch, dlahqr not converging,
// or a reordering dtrsen refuses (dgees then reports it). The selection check after the
// reordering follows dgees: a selected eigenvalue (or conjugate pair) behind an unselected one
// sets `perturbed` (dgees's info = n + 2).
std::optional<RealSchur> real_schur_double_shift(const Eigen::MatrixXd& m, SchurSelect select,
                                                 bool& perturbed) {
  const lapack_int n = as_int(m.rows());
  const double amax = m.cwiseAbs().maxCoeff();
  const double small = std::sqrt(std::numeric_limits<double>::min()) /
                       std::numeric_limits<double>::epsilon();
  if (!(amax >= small && amax <= 1.0 / small)) return std::nullopt;
  RealSchur out{Eigen::MatrixXd(), m, Eigen::VectorXcd(n), 0};
  Eigen::MatrixXd& t = out.T;
  Eigen::VectorXd scale(n), tau(std::max<lapack_int>(1, n - 1)), wr(n), wi(n);
  lapack_int ilo = 1, ihi = n;
  if (LAPACKE_dgebal(LAPACK_COL_MAJOR, 'P', n, t.data(), n, &ilo, &ihi, scale.data()) != 0 ||
      LAPACKE_dgehrd(LAPACK_COL_MAJOR, n, ilo, ihi, t.data(), n, tau.data()) != 0)
    return std::nullopt;
  out.U = t;
  if (LAPACKE_dorghr(LAPACK_COL_MAJOR, n, ilo, ihi, out.U.data(), n, tau.data()) != 0)
    return std::nullopt;
  const lapack_logical yes = 1;
  const lapack_int one = 1;
  lapack_int info = 0;
  dlahqr_(&yes, &yes, &n, &ilo, &ihi, t.data(), &n, wr.data(), wi.data(), &one, &n,
          out.U.data(), &n, &info);
  if (info != 0) return std::nullopt;
  for (lapack_int i = 0; i < n; ++i) // rows isolated by the permutation: already triangular
    if (i < ilo - 1 || i >= ihi) wr(i) = t(i, i), wi(i) = 0.0;
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j + 2; i < n; ++i) t(i, j) = 0.0;
  const LAPACK_D_SELECT2 fn = select == SchurSelect::open_left ? select_open_left : select_inside_unit;
  const auto selected = [&](Eigen::Index i) { return fn(&wr(i), &wi(i)) != 0; };
  perturbed = false;
  if (select != SchurSelect::none) {
    std::vector<lapack_logical> chosen(static_cast<std::size_t>(n));
    for (lapack_int i = 0; i < n; ++i) chosen[static_cast<std::size_t>(i)] = selected(i);
    lapack_int m_sel = 0;
    double s = 0.0, sep = 0.0;
    // The _work entry point with explicit buffers: dtrsen stores its workspace size in IWORK(1)
    // even for job = 'N', for which LAPACKE_dtrsen passes no IWORK.
    std::vector<double> work(static_cast<std::size_t>(n));
    lapack_int iwork = 0;
    if (LAPACKE_dtrsen_work(LAPACK_COL_MAJOR, 'N', 'V', chosen.data(), n, t.data(), n,
                            out.U.data(), n, wr.data(), wi.data(), &m_sel, &s, &sep, work.data(),
                            n, &iwork, 1) != 0)
      return std::nullopt;
    bool behind_unselected = false;
    for (lapack_int i = 0; i < n;) {
      const lapack_int width = (wi(i) != 0.0 && i + 1 < n) ? 2 : 1;
      const bool sel = selected(i) || (width == 2 && selected(i + 1));
      if (sel) {
        out.selected += width;
        if (behind_unselected) perturbed = true;
      } else {
        behind_unselected = true;
      }
      i += width;
    }
  }
  if (LAPACKE_dgebak(LAPACK_COL_MAJOR, 'P', 'R', n, ilo, ihi, scale.data(), n, out.U.data(), n) != 0)
    return std::nullopt;
  for (lapack_int i = 0; i < n; ++i) out.values(i) = {wr(i), wi(i)};
  return out;
}

// dgees on t (overwritten by T). With allow_perturbed, info = n + 2 sets `perturbed` instead of
// throwing.
RealSchur real_schur(Eigen::MatrixXd&& t, SchurSelect select, bool allow_perturbed,
                     bool& perturbed) {
  const lapack_int n = as_int(t.rows());
  if (allow_perturbed && select != SchurSelect::none && n >= 75 && n <= 150)
    if (std::optional<RealSchur> fast = real_schur_double_shift(t, select, perturbed))
      return std::move(*fast);
  RealSchur out{Eigen::MatrixXd(n, n), std::move(t), Eigen::VectorXcd(n), 0};
  Eigen::VectorXd wr(n), wi(n);
  lapack_int sdim = 0;
  LAPACK_D_SELECT2 fn = select == SchurSelect::open_left     ? select_open_left
                        : select == SchurSelect::inside_unit ? select_inside_unit
                                                             : nullptr;
  const lapack_int info =
      LAPACKE_dgees(LAPACK_COL_MAJOR, 'V', fn ? 'S' : 'N', fn, n, out.T.data(), n, &sdim,
                    wr.data(), wi.data(), out.U.data(), n);
  perturbed = false;
  if (info == n + 1)
    throw lapack_error("dgees", static_cast<int>(info),
                       "eigenvalues could not be reordered: a swap was too ill-conditioned");
  if (info == n + 2) {
    if (!allow_perturbed)
      throw lapack_error("dgees", static_cast<int>(info),
                         "after reordering, rounding changed which eigenvalues satisfy the selection");
    perturbed = true;
  } else {
    check_info("dgees", info, "QR iteration failed to converge");
  }
  for (lapack_int i = 0; i < n; ++i) out.values(i) = {wr(i), wi(i)};
  out.selected = sdim;
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j + 2; i < n; ++i) out.T(i, j) = 0.0;
  return out;
}

} // namespace

namespace {
void require_select(SchurSelect select) {
  if (select != SchurSelect::none && select != SchurSelect::open_left && select != SchurSelect::inside_unit)
    throw domain_error("linalg::ordered_real_schur",
                       "select must be SchurSelect::none, open_left or inside_unit, got SchurSelect(" +
                           std::to_string(static_cast<int>(select)) + ")");
}
} // namespace

RealSchur ordered_real_schur(const Eigen::MatrixXd& m, SchurSelect select) {
  require_square("linalg::ordered_real_schur", "M", m);
  require_select(select);
  bool perturbed = false;
  return real_schur(Eigen::MatrixXd(m), select, false, perturbed);
}

namespace detail {

RealSchur ordered_real_schur_in_place(Eigen::MatrixXd&& m, SchurSelect select, bool& perturbed) {
  require_square("linalg::ordered_real_schur", "M", m);
  require_select(select);
  return real_schur(std::move(m), select, true, perturbed);
}

} // namespace detail

namespace {
// Upper quasi-triangular in the sense of dtrsyl: zero below the first subdiagonal, and no two
// consecutive non-zero subdiagonal entries (1x1 and 2x2 diagonal blocks only).
void require_quasi_triangular(std::string_view fn, std::string_view name, const Eigen::MatrixXd& t) {
  const Eigen::Index n = t.rows();
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j + 2; i < n; ++i)
      if (t(i, j) != 0.0)
        throw domain_error(fn, std::string(name) + " must be upper quasi-triangular (zero below the first subdiagonal), got " +
                                   std::string(name) + "(" + std::to_string(i) + "," + std::to_string(j) +
                                   ") = " + format_value(t(i, j)));
  for (Eigen::Index i = 0; i + 2 < n; ++i)
    if (t(i + 1, i) != 0.0 && t(i + 2, i + 1) != 0.0)
      throw domain_error(fn, std::string(name) + " must be upper quasi-triangular (diagonal blocks 1x1 or 2x2), got "
                                                 "non-zero " + std::string(name) + "(" + std::to_string(i + 1) + "," +
                                 std::to_string(i) + ") and " + std::string(name) + "(" + std::to_string(i + 2) + "," +
                                 std::to_string(i + 1) + ")");
}
} // namespace

Eigen::MatrixXd solve_sylvester_quasi_triangular(const Eigen::MatrixXd& ta,
                                                 const Eigen::MatrixXd& tb,
                                                 const Eigen::MatrixXd& c, bool transpose_a,
                                                 bool transpose_b, int sign, double& scale) {
  constexpr std::string_view fn = "linalg::solve_sylvester_quasi_triangular";
  require_square(fn, "TA", ta);
  require_square(fn, "TB", tb);
  require_quasi_triangular(fn, "TA", ta);
  require_quasi_triangular(fn, "TB", tb);
  require_finite(fn, "C", c);
  if (c.rows() != ta.rows() || c.cols() != tb.rows())
    throw domain_error(fn, "C must be " + std::to_string(ta.rows()) + "x" +
                               std::to_string(tb.rows()) + ", got " + std::to_string(c.rows()) +
                               "x" + std::to_string(c.cols()));
  if (sign != 1 && sign != -1)
    throw domain_error(fn, "sign must be +1 or -1, got " + std::to_string(sign));
  Eigen::MatrixXd x = c;
  const lapack_int m = as_int(ta.rows()), n = as_int(tb.rows());
  const lapack_int info =
      LAPACKE_dtrsyl(LAPACK_COL_MAJOR, transpose_a ? 'T' : 'N', transpose_b ? 'T' : 'N', sign, m,
                     n, ta.data(), m, tb.data(), n, x.data(), m, &scale);
  check_info("dtrsyl", info, "TA and -sign TB have close eigenvalues; perturbed values were used");
  return x;
}

} // namespace walters::linalg
