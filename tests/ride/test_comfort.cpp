// ISO 2631-1:1997 Annex C.2.3 comfort scale and Clause 8.2 total value (walters/ride/comfort.hpp):
// the band edges as the standard lists them.
#include <boost/test/unit_test.hpp>

#include "walters/error.hpp"
#include "walters/ride/comfort.hpp"

BOOST_AUTO_TEST_SUITE(test_comfort)

namespace rd = walters::ride;

BOOST_AUTO_TEST_CASE(bands) {
  BOOST_TEST(rd::iso2631_comfort_band(0.0) == "not uncomfortable");
  BOOST_TEST(rd::iso2631_comfort_band(0.3) == "not uncomfortable");
  BOOST_TEST(rd::iso2631_comfort_band(0.4) == "a little uncomfortable");
  BOOST_TEST(rd::iso2631_comfort_band(0.55) == "a little uncomfortable / fairly uncomfortable");
  BOOST_TEST(rd::iso2631_comfort_band(0.9) == "fairly uncomfortable / uncomfortable");
  BOOST_TEST(rd::iso2631_comfort_band(1.1) == "uncomfortable");
  BOOST_TEST(rd::iso2631_comfort_band(2.2) == "very uncomfortable / extremely uncomfortable");
  BOOST_TEST(rd::iso2631_comfort_band(30.0) == "extremely uncomfortable");
  BOOST_CHECK_THROW((void)rd::iso2631_comfort_band(-0.1), walters::domain_error);
  BOOST_TEST(rd::iso2631_total_value(0.3, 0.4, 1.2) == 1.3, boost::test_tools::tolerance(1e-15));
}

BOOST_AUTO_TEST_SUITE_END()
