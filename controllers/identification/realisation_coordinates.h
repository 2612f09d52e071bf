#pragma once
// Two state-space realisations of one system, each in its own state
// coordinates, compared in the reference's: x_ref = T x. T comes from the two
// observability matrices of outputs both models have without feedthrough (x_c,
// theta, the gaps), O_other = O_ref T, solved in least squares, so an identified
// model can be read against the analytic car entry by entry (its dynamics, its
// force columns, its rail columns) instead of through a transfer function.
//   O = [C; C A / w; C (A / w)^2; ...], each output row scaled to unit norm and A
//   by a frequency w of the system, so that the blocks weigh alike.

#include <Eigen/Dense>

namespace elevsim {

struct RealisationComparison {
  Eigen::MatrixXd T;              // x_ref = T x_other
  double observability_fit = 0;   // |O_ref T - O_other| / |O_other|: how well one T maps the two
  double dynamics = 0;            // |T A T^-1 - A_ref| / |A_ref|
  double outputs = 0;             // the worst row of C: |c T^-1 - c_ref| / |c_ref|
  Eigen::VectorXd input_columns;  // per column of B: |T b - b_ref| / |b_ref|
};

// A_ref, B_ref, C_ref and A, B, C continuous (or discrete at one sample time),
// with the same number of states, inputs in the same order and the rows of C_ref
// and C the same outputs; frequency_rad_s: w above. Throws std::invalid_argument
// on mismatched sizes and when T is singular (the outputs do not observe every state).
RealisationComparison compare_realisations(const Eigen::MatrixXd& A_ref, const Eigen::MatrixXd& B_ref,
                                           const Eigen::MatrixXd& C_ref, const Eigen::MatrixXd& A,
                                           const Eigen::MatrixXd& B, const Eigen::MatrixXd& C, double frequency_rad_s);

}  // namespace elevsim
