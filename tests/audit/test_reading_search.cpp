// The systematic reading search of the audit (validation/support/reading_search.hpp): each
// slip of the catalogue is found when it is the cause, and the number of readings tried is the
// count the catalogue implies.
#include <boost/test/unit_test.hpp>

#include "reading_search.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

BOOST_AUTO_TEST_SUITE(test_reading_search)

using walters::audit::search_readings;
using walters::audit::SearchHit;
using walters::audit::SearchInput;
using walters::audit::SearchResult;

namespace {

bool has_hit(const SearchResult& r, const std::string& label, int slips) {
  return std::any_of(r.hits.begin(), r.hits.end(),
                     [&](const SearchHit& h) { return h.label == label && h.slips == slips; });
}

double product(const std::vector<double>& x) {
  double p = 1.0;
  for (double v : x) p *= v;
  return p;
}

} // namespace

BOOST_AUTO_TEST_CASE(an_input_rounded_to_its_printed_precision_is_found) {
  // 1.4833 x 100 = 148.33; with the slope printed to two decimals, 1.48 x 100 = 148.0 (exact).
  const auto r = search_readings("148.0", 0.05, {{"C_La", 1.4833, 2}, {"q", 100.0, 0}}, product);
  BOOST_TEST(has_hit(r, "C_La rounded to the printed precision", 1));
  BOOST_TEST(has_hit(r, "C_La truncated to the printed precision", 1)); // 1.48 either way
  BOOST_TEST(!has_hit(r, "q rounded to the printed precision", 1));     // 100 is already exact: not a reading
}

BOOST_AUTO_TEST_CASE(degrees_for_radians_is_found_on_an_input_and_on_the_result) {
  // sin(30 deg) = 0.5: the input 30 read as degrees.
  const auto r = search_readings("0.500", 0.0005, {{"angle", 30.0, std::nullopt, true}},
                                 [](const std::vector<double>& x) { return std::sin(x[0]); });
  BOOST_TEST(has_hit(r, "angle read as degrees (x pi/180)", 1));
  // pi/6 rad printed as 30.0: the result converted to degrees.
  const auto d = search_readings("30.0", 0.05, {{"x", std::numbers::pi / 6.0, std::nullopt}},
                                 [](const std::vector<double>& x) { return x[0]; });
  BOOST_TEST(has_hit(d, "result in degrees (x 180/pi)", 1));
}

BOOST_AUTO_TEST_CASE(digit_slips_of_the_print_are_found) {
  // 1.492 printed as 1.429 (digits 92 exchanged); 85.6 printed as .856 (point shifted two places).
  const auto t = search_readings("1.429", 0.0005, {{"a", 1.492, std::nullopt}},
                                 [](const std::vector<double>& x) { return x[0]; });
  BOOST_TEST(has_hit(t, "printed digits 29 transposed (1.492 meant)", 1));
  const auto s = search_readings(".856", 0.0005, {{"a", 85.6, std::nullopt}},
                                 [](const std::vector<double>& x) { return x[0]; });
  BOOST_TEST(has_hit(s, "printed decimal point shifted 2 place(s) left (value x 100 meant)", 1));
}

BOOST_AUTO_TEST_CASE(a_pair_of_slips_is_found_and_counted_as_two) {
  // 2.04 printed as 2.0 and a dropped factor pi: 2.0 x 3 x pi = 18.850 against 2.04 x 3 = 6.12.
  const auto r = search_readings("18.85", 0.005, {{"a", 2.04, 1}, {"b", 3.0, 0}}, product);
  BOOST_TEST(has_hit(r, "a rounded to the printed precision + result x pi", 2));
  BOOST_TEST(!has_hit(r, "a rounded to the printed precision", 1));
}

BOOST_AUTO_TEST_CASE(a_dropped_factor_is_found) {
  // -rho U0 S C_D / m = -0.0672 with C_D = 0.08; without C_D it is -1 x 100 x 0.42 / 50 = -0.84.
  const auto r = search_readings("-0.84", 0.005, {{"rho U0 S / m", -0.84, std::nullopt}, {"C_D", 0.08, 3}}, product);
  BOOST_TEST(has_hit(r, "C_D dropped (a factor of 1)", 1));
}

BOOST_AUTO_TEST_CASE(a_unit_slip_is_found) {
  // 10 ft taken as metres: 10 / 0.3048 = 32.808 "ft".
  const auto r = search_readings("32.81", 0.005, {{"l", 10.0, std::nullopt}},
                                 [](const std::vector<double>& x) { return x[0]; });
  BOOST_TEST(has_hit(r, "l / 0.3048 (m to ft)", 1));
  BOOST_TEST(has_hit(r, "result / 0.3048 (m to ft)", 1));
}

BOOST_AUTO_TEST_CASE(the_number_of_readings_is_the_catalogue_count) {
  // One unprinted input, not an angle, f the identity, printed "5" (one digit: no
  // transposition, four decimal shifts). Catalogue: I = 15 input moves (14 factors and the sign),
  // R = 17 result moves (15 + 2 angle conversions), P = 4 print moves; R-pairs C(17, 2) = 136
  // less 8 slip-and-undo pairs. Readings: I (1 + R + P) + R + 128 + R P + P = 547.
  const auto r = search_readings("5", 0.5, {{"x", 1.0, std::nullopt}},
                                 [](const std::vector<double>& x) { return x[0]; });
  BOOST_TEST(r.tried == 547u);
  BOOST_TEST(r.base == 1.0);
  // A reading outside the domain of f (it throws) is skipped, not counted: the sign flip of x
  // and its 1 + R + P follow-on readings, 22 in all.
  const auto s = search_readings("5", 0.5, {{"x", 1.0, std::nullopt}}, [](const std::vector<double>& x) {
    if (x[0] < 0.0) throw std::domain_error("negative");
    return x[0];
  });
  BOOST_TEST(s.tried == 547u - 22u);
}

BOOST_AUTO_TEST_CASE(nothing_within_tolerance_gives_no_hits_and_bad_arguments_throw) {
  // 0.123456 is no product of the catalogue's factors with 7.777 within 1e-9.
  const auto r = search_readings("0.123456", 1e-9, {{"a", 7.777, std::nullopt}},
                                 [](const std::vector<double>& x) { return x[0]; });
  BOOST_TEST(r.hits.empty());
  BOOST_CHECK_THROW(search_readings("1", 0.0, {{"a", 1.0, std::nullopt}},
                                    [](const std::vector<double>& x) { return x[0]; }),
                    std::invalid_argument);
  BOOST_CHECK_THROW(search_readings("1", 0.5, {}, [](const std::vector<double>&) { return 1.0; }),
                    std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()
