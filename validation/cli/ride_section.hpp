#pragma once
// Ride quality in the `walters` command's maglev and towed studies: the disturbance sections of
// the case files (Dryden turbulence, ISO 8608 guideway roughness, the periodic deflection of the
// guideway between its supports, the discrete (1 - cos) gust, the passenger stations and the
// seeded simulation), and the result.json field `ride` computed from them for every design of a
// run: RMS of the states, controls and passenger accelerations by covariance analysis (the
// shaping filters appended to the closed loop, walters::ride::covariance_response), ISO 2631-1
// W_k weighting and comfort band, the thesis's Bode measure beside it, the gust's peak
// accelerations and a seeded simulation with its sampling error. Derivation:
// derivations/ride_quality.md; library: walters::ride.

#include "case.hpp"
#include "study.hpp"

#include "walters/control/state_space.hpp"

#include <Eigen/Dense>

#include <cstdint>
#include <string>
#include <vector>

namespace walters::cli::ride_section {

enum class Vehicle { maglev, towed };

/// Adds the disturbance keys (turbulence.*, gust.*, ride.*; maglev also roughness.* and
/// guideway.*) and the result field `ride` to a study's schema.
void add_to_schema(Schema& s, Vehicle v);

/// Cross-key rules of those keys ("key 'K': RULE, got VALUE").
std::vector<std::string> cross_check(const Case& c, Vehicle v);

/// The linear plant x' = A x + B u + G d in the study's units, with the passenger accelerations
/// a = acc_rate x' + acc_state x at the front, centre and rear stations.
struct Plant {
  Eigen::MatrixXd A, G;
  Eigen::MatrixXd acc_rate, acc_state; ///< 3 x n each
  double acc_to_m_s2 = 1.0;            ///< 0.3048 for a plant in feet
  std::vector<std::string> states;
  Eigen::Index track_channel = -1;     ///< column of G driven by the guideway (-1: none)
  Eigen::Index gust_channel = 0;       ///< column of G driven by the vertical gust
  Eigen::Index bode_state = 0;         ///< state of the thesis's Bode plot (z or w)
  Eigen::Index bode_channel = 0;       ///< its input column of G (z_T or w_F)
  std::string bode_name;               ///< "z/z_T" or "w/w_F"
  std::string w_d_reason;              ///< why W_d (lateral) is not computed
};

/// A design u = K(y), y = Cy x, acting through the columns B of the plant's controls.
struct Design {
  std::string name;
  Eigen::MatrixXd B;
  std::vector<std::string> controls;
  control::StateSpace K;
  Eigen::MatrixXd Cy;
};

/// A static state feedback u = -gain x.
Design state_feedback(std::string name, const Eigen::MatrixXd& B, std::vector<std::string> controls,
                      const Eigen::MatrixXd& gain);

/// The ride part of a run.
struct RideOutcome {
  nlohmann::ordered_json json;
  std::vector<Figure> figures;
  std::vector<SummaryValue> summary;
  std::string markdown;
};

/// Evaluates every design under the case's disturbances; `speed` in the plant's length unit per
/// s. A design whose loop is not stable with the filters is reported as not available.
RideOutcome evaluate(const Case& c, Vehicle v, const Plant& plant, const std::vector<Design>& designs, double speed);

} // namespace walters::cli::ride_section
