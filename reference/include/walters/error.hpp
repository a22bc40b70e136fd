#pragma once
/// \file
/// \brief Exceptions and argument checks shared by every thesis function.
///
/// The argument-check guarantee of the whole library: every public function checks every
/// input before computing — scalars, the shape and every entry of vectors and matrices, struct
/// fields one by one, option structs, signs and enumerations, and the precondition of objects
/// that must come from a solver (a walters::annular::TwistedWing from solve_twisted_wing()).
/// A bad input throws an exception derived from std::exception whose message reads
/// `<thesis reference>: <input as the caller names it> must be <rule>, got <value>`, e.g.
/// `Eq. (3.1): aspect ratio AR must be finite and > 0, got -1` or
/// `Eq. (3.65)-(3.68): state x.theta must be finite, got nan`: walters::domain_error, or for
/// the matrices of the control toolkit a walters::control::control_error
/// (`Section 3.3.3 CARE: non-finite entry: A(0,1) must be finite, got nan`). No function
/// reads or writes out of bounds, and none returns NaN or an infinity: finite inputs whose
/// result would overflow are rejected the same way (`... must be finite (the inputs overflow
/// it), got inf`). The battery in tests/args/ checks this for every declared function.

#include <stdexcept>
#include <string>
#include <string_view>

namespace walters {

/// Raised when an argument lies outside the domain of the thesis equation it feeds.
class domain_error : public std::domain_error {
public:
  /// \param equation the thesis reference, e.g. "Eq. (3.1)" or "Table 5.1".
  /// \param message what was wrong, including the offending value.
  domain_error(std::string_view equation, std::string_view message);

  /// The thesis reference the violated condition belongs to.
  [[nodiscard]] const std::string& equation() const noexcept { return equation_; }

private:
  std::string equation_;
};

/// Shortest text that reads back as exactly `value` (`nan`, `inf` included).
[[nodiscard]] std::string format_value(double value);

/// Argument checks. Each returns its argument so that it can be used in an initialiser.
namespace check {

/// `value` must not be NaN or infinite.
double finite(std::string_view equation, std::string_view name, double value);
/// `value` must be finite and strictly positive.
double positive(std::string_view equation, std::string_view name, double value);
/// `value` must be finite and non-negative.
double non_negative(std::string_view equation, std::string_view name, double value);
/// `value` must be finite and lie in the half-open interval (lo, hi].
double in_open_closed(std::string_view equation, std::string_view name, double value, double lo,
                      double hi);
/// `value` must be finite and lie in the open interval (lo, hi).
double in_open(std::string_view equation, std::string_view name, double value, double lo,
               double hi);
/// An integer count must be at least `minimum`.
int at_least(std::string_view equation, std::string_view name, int value, int minimum);

} // namespace check
} // namespace walters
