// The reading search over traced intermediates (validation/support/trace_search.hpp): a
// rounded intermediate is found row by row and across rows, the slips act on the values they
// are given, and the recall self-test recovers the slips it injects. Expected values are hand
// arithmetic on the stated numbers.
#include <boost/test/unit_test.hpp>

#include "trace_search.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

BOOST_AUTO_TEST_SUITE(test_trace_search)

using namespace walters::audit;

namespace {

constexpr double pi = std::numbers::pi;

// Two rings of Eq. (3.59) on one area: row 0 = S (a_aft + a_fore), row 1 = S a_aft.
std::vector<Q> two_rings(Trace& t) {
  const Q A = t.input("A", 2.6), AF = t.input("A_F", 2.56), S = t.input("S", 0.42);
  const Q k = t.node("2A/pi", 2.0 * A / pi, {A}, std::nullopt, "aft");
  const Q sa = t.node("slope", pi * pi * k / (1.0 + k), {k}, std::nullopt, "aft");
  const Q kF = t.node("2A/pi", 2.0 * AF / pi, {AF}, std::nullopt, "fore");
  const Q sf = t.node("slope", pi * pi * kF / (1.0 + kF), {kF}, std::nullopt, "fore");
  return {t.node("both", S * (sa + sf), {S, sa, sf}), t.node("aft", S * sa, {S, sa})};
}

bool has(const RowTraceSearch& r, const std::string& label) {
  return std::any_of(r.hits.begin(), r.hits.end(), [&](const SearchHit& h) { return h.label == label; });
}

} // namespace

BOOST_AUTO_TEST_CASE(slips_act_on_the_value_they_are_given) {
  BOOST_TEST(apply_slip({NodeSlip::round_figures, 2, 1.0}, 1.6552) == 1.7);
  BOOST_TEST(apply_slip({NodeSlip::trunc_figures, 2, 1.0}, 1.6552) == 1.6);
  BOOST_TEST(apply_slip({NodeSlip::round_decimals, 0, 1.0}, 18152.49) == 18152.0);
  BOOST_TEST(apply_slip({NodeSlip::trunc_decimals, 2, 1.0}, -0.5880) == -0.58);
  BOOST_TEST(std::abs(apply_slip({NodeSlip::transposed, 1, 1.0}, 1.655) - 1.565) < 1e-12);   // digits 6, 5
  BOOST_TEST(std::isnan(apply_slip({NodeSlip::transposed, 1, 1.0}, 1.555)));                // equal digits
  BOOST_TEST(std::abs(apply_slip({NodeSlip::transposed, 0, 1.0}, -23.61) + 32.61) < 1e-12); // sign kept
  BOOST_TEST(apply_slip({NodeSlip::dropped, 0, 1.0}, 0.08) == 1.0);
}

BOOST_AUTO_TEST_CASE(a_rounded_intermediate_is_found_for_one_row) {
  // S pi^2 1.7/2.7 = 0.42 x 6.21420 = 2.6100 against 0.42 x 6.15254 = 2.5841 unrounded.
  const auto r = search_trace({{"both", "5.2", 0.05}, {"aft", "2.610", 0.0005}}, two_rings);
  BOOST_TEST(has(r.rows[1], "2A/pi [aft] rounded to 2 significant figure(s)"));
  BOOST_TEST(r.rows[1].tried > 100u);
}

BOOST_AUTO_TEST_CASE(one_rounding_habit_reproduces_two_rows_together) {
  // Both 2A/pi to one decimal (1.7 and 1.6): 0.42 (6.21420 + 6.07360) = 5.1609; aft 2.6100.
  const auto r = search_trace({{"both", "5.161", 0.0005}, {"aft", "2.610", 0.0005}}, two_rings);
  const auto it = std::find_if(r.joint.begin(), r.joint.end(), [](const JointReading& j) {
    return j.label == "every 2A/pi (2 evaluations) rounded to 2 significant figure(s)" ||
           std::find(j.same_as.begin(), j.same_as.end(), "every 2A/pi (2 evaluations) rounded to 2 significant figure(s)") != j.same_as.end();
  });
  BOOST_TEST_REQUIRE((it != r.joint.end()));
  BOOST_TEST(it->rows.size() == 2u);
  BOOST_TEST(it->slips == 1);
  BOOST_TEST(it->chance_decoy >= 0.0);
  BOOST_TEST(it->chance_independent > 0.0);
}

BOOST_AUTO_TEST_CASE(printed_intermediates_are_carried_forward_together) {
  // x = 2 a with a = 1.234 printed "1.2": the carried reading gives 2.4; x itself is compared.
  auto f = [](Trace& t) {
    const Q a0 = t.input("a0", 1.234);
    const Q a = t.node("a", a0 * 1.0, {a0}, std::string("1.2"));
    return std::vector<Q>{t.node("x", 2.0 * a, {a})};
  };
  const auto r = search_trace({{"x", "2.4", 0.05}}, f);
  BOOST_TEST(has(r.rows[0], "printed intermediates carried forward"));
}

BOOST_AUTO_TEST_CASE(a_computation_that_changes_its_nodes_is_rejected) {
  int calls = 0;
  auto f = [&](Trace& t) {
    const Q a = t.input("a", 1.0);
    if (++calls > 1) (void)t.node("extra", 2.0 * a, {a});
    return std::vector<Q>{t.node("x", 3.0 * a, {a})};
  };
  BOOST_CHECK_THROW(search_trace({{"x", "7", 0.5}}, f), std::logic_error);
  BOOST_CHECK_THROW(search_trace({{"x", "3", 0.0}}, two_rings), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(the_recall_self_test_recovers_the_injected_slips) {
  const auto trials = recall_selftest({{"both", "5.2", 0.05}, {"aft", "2.58", 0.005}}, {0, 1}, two_rings, 10, 7);
  BOOST_TEST(trials.size() >= 50u);
  std::size_t recovered = 0;
  for (const auto& t : trials) recovered += t.recovered ? 1 : 0;
  BOOST_TEST(recovered >= trials.size() * 95 / 100);
  BOOST_TEST(print_like(2.5841, "2.58") == "2.58");
  BOOST_TEST(print_like(3099.3, "3100") == "3100");
  BOOST_TEST(print_like(0.7067, ".70") == ".71");
  BOOST_CHECK_THROW(recall_selftest({{"both", "5.2", 0.05}, {"aft", "2.58", 0.005}}, {5}, two_rings, 1, 1), std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()
