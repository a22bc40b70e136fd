#pragma once
// The printed answers of the exercises of derivations/*.md. An exercise's answer is the line
//   \anchor exercise_<id> <b>Answer.</b> text with the numbers ...
// of its page; printed_answer("<id>") returns the numbers of that line in order, each with half
// a unit in its last printed digit (the tolerance of the check, the project's rule for printed
// numbers). Numbers are read as decimal literals; U+2212 MINUS SIGN counts as a minus.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace walters_exercises {

struct PrintedNumber {
  double value{};
  double half_unit{};
};

inline std::vector<PrintedNumber> printed_answer(const std::string& id) {
  const std::string anchor = "\\anchor exercise_" + id + " ";
  std::vector<std::string> found;
  for (const auto& entry : std::filesystem::directory_iterator(WALTERS_SOURCE_DIR "/derivations")) {
    if (entry.path().extension() != ".md") continue;
    std::ifstream in(entry.path());
    for (std::string line; std::getline(in, line);)
      if (line.rfind(anchor, 0) == 0) found.push_back(line.substr(anchor.size()));
  }
  if (found.size() != 1)
    throw std::runtime_error("exercise " + id + ": " + std::to_string(found.size()) +
                             " answer lines in derivations/*.md (need exactly one)");
  std::string text = found[0];
  for (std::size_t p; (p = text.find("\xE2\x88\x92")) != std::string::npos;) text.replace(p, 3, "-");
  const std::regex number(R"((^|[^A-Za-z0-9_.])(-?)(\d+)(?:\.(\d+))?(?:[eE]([-+]?\d+))?)");
  std::vector<PrintedNumber> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), number); it != std::sregex_iterator(); ++it) {
    const auto& m = *it;
    const std::string literal = m[2].str() + m[3].str() + (m[4].matched ? "." + m[4].str() : "") +
                                (m[5].matched ? "e" + m[5].str() : "");
    const int decimals = m[4].matched ? static_cast<int>(m[4].length()) : 0;
    const int exponent = m[5].matched ? std::stoi(m[5].str()) : 0;
    out.push_back({std::stod(literal), 0.5 * std::pow(10.0, exponent - decimals)});
  }
  return out;
}

// Checks that the printed answer of exercise `id` lists exactly `computed`, each to within half
// a unit of its last printed digit.
inline void check_answer(const std::string& id, const std::vector<double>& computed) {
  const auto printed = printed_answer(id);
  BOOST_TEST_REQUIRE(printed.size() == computed.size(), "exercise " << id << ": " << printed.size()
                                                                    << " numbers printed, " << computed.size() << " computed");
  for (std::size_t i = 0; i < printed.size(); ++i)
    BOOST_TEST(std::abs(printed[i].value - computed[i]) <= printed[i].half_unit,
               "exercise " << id << " number " << i + 1 << ": printed " << printed[i].value << ", computed "
                           << computed[i]);
}

} // namespace walters_exercises
