#pragma once
// The worked examples of the derivation pages: each tests/examples/example_<name>.cpp registers
// one function with WALTERS_EXAMPLE(name); the program walters_examples runs one (ctest
// example.<name>) or all of them (the docs build, which puts each printed output on its page).
// An example checks what it prints against an independent value with expect(); a failed
// expectation makes the program exit non-zero, so the example is a test that can fail.

#include <functional>
#include <map>
#include <ostream>
#include <stdexcept>
#include <string>

namespace walters_examples {

using Example = std::function<void(std::ostream&)>;

inline std::map<std::string, Example>& registry() {
  static std::map<std::string, Example> examples;
  return examples;
}

struct Registrar {
  Registrar(const char* name, Example run) { registry().emplace(name, std::move(run)); }
};

// A failed expectation: the example's output is wrong.
struct expectation_failed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline void expect(bool holds, const std::string& what) {
  if (!holds) throw expectation_failed("expectation failed: " + what);
}

} // namespace walters_examples

#define WALTERS_EXAMPLE_CAT2(a, b) a##b
#define WALTERS_EXAMPLE_CAT(a, b) WALTERS_EXAMPLE_CAT2(a, b)
// WALTERS_EXAMPLE(name) { ... body writing to `out` ... }
#define WALTERS_EXAMPLE(name)                                                                      \
  static void WALTERS_EXAMPLE_CAT(example_, name)(std::ostream & out);                             \
  static const walters_examples::Registrar WALTERS_EXAMPLE_CAT(registrar_, name){                  \
      #name, &WALTERS_EXAMPLE_CAT(example_, name)};                                                \
  static void WALTERS_EXAMPLE_CAT(example_, name)(std::ostream & out)
