#pragma once
// Exact stable intervals of the uncertain parameter for result.json (towed: spring stiffness k,
// maglev: bending frequency f): designs.<name>.stable_k_interval_N_m / stable_f_interval_Hz =
// [lower, upper], null for an unbounded side (the convention of the margins). Method:
// walters::control::affine_stability_interval (derivations/robust_control.md); the robust
// design and the Section 6.2 sensor choices are those of validation/programs/robust_designs.hpp.

#include "../programs/robust_designs.hpp"

#include "walters/control/parametric_stability.hpp"
#include "walters/control/synthesis_errors.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <mutex>
#include <string>

namespace walters::cli {

/// robust_designs::robust_design() remembered for the life of the process, keyed by the exact
/// bytes of every input: in a sweep of a key the design does not depend on (the stiffness k for
/// the towed body, whose design is made at the centre of the range), each run reuses the design
/// instead of repeating its synthesis search (about 0.2 s). The result is bit-identical.
inline robust_designs::RobustDesign cached_robust_design(const robust_designs::Plant& centre, const Eigen::MatrixXd& a1,
                                                         double p_lo, double p_hi, const Eigen::MatrixXd& q,
                                                         const Eigen::MatrixXd& r, double w_intensity, double target) {
  std::string key;
  const auto put = [&key](const double* data, Eigen::Index n) {
    const std::size_t bytes = static_cast<std::size_t>(n) * sizeof(double);
    const std::size_t at = key.size();
    key.resize(at + bytes + sizeof(Eigen::Index));
    std::memcpy(key.data() + at, &n, sizeof(Eigen::Index));
    if (bytes > 0) std::memcpy(key.data() + at + sizeof(Eigen::Index), data, bytes);
  };
  for (const Eigen::MatrixXd* m : {&centre.A, &centre.B, &centre.E, &centre.Cs, &centre.V, &a1, &q, &r}) {
    const Eigen::Index shape[2] = {m->rows(), m->cols()};
    key.append(reinterpret_cast<const char*>(shape), sizeof(shape));
    put(m->data(), m->size());
  }
  const double scalars[4] = {p_lo, p_hi, w_intensity, target};
  put(scalars, 4);
  static std::mutex lock;
  static std::map<std::string, robust_designs::RobustDesign> memo;
  {
    const std::lock_guard<std::mutex> hold(lock);
    if (const auto hit = memo.find(key); hit != memo.end()) return hit->second;
  }
  auto design = robust_designs::robust_design(centre, a1, p_lo, p_hi, q, r, w_intensity, target);
  const std::lock_guard<std::mutex> hold(lock);
  if (memo.size() >= 64) memo.clear(); // bounded: a sweep of a key the design depends on gains nothing
  memo.emplace(std::move(key), design);
  return design;
}

/// [lower, upper] with null for an infinite end.
inline nlohmann::ordered_json interval_json(double lower, double upper) {
  const auto end = [](double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); };
  return nlohmann::ordered_json::array({end(lower), end(upper)});
}

/// The stable interval of a closed loop whose matrix is affine in the parameter a: loop(a) at two
/// values gives A0 + a A1 (exact when the plant is affine in a).
inline walters::control::StabilityInterval loop_interval(const std::function<Eigen::MatrixXd(double)>& loop, double a_design,
                                                         double a_other) {
  const Eigen::MatrixXd m0 = loop(a_design), m1 = loop(a_other);
  const Eigen::MatrixXd a1 = (m1 - m0) / (a_other - a_design);
  return walters::control::affine_stability_interval(m0 - a_design * a1, a1, a_design);
}

/// interval_json() of loop_interval(), mapped by `to_physical` (identity by default); null when
/// the loop is not stable at the design value.
inline nlohmann::ordered_json stable_interval_json(const std::function<Eigen::MatrixXd(double)>& loop, double a_design,
                                                   double a_other,
                                                   const std::function<double(double)>& to_physical = [](double a) { return a; }) {
  try {
    const auto iv = loop_interval(loop, a_design, a_other);
    const auto map = [&](double a) { return std::isfinite(a) ? to_physical(a) : a; };
    return interval_json(map(iv.lower), map(iv.upper));
  } catch (const walters::control::unstable_system_error&) {
    return nullptr;
  }
}

} // namespace walters::cli
