#pragma once
// Commissioning's fit of the car's physical numbers to its identified
// actuator path. The completion of an installation's model
// (actuator_model_completion.h) carries the analytic structure of the car's
// drawing into the identified coordinates: the rail's columns B_r and x_c's
// row. A car built off its drawing (its mass, springs and dampers within their
// tolerances) is no realisation of the drawing's model: the map's residual
//   rho = |K - T Ka| / |K|   (K, Ka: the identified and analytic state impulse responses to u)
// grows from about 0.004 on the nominal car to 0.05-0.2 on cars drawn within
// +-15-30 %, and the rail columns and x_c it gives are wrong, which a law that
// inverts the model (IM-SMC) pays for. The fit scales the drawing's m_c,
// I_c, k_1, k_2, c_1, c_2 (one factor each, the four shoes alike) to the least
//   cost = rho^2 + w J,
// rho being sharp on the car's structure but blind to a common scale of the
// masses, springs and dampers (the map T absorbs it), and J pinning that
// scale: the error of what is free of coordinates, the force responses
// (Markov parameters D, C B, C A B, ... over horizon_s) of the identified
// model against the analytic car's, on every output both have (theta,
// theta_dot, a_com, theta_ddot, the gaps gap_i = x_i - x_c - h_i theta), each
// relative to its own response:
//   J = mean over outputs of  sum_k |h_an,k - h_id,k|^2 / sum_k |h_id,k|^2.
// Levenberg-Marquardt (Eigen's port of MINPACK, a forward-difference
// Jacobian) from the drawing, on the logarithms of the factors, held within
// [1/kMaxFactor, kMaxFactor]; the drawing is kept when the fit does not lower
// the cost. It reads the identified model alone: what the car's own sensors
// measured. The geometry (h_i, the floor's height), the rollers' masses and
// the force limits stay the drawing's. Measured on a population's cars
// (docs/identification.md): k_1 within 2 %, m_c, I_c and k_2 biased by +7 %
// (J spends the installation model's own 1-3 % response error on that common
// scale), c_2 poorly determined.

#include <array>
#include <string>
#include <vector>

#include "controllers/identification/actuator_model_completion.h"

namespace elevsim {

inline constexpr int kFittedParameters = 6;  // m_c, I_c, k1, k2, c1, c2
inline constexpr double kMaxFactor = 1.6;
// the fitted parameters' names, in order: mass, inertia, k1, k2, c1, c2
extern const std::array<const char*, kFittedParameters> kFittedParameterKeys;

struct DatasheetFit {
  CarParameters fitted;                            // the drawing with the fitted factors
  std::array<double, kFittedParameters> factor{};  // fitted / drawing
  double error_datasheet = 0, error_fitted = 0;    // J of the drawing and of the fit
  double residual_datasheet = 0;                   // the completion's rho with the drawing
  double residual_fitted = 0;                      // and with the fit
  int evaluations = 0;
  // per output the fit compares: its name, and its relative error
  // |h_an - h_id|^2 / |h_id|^2 with the drawing and with the fit
  std::vector<std::string> outputs;
  std::vector<double> output_error_datasheet, output_error_fitted;
};

struct DatasheetFitOptions {
  unsigned max_evaluations = 400;  // of the cost, the Jacobian's included
  double horizon_s = 2.0;          // the force responses compared (s)
  double output_weight = 0.01;     // w of the cost rho^2 + w J; must be positive
  ModelCompletionOptions completion;
};

// identified and outputs as complete_for_im_smc takes them; throws
// std::invalid_argument as it does, and for a non-positive output_weight
DatasheetFit fit_datasheet(const DiscreteStateSpace& identified, const std::vector<std::string>& outputs,
                           const CarParameters& drawing, const DatasheetFitOptions& opt = {});

// the drawing with the factors applied
CarParameters scaled_car(const CarParameters& drawing, const std::array<double, kFittedParameters>& factor);

}  // namespace elevsim
