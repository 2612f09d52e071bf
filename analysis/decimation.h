#pragma once
// A record's time base, and its decimation to a longer sample time.
//
// Decimation is by block means, as the engine's identification experiment
// reduces its 1 kHz record: sample k of the result is the mean of rows
// k m .. k m + m - 1. The mean is a boxcar anti-aliasing filter,
//   |H(f)| = |sin(pi f m ts) / (m sin(pi f ts))|,
// with zeros at the multiples of the new sample rate 1 / (m ts) (what would
// alias onto 0 Hz is removed) and 3.9 dB down at the new Nyquist frequency.
// It is applied to inputs and outputs alike, so the decimated record is the
// same linear system seen through the same filter.

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace elevsim {

// every step of a time column within this fraction of its first step
inline constexpr double kUniformStepTolerance = 1e-3;
// dt / ts within this fraction of a whole number counts as a whole multiple
inline constexpr double kWholeMultipleTolerance = 1e-3;

// The sample time (s) of a record's time column, its mean step. The column must
// increase strictly and every step must lie within kUniformStepTolerance of the
// first; else throws InputError naming `file`, the line (from `lines`, the file
// line of each row) and the column. Needs at least 2 samples.
double record_sample_time(const std::vector<double>& time, const std::vector<int>& lines, const std::string& file,
                          const std::string& column);

// m = dt / ts when that is a whole number m >= 1 within kWholeMultipleTolerance,
// else 0 (dt shorter than ts, or between two multiples).
int whole_multiple(double dt_s, double ts_s);

// the block means of m consecutive rows of X (rows / m of them; a partial last
// block is dropped); m = 1 returns X
Eigen::MatrixXd block_means(const Eigen::MatrixXd& X, int m);

}  // namespace elevsim
