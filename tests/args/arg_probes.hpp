#pragma once
// The argument-check battery (issue 11): one table of bad-input probes and one table of fuzz
// cases per namespace, keyed by the qualified name of the public function they call.
//
// A probe makes one call with one bad input and states what the exception must say: the
// thesis reference (`Eq. (3.1)`, `Section 3.3.3 CARE` ...) and the argument or field as the
// caller named it. test_arguments.cpp runs every probe, checks that every function declared
// in the public headers has at least one probe and one fuzz case (exemptions.txt lists the
// few that take no input), and fuzzes every function with seeded random inputs.

#include "walters/control/errors.hpp"
#include "walters/error.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <complex>
#include <cstdint>
#include <functional>
#include <iterator>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace walters::args {

/// Which exception a probe expects (all derive from std::exception).
enum class Kind {
  domain,     ///< walters::domain_error
  control,    ///< any walters::control::control_error
  dimension,  ///< walters::control::dimension_error
  non_finite, ///< walters::control::non_finite_error
};

/// One bad call and what its exception must name.
struct Probe {
  std::string function;              ///< qualified name, e.g. "walters::aero::lift"
  std::string equation;              ///< thesis reference the message must contain
  std::vector<std::string> mentions; ///< the argument/field names (and values) it must contain
  std::function<void()> call;        ///< the bad call
  Kind kind = Kind::domain;
};

/// Source of fuzzed inputs: each draw returns the valid value most of the time and otherwise
/// a hostile one (NaN, +-inf, +-huge, zero, negative, tiny, a random shape ...). Every draw is
/// logged so that a failure can be reproduced from its message.
class Fuzz {
public:
  explicit Fuzz(std::uint64_t seed) : rng_(seed) {}

  /// A double: `valid` with probability 0.6, else a hostile value.
  double d(double valid) {
    double v = valid;
    if (chance(0.4)) {
      const double hostile[] = {std::numeric_limits<double>::quiet_NaN(),
                                       std::numeric_limits<double>::infinity(),
                                       -std::numeric_limits<double>::infinity(),
                                       1e300, -1e300, 1e154, 0.0, -0.0, 1e-300, -1.0, -valid,
                                       valid * (1.0 + 1e-12), 1.0, 0.5, 2.0,
                                       std::numbers::pi / 2.0};
      v = hostile[pick(std::size(hostile))];
      if (chance(0.2)) v = std::uniform_real_distribution<double>(-10.0, 10.0)(rng_);
    }
    log_ << v << ' ';
    return v;
  }
  /// An int count or index: `valid` with probability 0.6, else 0, -1, 1, valid+-1 or INT_MIN.
  int i(int valid) {
    int v = valid;
    if (chance(0.4)) {
      const int hostile[] = {0, -1, 1, valid + 1, valid - 1, std::numeric_limits<int>::min()};
      v = hostile[pick(std::size(hostile))];
    }
    log_ << v << ' ';
    return v;
  }
  /// A bool, either value.
  bool b() {
    const bool v = chance(0.5);
    log_ << (v ? "true " : "false ");
    return v;
  }
  /// One of `count` enumerators (valid values only).
  int choose(int count) {
    const int v = static_cast<int>(pick(static_cast<std::size_t>(count)));
    log_ << '#' << v << ' ';
    return v;
  }
  /// A matrix: `valid` (probability 0.5), `valid` with one hostile entry, or a random shape
  /// (0..7 x 0..7) of random entries.
  Eigen::MatrixXd m(const Eigen::MatrixXd& valid) {
    Eigen::MatrixXd out = valid;
    const double r = std::uniform_real_distribution<double>(0.0, 1.0)(rng_);
    if (r < 0.5) {
    } else if (r < 0.75 && valid.size() > 0) {
      const auto i = static_cast<Eigen::Index>(pick(static_cast<std::size_t>(valid.rows())));
      const auto j = static_cast<Eigen::Index>(pick(static_cast<std::size_t>(valid.cols())));
      out(i, j) = d(out(i, j));
    } else {
      const auto rows = static_cast<Eigen::Index>(pick(8));
      const auto cols = chance(0.5) ? static_cast<Eigen::Index>(pick(8)) : valid.cols();
      out.resize(rows, cols);
      for (Eigen::Index k = 0; k < out.size(); ++k)
        out.data()[k] = std::uniform_real_distribution<double>(-3.0, 3.0)(rng_);
    }
    log_ << '[' << out.rows() << 'x' << out.cols() << "] ";
    return out;
  }
  /// A vector, as m() with one column.
  Eigen::VectorXd v(const Eigen::VectorXd& valid) {
    const Eigen::MatrixXd mm = m(Eigen::MatrixXd(valid));
    return Eigen::Map<const Eigen::VectorXd>(mm.data(), mm.size());
  }
  /// A fixed-size matrix or vector: `valid` with one entry replaced by a hostile value.
  template <class Fixed> Fixed fixed(Fixed valid) {
    if (chance(0.5)) {
      const auto k = static_cast<Eigen::Index>(pick(static_cast<std::size_t>(valid.size())));
      valid.data()[k] = d(valid.data()[k]);
    }
    return valid;
  }

  std::string log() const { return log_.str(); }
  void clear_log() { log_.str(""); }

private:
  bool chance(double p) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < p; }
  std::size_t pick(std::size_t n) {
    return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_);
  }
  std::mt19937_64 rng_;
  std::ostringstream log_;
};

/// Records whether everything a call returned is finite.
class Result {
public:
  void operator()(double v) { ok_ = ok_ && std::isfinite(v); }
  void operator()(std::complex<double> v) { (*this)(v.real()), (*this)(v.imag()); }
  template <class Derived> void operator()(const Eigen::DenseBase<Derived>& m) {
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      for (Eigen::Index i = 0; i < m.rows(); ++i) (*this)(m(i, j));
  }
  template <class T> void operator()(const std::vector<T>& values) {
    for (const T& v : values) (*this)(v);
  }
  [[nodiscard]] bool ok() const { return ok_; }

private:
  bool ok_ = true;
};

/// One fuzz case: draws inputs from `Fuzz`, calls the function, passes every output to `Result`.
struct FuzzCase {
  std::string function;
  std::function<void(Fuzz&, Result&)> call;
  int runs = 60; ///< calls per seed (fewer for the costly solvers)
};

/// The tables of one namespace.
struct Table {
  std::string name;
  std::vector<Probe> probes;
  std::vector<FuzzCase> fuzz;
};

} // namespace walters::args
