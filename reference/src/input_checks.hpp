#pragma once
// Internal argument checks shared by the topics (not installed): struct fields, vectors and
// matrices (shape and finiteness) and results. Every failure throws walters::domain_error
// with the message `<equation>: <name> must be <rule>, got <value>`, the name being the one
// the caller uses (`state x.theta`, `A(2,3)`, `wing.radius`).

#include "walters/error.hpp"

#include <Eigen/Core>

#include <cmath>
#include <initializer_list>
#include <string>
#include <string_view>

namespace walters::detail {

/// A named field of a struct passed by the caller.
struct Field {
  const char* name;
  double value;
};

/// Every field must be finite; reported as `<object>.<field>`.
inline void finite_fields(std::string_view eq, std::string_view object,
                          std::initializer_list<Field> fields) {
  for (const Field& f : fields)
    if (!std::isfinite(f.value)) check::finite(eq, std::string(object) + "." + f.name, f.value);
}

/// Every entry of a vector or matrix must be finite; reported as `name(i)` or `name(i,j)`.
template <class Derived>
void finite_entries(std::string_view eq, std::string_view name, const Eigen::DenseBase<Derived>& m) {
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      if (!std::isfinite(m(i, j))) {
        const std::string at = m.cols() == 1 ? std::to_string(i)
                                             : std::to_string(i) + "," + std::to_string(j);
        throw domain_error(eq, std::string(name) + "(" + at + ") must be finite, got " +
                                   format_value(m(i, j)));
      }
}

/// Shape text `rowsxcols`.
template <class Derived> std::string shape_of(const Eigen::EigenBase<Derived>& m) {
  return std::to_string(m.rows()) + "x" + std::to_string(m.cols());
}

/// A matrix must be rows x cols.
template <class Derived>
void require_shape(std::string_view eq, std::string_view name, const Eigen::EigenBase<Derived>& m,
                   Eigen::Index rows, Eigen::Index cols) {
  if (m.rows() != rows || m.cols() != cols)
    throw domain_error(eq, std::string(name) + " must be " + std::to_string(rows) + "x" +
                               std::to_string(cols) + ", got " + shape_of(m));
}

/// A vector must have `size` entries.
template <class Derived>
void require_size(std::string_view eq, std::string_view name, const Eigen::EigenBase<Derived>& v,
                  Eigen::Index size) {
  if (v.size() != size)
    throw domain_error(eq, std::string(name) + " must have " + std::to_string(size) +
                               " entries, got " + std::to_string(v.size()));
}

/// A computed value must be finite: finite inputs whose result overflows are out of domain.
inline double finite_result(std::string_view eq, std::string_view what, double value) {
  if (!std::isfinite(value))
    throw domain_error(eq, std::string(what) + " must be finite (the inputs overflow it), got " +
                               format_value(value));
  return value;
}

/// Every entry of a computed vector or matrix must be finite.
template <class Derived>
void finite_result_entries(std::string_view eq, std::string_view what,
                           const Eigen::DenseBase<Derived>& m) {
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i) finite_result(eq, what, m(i, j));
}

} // namespace walters::detail
