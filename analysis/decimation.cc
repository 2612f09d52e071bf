#include "analysis/decimation.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/input_error.h"
#include "common/number_text.h"

namespace elevsim {

double record_sample_time(const std::vector<double>& time, const std::vector<int>& lines, const std::string& file,
                          const std::string& column) {
  if (time.size() < 2) throw InputError(file + ": fewer than 2 samples in time column '" + column + "'");
  auto where = [&](size_t i) {
    return file + ":" + (i < lines.size() ? std::to_string(lines[i]) : "row " + std::to_string(i + 1)) +
           ": time column '" + column + "'";
  };
  const double first = time[1] - time[0];
  for (size_t i = 1; i < time.size(); ++i) {
    const double step = time[i] - time[i - 1];
    if (!(step > 0))
      throw InputError(where(i) + " does not increase strictly (" + number_text(time[i], 9) + " s after " +
                       number_text(time[i - 1], 9) + " s)");
    if (std::abs(step - first) > kUniformStepTolerance * first)
      throw InputError(where(i) + " is not uniform: step " + number_text(step, 9) + " s, first step " +
                       number_text(first, 9) + " s (allowed: within " + number_text(100 * kUniformStepTolerance, 9) +
                       "% of the first)");
  }
  return (time.back() - time.front()) / static_cast<double>(time.size() - 1);
}

int whole_multiple(double dt_s, double ts_s) {
  if (!(dt_s > 0 && ts_s > 0)) return 0;
  const double r = dt_s / ts_s, m = std::round(r);
  return m >= 1 && std::abs(r - m) <= kWholeMultipleTolerance * m ? static_cast<int>(m) : 0;
}

Eigen::MatrixXd block_means(const Eigen::MatrixXd& X, int m) {
  if (m < 1) throw std::invalid_argument("block_means: m = " + std::to_string(m) + " must be at least 1");
  const long n = X.rows() / m;
  Eigen::MatrixXd out(n, X.cols());
  for (long k = 0; k < n; ++k) out.row(k) = X.middleRows(k * m, m).colwise().mean();
  return out;
}

}  // namespace elevsim
