#include "cases/crosscheck_figures.h"

#include "analysis/gnuplot.h"

namespace elevsim {

bool plot_crosscheck(const CrosscheckResult& r, const std::string& conditions, OutputFolder& out) {
  const auto& t = r.response.column("t");
  std::vector<double> diff(t.size());
  for (size_t k = 0; k < t.size(); ++k) diff[k] = r.response.columns[1][k] - r.response.columns[2][k];
  const bool drawn = plot_png(
      {{"car acceleration at the COM: engine (MuJoCo) and analytic model, same rail\n" + conditions,
        "t (s)",
        "a_com (m/s^2)",
        false,
        false,
        std::nullopt,
        {{"engine", t, r.response.column("a_engine")}, {"analytic", t, r.response.column("a_analytic")}}},
       {"difference engine - analytic", "t (s)", "m/s^2", false, false, std::nullopt, {{"difference", t, diff}}}},
      out.staged("crosscheck_response.png"));
  if (!drawn) return false;
  std::vector<double> th, e;
  for (const auto& p : r.sweep) {
    th.push_back(p.theta_max_rad);
    e.push_back(p.acceleration_nrmse);
  }
  const auto& tl = r.large.column("t");
  return plot_png(
      {{"where the linear model departs from the engine (small-angle and spring-geometry nonlinearity)\n" + conditions,
        "max |theta| (rad)",
        "acceleration NRMSE",
        true,
        true,
        std::nullopt,
        {{"NRMSE", th, e, "linespoints"}}},
       {"largest amplitude: car acceleration, first 3 s\n" + conditions,
        "t (s)",
        "a_com (m/s^2)",
        false,
        false,
        std::make_pair(0.0, 3.0),
        {{"engine", tl, r.large.column("a_engine")}, {"analytic", tl, r.large.column("a_analytic")}}}},
      out.staged("crosscheck_amplitude.png"));
}

}  // namespace elevsim
