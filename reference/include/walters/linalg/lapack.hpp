#pragma once
/// \file
/// \brief Dense eigenvalue, singular-value, Schur and Sylvester kernels from LAPACK.
///
/// The library's heavy linear algebra in one translation unit behind plain functions: every
/// caller gets LAPACK's blocked, well-tested routines (Debian's liblapacke on OpenBLAS), and
/// no other file instantiates Eigen's eigen-solvers or SVDs, which cost minutes of compile
/// time each. Matrices are Eigen's dynamic, column-major types.
///
/// | function | LAPACK routine |
/// |---|---|
/// | eigenvalues(), eigen_decomposition() | `dgeev` (balanced Hessenberg QR) |
/// | complex_eigenvalues() | `zgeev` |
/// | generalized_eigenvalues() | `dggev` (QZ) |
/// | balance() | `dgebal` (scaling only) |
/// | symmetric_eigenvalues() | `dsyevd` |
/// | singular_values(), complex_singular_values(), thin_svd() | `dgesdd` / `zgesdd` |
/// | hessenberg() | `dgehrd` + `dorghr` |
/// | ordered_real_schur() | `dgees` with an eigenvalue selection (`dtrsen` inside) |
/// | solve_sylvester_quasi_triangular() | `dtrsyl` |
///
/// Each function checks its arguments (non-empty, square where needed, finite) and throws
/// walters::domain_error naming the function, the argument and the value; a LAPACK failure
/// (`info != 0`) throws walters::linalg::lapack_error with the routine and `info`.
///
/// \see E. Anderson et al., *LAPACK Users' Guide*, 3rd ed., SIAM (1999).

#include <Eigen/Core>

#include <complex>
#include <stdexcept>
#include <string>
#include <string_view>

namespace walters::linalg {

/// A LAPACK routine reported failure (`info != 0`), e.g. the QR iteration did not converge.
class lapack_error : public std::runtime_error {
public:
  /// \param routine the LAPACK routine, e.g. "dgees".
  /// \param info its `info` output.
  /// \param meaning what that value of `info` means for the routine.
  lapack_error(std::string_view routine, int info, std::string_view meaning);
  /// The failing routine.
  [[nodiscard]] const std::string& routine() const noexcept { return routine_; }
  /// Its `info` output.
  [[nodiscard]] int info() const noexcept { return info_; }

private:
  std::string routine_;
  int info_;
};

/// Eigenvalues of a real square matrix, in LAPACK's order (conjugate pairs adjacent, positive
/// imaginary part first). \throws walters::domain_error, lapack_error.
[[nodiscard]] Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& a);

/// Eigenvalues of a real pencil \f$A - \lambda B\f$, as LAPACK's pairs
/// \f$\lambda_i = \alpha_i/\beta_i\f$ (\f$\beta_i = 0\f$: an infinite eigenvalue).
struct GeneralizedEigenvalues {
  Eigen::VectorXcd alpha; ///< \f$\alpha_i\f$ (conjugate pairs adjacent).
  Eigen::VectorXd beta;   ///< \f$\beta_i \ge 0\f$.
};

/// Generalized eigenvalues \f$\det(A - \lambda B) = 0\f$ of two real square matrices of one
/// order (`dggev`, QZ). A singular pencil (\f$\det(A - \lambda B) \equiv 0\f$) shows as
/// \f$\alpha_i = \beta_i = 0\f$ pairs. \throws walters::domain_error, lapack_error.
[[nodiscard]] GeneralizedEigenvalues generalized_eigenvalues(const Eigen::MatrixXd& a,
                                                             const Eigen::MatrixXd& b);

/// A diagonal similarity \f$\tilde A = D^{-1}AD\f$ that makes the norms of each row and column
/// comparable (\f$D\f$ powers of 2, exact in floating point).
struct Balanced {
  Eigen::MatrixXd A;     ///< \f$\tilde A = D^{-1}AD\f$.
  Eigen::VectorXd scale; ///< The diagonal of \f$D\f$.
};

/// Balancing by scaling only (`dgebal` with job S: no permutation), as `dgeev` does before its
/// QR iteration. \throws walters::domain_error, lapack_error.
[[nodiscard]] Balanced balance(const Eigen::MatrixXd& a);

/// Eigenvalues of a complex square matrix. \throws walters::domain_error, lapack_error.
[[nodiscard]] Eigen::VectorXcd complex_eigenvalues(const Eigen::MatrixXcd& a);

/// Eigenvalues and right eigenvectors \f$AV = V\Lambda\f$ of a real square matrix.
struct EigenDecomposition {
  Eigen::VectorXcd values;  ///< \f$\lambda_i\f$.
  Eigen::MatrixXcd vectors; ///< Column \f$i\f$: unit-2-norm right eigenvector of \f$\lambda_i\f$.
};

/// Eigenvalues and right eigenvectors (`dgeev`). \throws walters::domain_error, lapack_error.
[[nodiscard]] EigenDecomposition eigen_decomposition(const Eigen::MatrixXd& a);

/// Eigenvalues of the symmetric part \f$(A + A^T)/2\f$, ascending (`dsyevd`).
/// \throws walters::domain_error, lapack_error.
[[nodiscard]] Eigen::VectorXd symmetric_eigenvalues(const Eigen::MatrixXd& a);

/// Singular values, descending (`dgesdd`); any shape, empty allowed (returns an empty vector).
/// \throws walters::domain_error, lapack_error.
[[nodiscard]] Eigen::VectorXd singular_values(const Eigen::MatrixXd& a);

/// Singular values of a complex matrix, descending (`zgesdd`).
/// \throws walters::domain_error, lapack_error.
[[nodiscard]] Eigen::VectorXd complex_singular_values(const Eigen::MatrixXcd& a);

/// A thin singular value decomposition \f$A = U\,\mathrm{diag}(s)\,V^T\f$.
struct ThinSvd {
  Eigen::MatrixXd U; ///< \f$m\times k\f$, orthonormal columns, \f$k = \min(m, n)\f$.
  Eigen::VectorXd s; ///< Singular values, descending.
  Eigen::MatrixXd V; ///< \f$n\times k\f$, orthonormal columns.
};

/// Thin SVD (`dgesdd` with job option jobz = S); non-empty, finite A. \throws walters::domain_error,
/// lapack_error.
[[nodiscard]] ThinSvd thin_svd(const Eigen::MatrixXd& a);

/// An orthogonal reduction to upper Hessenberg form \f$A = Q H Q^T\f$.
struct Hessenberg {
  Eigen::MatrixXd H; ///< Upper Hessenberg \f$H\f$ (zeros below the first subdiagonal).
  Eigen::MatrixXd Q; ///< Orthogonal \f$Q\f$.
};

/// Hessenberg reduction (`dgehrd`, `dorghr`). \throws walters::domain_error, lapack_error.
[[nodiscard]] Hessenberg hessenberg(const Eigen::MatrixXd& a);

/// Numerical rank: the number of singular values \f$> \mathrm{tol}\cdot\sigma_1\f$ (tol ≥ 0;
/// the default is \f$\max(m,n)\,\varepsilon\f$, LAPACK's and MATLAB's convention).
/// \throws walters::domain_error, lapack_error.
[[nodiscard]] Eigen::Index rank(const Eigen::MatrixXd& a, double tol = -1.0);

/// A real Schur decomposition \f$M = U T U^T\f$ with a selected group of eigenvalues leading.
struct RealSchur {
  Eigen::MatrixXd U;       ///< Orthogonal \f$U\f$.
  Eigen::MatrixXd T;       ///< Quasi-upper-triangular \f$T\f$ (1×1 and 2×2 blocks).
  Eigen::VectorXcd values; ///< Eigenvalues in the order of \f$T\f$'s diagonal.
  Eigen::Index selected = 0; ///< Number of selected eigenvalues (the leading block of \f$T\f$).
};

/// Which eigenvalues ordered_real_schur() moves to the leading block.
enum class SchurSelect {
  none,          ///< No reordering (`dgees` with the option sort = N).
  open_left,     ///< \f$\operatorname{Re}\lambda < 0\f$ (the stable subspace of a CARE).
  inside_unit,   ///< \f$|\lambda| < 1\f$.
};

/// Real Schur form, optionally reordered (`dgees`; the reordering is LAPACK's `dtrsen`).
/// \throws walters::domain_error on bad input; lapack_error when the QR iteration fails or a
///         reordering swap was rejected as ill-conditioned (`info = n + 1`, `n + 2`).
[[nodiscard]] RealSchur ordered_real_schur(const Eigen::MatrixXd& m,
                                           SchurSelect select = SchurSelect::none);

/// Solves \f$\mathrm{op}(T_A) X + \mathrm{sign}\,X\,\mathrm{op}(T_B) = \mathrm{scale}\cdot C\f$
/// for quasi-triangular \f$T_A, T_B\f$ (`dtrsyl`); returns \f$X\f$ and sets `scale` ≤ 1
/// (LAPACK scales to avoid overflow; 1 in normal cases). `transpose_a`/`transpose_b` select
/// \f$\mathrm{op}(T) = T^T\f$. `sign` must be +1 or −1.
/// \throws walters::domain_error on bad input; lapack_error with info = 1 when \f$T_A\f$ and
///         \f$-\mathrm{sign}\,T_B\f$ have (nearly) common eigenvalues (LAPACK perturbed them).
[[nodiscard]] Eigen::MatrixXd solve_sylvester_quasi_triangular(const Eigen::MatrixXd& ta,
                                                               const Eigen::MatrixXd& tb,
                                                               const Eigen::MatrixXd& c,
                                                               bool transpose_a, bool transpose_b,
                                                               int sign, double& scale);

} // namespace walters::linalg
