#include "walters/maglev/control_mixing.hpp"

#include "walters/error.hpp"

namespace walters::maglev {

Eigen::Matrix<double, 6, 5> surface_from_control_matrix() {
  Eigen::Matrix<double, 6, 5> m;
  //     z   p   y  ya  ro
  m << 0, 0, 1, 1, 0,     // 1 FVS
      1, 1, 0, 0, 1,      // 2 FPHS
      1, 1, 0, 0, -1,     // 3 FSHS
      0, 0, 1, -1, 0,     // 4 APVS
      0, 0, 1, -1, 0,     // 5 ASVS
      1, -1, 0, 0, 0;     // 6 AHS
  return m;
}

Eigen::Matrix<double, 5, 6> control_from_surface_matrix() {
  Eigen::Matrix<double, 5, 6> n;
  //     1     2     3     4     5     6
  n << 0, 0.25, 0.25, 0, 0, 0.5,          // alpha_z
      0, 0.25, 0.25, 0, 0, -0.5,          // alpha_p
      0.5, 0, 0, 0.25, 0.25, 0,           // alpha_y
      0.5, 0, 0, -0.25, -0.25, 0,         // alpha_ya
      0, 0.5, -0.5, 0, 0, 0;              // alpha_ro
  return n;
}

Eigen::Matrix<double, 6, 1> surface_angles(const Eigen::Matrix<double, 5, 1>& control) {
  for (int i = 0; i < 5; ++i) check::finite("Section 5.1.1", "control angle control(" + std::to_string(i) + ")", control(i));
  return surface_from_control_matrix() * control;
}

Eigen::Matrix<double, 5, 1> control_angles(const Eigen::Matrix<double, 6, 1>& surfaces) {
  for (int i = 0; i < 6; ++i) check::finite("Section 5.1.1", "surface angle surfaces(" + std::to_string(i) + ")", surfaces(i));
  return control_from_surface_matrix() * surfaces;
}

} // namespace walters::maglev
