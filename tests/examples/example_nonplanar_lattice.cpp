// Worked example of derivations/nonplanar_lattice.md: a rectangular wing of aspect ratio 4 with
// and without vertical end plates (the end-plate effect the box wing's AHS feels).
#include "example.hpp"

#include "walters/aero/nonplanar_lattice.hpp"

#include <cmath>
#include <numbers>
#include <vector>

WALTERS_EXAMPLE(nonplanar_lattice) {
  using walters_examples::expect;
  namespace aero = walters::aero;
  using Vec = Eigen::Vector3d;
  //! [nonplanar_lattice]
  const double span = 4.0, chord = 1.0, plate = 0.8; // plate height h, h/b = 0.2
  const auto both = aero::StripSpacing::cosine_at_both_ends;
  std::vector<aero::LatticeSurface> wing{{Vec(0, -span / 2, 0), Vec(0, span / 2, 0), chord, chord, 4, 16, both}};
  const auto bare = aero::nonplanar_lattice(wing, Vec(0, 0, 1)); // onset: unit incidence
  for (double y : {-span / 2, span / 2}) wing.push_back({Vec(0, y, -plate / 2), Vec(0, y, plate / 2), chord, chord, 4, 8, both});
  const auto plated = aero::nonplanar_lattice(wing, Vec(0, 0, 1));
  const double area = span * chord;
  out << "C_La without end plates " << bare.force.z() / area << " per rad (" << bare.panels << " panels)\n"
      << "C_La with end plates h/b = " << plate / span << ": " << plated.force.z() / area << " per rad (" << plated.panels
      << " panels)\n"
      << "ratio " << plated.force.z() / bare.force.z() << "\n";
  //! [nonplanar_lattice]
  const auto helmbold = [](double ar) { return 2 * std::numbers::pi * ar / (2 + std::sqrt(ar * ar + 4)); };
  const double hoerner = helmbold(4.0 * (1 + 1.9 * plate / span)) / helmbold(4.0); // Hoerner's effective AR
  expect(std::abs(plated.force.z() / bare.force.z() / hoerner - 1.0) < 0.05, "end-plate gain within 5 % of Hoerner's estimate");
}
