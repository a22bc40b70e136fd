#pragma once
// Measurements a test reports for the documentation: with WALTERS_MEASUREMENTS=<file> set, each
// record_measurement() appends "<key>\t<value>" (17 significant digits) to that file. The docs
// build runs the accuracy tests so, and scripts/docs-pages puts the values into the derivation
// pages (@measured:KEY:DIGITS@), so that no accuracy figure in the docs is typed by hand.
// Without the variable nothing is written.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>

namespace walters::test {

inline void record_measurement(const std::string& key, double value) {
  const char* path = std::getenv("WALTERS_MEASUREMENTS");
  if (!path || !*path) return;
  if (std::FILE* f = std::fopen(path, "a")) {
    std::fprintf(f, "%s\t%.17g\n", key.c_str(), value);
    std::fclose(f);
  }
}

// Largest of the values recorded through it; record() then stores the maximum once.
class MaxMeasurement {
public:
  explicit MaxMeasurement(std::string key) : key_(std::move(key)) {}
  void add(double v) {
    if (std::isnan(max_)) return; // a NaN stays, and the page shows it
    if (std::isnan(v) || v > max_) max_ = v;
  }
  void record() const { record_measurement(key_, max_); }

private:
  std::string key_;
  double max_ = -1.0;
};

} // namespace walters::test
