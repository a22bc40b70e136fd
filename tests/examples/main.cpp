// walters_examples NAME: runs one worked example and prints its output.
// walters_examples --all DIR: runs every example, writing DIR/NAME.txt (the docs build).
// walters_examples --list: the example names.
#include "example.hpp"

#include <exception>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

int main(int argc, char** argv) {
  using walters_examples::registry;
  const std::string arg = argc > 1 ? argv[1] : "";
  if (arg == "--list") {
    for (const auto& [name, run] : registry()) std::cout << name << '\n';
    return 0;
  }
  auto run_one = [](const std::string& name, std::ostream& out) {
    out << std::setprecision(6);
    try {
      registry().at(name)(out);
      return true;
    } catch (const std::exception& e) {
      std::cerr << "example " << name << ": " << e.what() << '\n';
      return false;
    }
  };
  if (arg == "--all" && argc == 3) {
    const std::filesystem::path dir = argv[2];
    std::filesystem::create_directories(dir);
    bool ok = true;
    for (const auto& entry : registry()) {
      std::ostringstream text;
      const bool passed = run_one(entry.first, text);
      ok = ok && passed;
      std::ofstream(dir / (entry.first + ".txt")) << text.str();
    }
    return ok ? 0 : 1;
  }
  if (argc != 2 || !registry().count(arg)) {
    std::cerr << "usage: walters_examples NAME | --all DIR | --list\n";
    return 2;
  }
  return run_one(arg, std::cout) ? 0 : 1;
}
