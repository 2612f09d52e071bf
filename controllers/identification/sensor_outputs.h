#pragma once
// The car's outputs from a model identified through its sensors (the
// installation experiment, plugin/identification_experiment.h): a car has no
// tilt sensor that reads theta below its inclinometer's coupling and no
// sensor of x_c'' alone, so theta and x_c'' become rows of the identified
// model, never sums of two readings:
//   theta   = C_td Ac^-1 x          (the rate gyro's row, integrated by the model:
//                                    theta' = C_td x = C_theta Ac x, with C_theta Bc = 0)
//   x_c''   = C_as x + D_as u + g theta  (the body-fixed accelerometer reads x_c'' - g theta)
// Ac, Bc the identified model's continuous form (model_resampling). With block
// means the rows stay block-mean rows: the mean of theta' over a sample is the
// mean of C_td Ac^-1 Ac x, so the point-sampled correction applies to them as to
// any other row. The result has the outputs theta, a_com, theta_ddot (and the
// gaps) of the parked experiment, for complete_for_im_smc.

#include <string>
#include <vector>

#include "controllers/identification/hankel_toeplitz_model.h"

namespace elevsim {

struct CarOutputs {
  DiscreteStateSpace model;          // the same states and inputs; outputs below
  std::vector<std::string> outputs;  // theta, a_com, theta_ddot, then the gaps as they were
  // |C_theta Bc| / (|C_td Bc| dt): a tilt rate that would jump with u, against
  // its change over one sample; 0 when the gyro row is the rate of a tilt
  double tilt_direct_residual = 0;
};

// identified: outputs named by `outputs`, among them a_com_sensor (m/s^2),
// theta_ddot (rad/s^2) and theta_dot (rad/s); gravity_mps2 > 0. Throws
// std::invalid_argument naming what is missing, and when Ac is singular.
CarOutputs car_outputs_from_sensors(const DiscreteStateSpace& identified, const std::vector<std::string>& outputs,
                                    double gravity_mps2);

}  // namespace elevsim
