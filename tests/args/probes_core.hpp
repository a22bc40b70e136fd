#pragma once
// Probes and fuzz cases of walters::check (error.hpp).
#include "arg_probes.hpp"

#include "walters/error.hpp"

namespace walters::args {

inline Table core_table() {
  namespace ck = walters::check;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Table t{"core", {}, {}};
  t.probes = {
      {"walters::check::finite", "Eq. (9.9)", {"x must be finite", "got nan"}, [=] { (void)ck::finite("Eq. (9.9)", "x", nan); }},
      {"walters::check::finite", "Eq. (9.9)", {"x", "got -inf"}, [=] { (void)ck::finite("Eq. (9.9)", "x", -inf); }},
      {"walters::check::positive", "Eq. (9.9)", {"x must be finite and > 0", "got 0"}, [] { (void)ck::positive("Eq. (9.9)", "x", 0.0); }},
      {"walters::check::positive", "Eq. (9.9)", {"x", "got inf"}, [=] { (void)ck::positive("Eq. (9.9)", "x", inf); }},
      {"walters::check::non_negative", "Eq. (9.9)", {"x must be finite and >= 0", "got -1"}, [] { (void)ck::non_negative("Eq. (9.9)", "x", -1.0); }},
      {"walters::check::in_open_closed", "Eq. (9.9)", {"x must be in (0, 1]", "got 0"}, [] { (void)ck::in_open_closed("Eq. (9.9)", "x", 0.0, 0.0, 1.0); }},
      {"walters::check::in_open_closed", "Eq. (9.9)", {"x", "got nan"}, [=] { (void)ck::in_open_closed("Eq. (9.9)", "x", nan, 0.0, 1.0); }},
      {"walters::check::in_open", "Eq. (9.9)", {"x must be in (0, 1)", "got 1"}, [] { (void)ck::in_open("Eq. (9.9)", "x", 1.0, 0.0, 1.0); }},
      {"walters::check::at_least", "Eq. (9.9)", {"n must be >= 1", "got 0"}, [] { (void)ck::at_least("Eq. (9.9)", "n", 0, 1); }},
  };
  t.fuzz = {
      {"walters::check::finite", [](Fuzz& f, Result& r) { r(ck::finite("E", "x", f.d(1.0))); }},
      {"walters::check::positive", [](Fuzz& f, Result& r) { r(ck::positive("E", "x", f.d(1.0))); }},
      {"walters::check::non_negative", [](Fuzz& f, Result& r) { r(ck::non_negative("E", "x", f.d(1.0))); }},
      {"walters::check::in_open_closed", [](Fuzz& f, Result& r) { r(ck::in_open_closed("E", "x", f.d(0.5), 0.0, 1.0)); }},
      {"walters::check::in_open", [](Fuzz& f, Result& r) { r(ck::in_open("E", "x", f.d(0.5), 0.0, 1.0)); }},
      {"walters::check::at_least", [](Fuzz& f, Result& r) { r(static_cast<double>(ck::at_least("E", "n", f.i(2), 1))); }},
      {"walters::format_value", [](Fuzz& f, Result&) { (void)walters::format_value(f.d(0.1)); }},
  };
  return t;
}

} // namespace walters::args
