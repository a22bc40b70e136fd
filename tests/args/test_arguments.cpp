// Issue 11, the argument-check battery: (1) table-driven bad-input probes per namespace, each
// asserting the exception type and that its message names the thesis reference and the input;
// (2) a completeness test that parses the public headers and fails for a declared function
// with parameters that has no probe or no fuzz case; (3) a seeded fuzz of every public
// function: no crash (the CI runs this under ASan + UBSan), only exceptions derived from
// std::exception, and nothing non-finite from a call that returned normally.
//
// Adding a public function: add a Probe and a FuzzCase to the table of its namespace
// (probes_<namespace>.hpp; probes_control_robust.hpp for the Section 6.2 control toolkit), or,
// for a function that takes no input, a line in exemptions.txt.
// Fuzz seed: WALTERS_FUZZ_SEED (default 20261216); runs per case scale with WALTERS_FUZZ_SCALE.
#include <boost/test/unit_test.hpp>

#include "arg_probes.hpp"
#include "probes_aero.hpp"
#include "probes_annular.hpp"
#include "probes_control.hpp"
#include "probes_control_robust.hpp"
#include "probes_core.hpp"
#include "probes_linalg.hpp"
#include "probes_maglev.hpp"
#include "probes_ride.hpp"
#include "probes_towed.hpp"
#include "probes_vortex.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

BOOST_AUTO_TEST_SUITE(test_arguments)

namespace wa = walters::args;

namespace {

const std::vector<wa::Table>& tables() {
  static const std::vector<wa::Table> all = {wa::core_table(),    wa::aero_table(),
                                             wa::annular_table(), wa::vortex_table(),
                                             wa::control_table(), wa::control_robust_table(),
                                             wa::towed_table(),   wa::maglev_table(),
                                             wa::linalg_table(),  wa::ride_table()};
  return all;
}

const wa::Table& table(const std::string& name) {
  for (const auto& t : tables())
    if (t.name == name) return t;
  throw std::logic_error("no table " + name);
}

bool kind_matches(wa::Kind kind, const std::exception& e) {
  switch (kind) {
  case wa::Kind::domain: return dynamic_cast<const walters::domain_error*>(&e) != nullptr;
  case wa::Kind::control:
    return dynamic_cast<const walters::control::control_error*>(&e) != nullptr;
  case wa::Kind::dimension:
    return dynamic_cast<const walters::control::dimension_error*>(&e) != nullptr;
  case wa::Kind::non_finite:
    return dynamic_cast<const walters::control::non_finite_error*>(&e) != nullptr;
  }
  return false;
}

const char* kind_name(wa::Kind kind) {
  switch (kind) {
  case wa::Kind::domain: return "walters::domain_error";
  case wa::Kind::control: return "walters::control::control_error";
  case wa::Kind::dimension: return "walters::control::dimension_error";
  case wa::Kind::non_finite: return "walters::control::non_finite_error";
  }
  return "?";
}

void run_probes(const std::string& name) {
  const wa::Table& t = table(name);
  const bool dump = std::getenv("WALTERS_PROBE_DUMP") != nullptr;
  BOOST_TEST_MESSAGE(name << ": " << t.probes.size() << " probes");
  for (const wa::Probe& p : t.probes) {
    BOOST_TEST_CONTEXT(p.function << " [" << p.equation << "]") {
      bool thrown = false;
      try {
        p.call();
      } catch (const std::exception& e) {
        thrown = true;
        const std::string what = e.what();
        if (dump) std::cout << p.function << " | " << what << '\n';
        BOOST_TEST(kind_matches(p.kind, e), "'" << what << "' is not a " << kind_name(p.kind));
        BOOST_TEST(what.find(p.equation) != std::string::npos,
                   "'" << what << "' does not name " << p.equation);
        for (const std::string& m : p.mentions)
          BOOST_TEST(what.find(m) != std::string::npos, "'" << what << "' does not name '" << m << "'");
        BOOST_TEST(what.find("must") != std::string::npos, "'" << what << "' states no rule");
        BOOST_TEST(what.find("got") != std::string::npos, "'" << what << "' gives no value");
      } catch (...) {
        thrown = true;
        BOOST_TEST(false, "threw something not derived from std::exception");
      }
      BOOST_TEST(thrown, "the bad call did not throw");
    }
  }
}

std::uint64_t fuzz_seed() {
  const char* s = std::getenv("WALTERS_FUZZ_SEED");
  return s ? std::strtoull(s, nullptr, 10) : 20261216ULL;
}

double fuzz_scale() {
  const char* s = std::getenv("WALTERS_FUZZ_SCALE");
  return s ? std::max(0.0, std::atof(s)) : 1.0;
}

void run_fuzz(const std::string& name) {
  const wa::Table& t = table(name);
  const std::uint64_t seed = fuzz_seed();
  std::size_t calls = 0, threw = 0;
  for (std::size_t c = 0; c < t.fuzz.size(); ++c) {
    const wa::FuzzCase& fc = t.fuzz[c];
    wa::Fuzz f(seed + 7919u * c);
    const int runs = std::max(1, static_cast<int>(fc.runs * fuzz_scale()));
    for (int run = 0; run < runs; ++run) {
      f.clear_log();
      wa::Result result;
      ++calls;
      try {
        fc.call(f, result);
        BOOST_TEST(result.ok(), fc.function << " returned a non-finite value for inputs: "
                                            << f.log() << "(seed " << seed << ", run " << run << ")");
      } catch (const std::exception&) {
        ++threw;
      } catch (...) {
        BOOST_TEST(false, fc.function << " threw a non-std::exception for inputs: " << f.log());
      }
    }
  }
  BOOST_TEST_MESSAGE(name << ": fuzzed " << t.fuzz.size() << " cases, " << calls << " calls, "
                          << threw << " rejected (seed " << seed << ")");
}

// --- completeness: parse the public headers -------------------------------------------------

std::string strip_comments(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    if (s.compare(i, 2, "//") == 0) {
      while (i < s.size() && s[i] != '\n') ++i;
    } else if (s.compare(i, 2, "/*") == 0) {
      const auto e = s.find("*/", i + 2);
      i = e == std::string::npos ? s.size() : e + 2;
    } else if (s[i] == '#') { // preprocessor line
      while (i < s.size() && s[i] != '\n') ++i;
    } else if (s[i] == '"') { // string literal
      ++i;
      while (i < s.size() && s[i] != '"') i += s[i] == '\\' ? 2 : 1;
      ++i;
      out += "\"\"";
    } else {
      out += s[i++];
    }
  }
  return out;
}

bool is_ident(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\n\r");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\n\r");
  return s.substr(b, e - b + 1);
}

// If `stmt` declares a function with at least one parameter, its name; else "".
std::string declared_function(std::string stmt, const std::string& enclosing_class) {
  for (const char* access : {"public:", "private:", "protected:"})
    for (auto p = stmt.find(access); p != std::string::npos; p = stmt.find(access))
      stmt.erase(p, std::string(access).size());
  stmt = trim(stmt);
  const auto open = stmt.find('(');
  if (open == std::string::npos) return {};
  const auto eqpos = stmt.find('=');
  if (eqpos != std::string::npos && eqpos < open) return {}; // variable initialiser
  for (const char* kw : {"using ", "typedef ", "enum ", "return ", "static_assert", "friend "})
    if (stmt.rfind(kw, 0) == 0) return {};
  auto end = open;
  while (end > 0 && std::isspace(static_cast<unsigned char>(stmt[end - 1]))) --end;
  auto begin = end;
  while (begin > 0 && is_ident(stmt[begin - 1])) --begin;
  const std::string name = stmt.substr(begin, end - begin);
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return {};
  if (name == "operator" || name == "alignas" || name == "decltype") return {};
  const std::string prefix = trim(stmt.substr(0, begin));
  if (prefix.empty() && name != enclosing_class) return {}; // a call or macro, not a declaration
  if (!prefix.empty() && prefix.back() == '~') return {};  // destructor
  // Parameters: the text up to the matching parenthesis.
  int depth = 0;
  std::size_t close = open;
  for (; close < stmt.size(); ++close) {
    if (stmt[close] == '(') ++depth;
    if (stmt[close] == ')' && --depth == 0) break;
  }
  const std::string params = trim(stmt.substr(open + 1, close - open - 1));
  if (params.empty() || params == "void") return {};
  return name;
}

struct Scope {
  enum Type { ns, cls, other } type;
  std::string name;
};

void scan_header(const std::string& text, std::set<std::string>& out) {
  const std::string s = strip_comments(text);
  std::vector<Scope> scopes;
  std::string stmt;
  auto qualified = [&](const std::string& name) {
    std::string q;
    for (const auto& sc : scopes) q += sc.name + "::";
    return q + name;
  };
  auto at_declaration_scope = [&] {
    for (const auto& sc : scopes)
      if (sc.type == Scope::other) return false;
    return true;
  };
  auto enclosing_class = [&]() -> std::string {
    return !scopes.empty() && scopes.back().type == Scope::cls ? scopes.back().name : "";
  };
  int paren = 0;
  for (const char c : s) {
    if (c == '(') ++paren;
    if (c == ')') --paren;
    if (paren > 0) { // default arguments like `= {}` inside a parameter list
      stmt += c;
      continue;
    }
    if (c == ';') {
      if (at_declaration_scope()) {
        const std::string f = declared_function(stmt, enclosing_class());
        if (!f.empty()) out.insert(qualified(f));
      }
      stmt.clear();
    } else if (c == '{') {
      const std::string head = trim(stmt);
      Scope sc{Scope::other, ""};
      std::istringstream words(head);
      std::string w;
      std::vector<std::string> tokens;
      while (words >> w) tokens.push_back(w);
      if (at_declaration_scope()) {
        if (!tokens.empty() && tokens[0] == "namespace") {
          sc.type = Scope::ns;
          sc.name = tokens.size() > 1 ? tokens[1] : "";
        } else if (!tokens.empty() && (tokens[0] == "struct" || tokens[0] == "class") &&
                   head.find('(') == std::string::npos) {
          sc.type = Scope::cls;
          sc.name = tokens.size() > 1 ? tokens[1] : "";
          if (const auto colon = sc.name.find(':'); colon != std::string::npos)
            sc.name.resize(colon);
        } else {
          const std::string f = declared_function(stmt, enclosing_class());
          if (!f.empty()) out.insert(qualified(f));
        }
      }
      // `namespace a::b {` is one scope named a::b.
      scopes.push_back(sc);
      stmt.clear();
    } else if (c == '}') {
      if (!scopes.empty()) scopes.pop_back();
      stmt.clear();
    } else {
      stmt += c;
    }
  }
}

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::filesystem::path source_dir = std::filesystem::path(WALTERS_TEST_DATA_DIR).parent_path().parent_path();

std::set<std::string> declared_functions() {
  std::set<std::string> out;
  const auto root = source_dir / "reference" / "include" / "walters";
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root))
    if (entry.path().extension() == ".hpp") scan_header(read_file(entry.path()), out);
  return out;
}

// exemptions.txt: `<qualified name>  <reason>` per line; '#' starts a comment.
std::map<std::string, std::string> exemptions() {
  std::map<std::string, std::string> out;
  std::istringstream in(read_file(source_dir / "tests" / "args" / "exemptions.txt"));
  std::string line;
  while (std::getline(in, line)) {
    line = trim(line.substr(0, line.find('#')));
    if (line.empty()) continue;
    const auto sp = line.find_first_of(" \t");
    out[line.substr(0, sp)] = sp == std::string::npos ? "" : trim(line.substr(sp));
  }
  return out;
}

} // namespace

BOOST_AUTO_TEST_SUITE(bad_inputs)
BOOST_AUTO_TEST_CASE(core) { run_probes("core"); }
BOOST_AUTO_TEST_CASE(aero) { run_probes("aero"); }
BOOST_AUTO_TEST_CASE(annular) { run_probes("annular"); }
BOOST_AUTO_TEST_CASE(vortex) { run_probes("vortex"); }
BOOST_AUTO_TEST_CASE(control) { run_probes("control"); }
BOOST_AUTO_TEST_CASE(control_robust) { run_probes("control_robust"); }
BOOST_AUTO_TEST_CASE(towed) { run_probes("towed"); }
BOOST_AUTO_TEST_CASE(maglev) { run_probes("maglev"); }
BOOST_AUTO_TEST_CASE(linalg) { run_probes("linalg"); }
BOOST_AUTO_TEST_CASE(ride) { run_probes("ride"); }
BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_CASE(parser_finds_known_declarations) {
  // The header parser itself: a function, an overload set, a member, a constructor, a
  // no-argument function (skipped), a variable and a struct field (not functions).
  std::set<std::string> found;
  scan_header("namespace walters::x {\n/// doc (with parens)\nstruct S { double a{1.0}; "
              "double f(int n) const; double g() const { return 1; } };\n"
              "class C {\npublic:\n  C(const S& s);\nprivate:\n  S s_;\n};\n"
              "[[nodiscard]] double h(double a, double b = 2.0);\ndouble h(int);\n"
              "[[nodiscard]] double none();\ninline constexpr double k = f(2.0);\n"
              "enum class E { a, b };\n}\n",
              found);
  const std::set<std::string> expected = {"walters::x::S::f", "walters::x::C::C", "walters::x::h"};
  BOOST_TEST((found == expected), "parser found " << found.size() << " names");
}

BOOST_AUTO_TEST_CASE(every_public_function_has_probe_and_fuzz) {
  const auto declared = declared_functions();
  const auto exempt = exemptions();
  std::set<std::string> probed, fuzzed;
  std::map<std::string, std::size_t> per_namespace;
  for (const auto& t : tables()) {
    for (const auto& p : t.probes) probed.insert(p.function);
    for (const auto& f : t.fuzz) fuzzed.insert(f.function);
    per_namespace[t.name] = t.probes.size();
  }
  BOOST_TEST(declared.size() > 150u, "header parser found only " << declared.size() << " functions");
  for (const auto& f : declared) {
    if (exempt.count(f)) continue;
    BOOST_TEST(probed.count(f) == 1u, f << " has no bad-input probe (tests/args/probes_*.hpp)");
    BOOST_TEST(fuzzed.count(f) == 1u, f << " has no fuzz case (tests/args/probes_*.hpp)");
  }
  // Table entries must name real functions (catches typos and removed functions).
  for (const auto& f : probed) BOOST_TEST(declared.count(f) == 1u, "probe for undeclared " << f);
  for (const auto& f : fuzzed) BOOST_TEST(declared.count(f) == 1u, "fuzz case for undeclared " << f);
  for (const auto& [f, why] : exempt) {
    BOOST_TEST(declared.count(f) == 1u, "exemption for undeclared " << f);
    BOOST_TEST(!why.empty(), "exemption of " << f << " gives no reason");
  }
  std::size_t total = 0;
  for (const auto& [ns, n] : per_namespace) {
    BOOST_TEST_MESSAGE("probes " << ns << ": " << n);
    total += n;
  }
  BOOST_TEST_MESSAGE("probes total: " << total << " over " << declared.size() - exempt.size()
                                      << " functions (" << exempt.size() << " exempt)");
}

// Valid edge cases must stay accepted (and give the analytic value where one is known).
BOOST_AUTO_TEST_CASE(valid_edge_cases_are_accepted) {
  namespace ae = walters::aero;
  namespace an = walters::annular;
  namespace ct = walters::control;
  namespace vx = walters::vortex;
  const double pi = std::numbers::pi;
  // Slender-wing limit of Eq. (3.1): C_La -> pi AR / 2 as AR -> 0 (analytic).
  BOOST_TEST(ae::lift_curve_slope(1e-8) == pi * 1e-8 / 2.0, boost::test_tools::tolerance(1e-6));
  // V = 0 and alpha = 0 give zero lift exactly (Eqs. 3.2, 3.37).
  BOOST_TEST(ae::lift(1.2, 0.0, 2.0, 2.4, 0.1) == 0.0);
  BOOST_TEST(an::strip_lift(1.2, 10.0, 1.0, 0.5, 0.0) == 0.0);
  BOOST_TEST(an::circulation_amplitude(0.0, 1.0, 0.5, 0.1) == 0.0);
  // 1x1 CARE: a k + k a + q - k^2 = 0 with b = r = 1 gives k = a + sqrt(a^2 + q) (analytic).
  const Eigen::MatrixXd a = Eigen::MatrixXd::Constant(1, 1, 0.5), one = Eigen::MatrixXd::Ones(1, 1);
  BOOST_TEST(ct::solve_care(a, one, 2.0 * one, one).K(0, 0) == 0.5 + std::sqrt(2.25),
             boost::test_tools::tolerance(1e-12));
  // Q = 0 with a stable A: K = 0 is the stabilising solution (analytic).
  BOOST_TEST(std::abs(ct::solve_care(-a, one, 0.0 * one, one, [] { ct::CareOptions o; o.require_detectable = false; return o; }()).K(0, 0)) < 1e-14);
  // Delta wing (tip chord 0) in the vortex lattice: accepted, slope positive and finite.
  const auto delta = ae::vortex_lattice({1.0, 0.0, 1.0, 1.0}, 2, 4);
  BOOST_TEST(std::isfinite(delta.lift_slope));
  BOOST_TEST(delta.lift_slope > 0.0);
  // An untwisted wing solved with one term; its C_L is the lifting-line value (Eq. 3.59).
  const auto w = an::solve_twisted_wing(10.0, 1.0, 0.5, 0.1, [](double) { return 0.0; }, 1);
  BOOST_TEST(an::lift_coefficient(w) == an::lifting_line_lift_coefficient(an::aspect_ratio(1.0, 0.5), 0.1),
             boost::test_tools::tolerance(1e-10));
  BOOST_TEST(an::section_condition_residual(w, 0.1, [](double) { return 0.0; }) < 1e-10);
  // A vortex pair at x = 0 and a zero circulation.
  BOOST_TEST(vx::pair_downwash(0.0, 1.0, 0.0) == 0.0);
  BOOST_TEST(vx::fortran_e15_5(0.0) == "    0.00000E+00");
  // Step response of length zero: one sample.
  BOOST_TEST(ct::step_response(-one, one, one, 0.0 * one, 0, 0.0, 0.1).t.size() == 1);
}

BOOST_AUTO_TEST_SUITE(fuzz)
BOOST_AUTO_TEST_CASE(core) { run_fuzz("core"); }
BOOST_AUTO_TEST_CASE(aero) { run_fuzz("aero"); }
BOOST_AUTO_TEST_CASE(annular) { run_fuzz("annular"); }
BOOST_AUTO_TEST_CASE(vortex) { run_fuzz("vortex"); }
BOOST_AUTO_TEST_CASE(control) { run_fuzz("control"); }
BOOST_AUTO_TEST_CASE(control_robust) { run_fuzz("control_robust"); }
BOOST_AUTO_TEST_CASE(towed) { run_fuzz("towed"); }
BOOST_AUTO_TEST_CASE(maglev) { run_fuzz("maglev"); }
BOOST_AUTO_TEST_CASE(linalg) { run_fuzz("linalg"); }
BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE_END()
