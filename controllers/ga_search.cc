#include "controllers/ga_search.h"

#include <algorithm>
#include <cmath>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <sstream>
#include <stdexcept>

#include "common/input_error.h"

namespace elevsim {

namespace {

struct BoxProblem {
  std::function<double(const std::vector<double>&)> cost;
  std::vector<double> lo, hi;
  std::string name;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    const double c = cost(x);
    return {std::isfinite(c) ? c : 1e6};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return {lo, hi}; }
  std::string get_name() const { return name; }
};

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

void GaOptions::validate() const {
  auto fail = [](const std::string& text) { throw InputError::about_fields(text); };
  if (population < 2) fail("{population} " + std::to_string(population) + ": must be at least 2");
  if (generations < 0) fail("{generations} " + std::to_string(generations) + ": must be non-negative");
  auto box = [&](double lo, double hi, const std::string& lo_field, const std::string& hi_field) {
    if (!(std::isfinite(lo) && std::isfinite(hi) && lo <= hi))  // what pagmo refuses
      fail("{" + lo_field + "} " + number(lo) + ", {" + hi_field + "} " + number(hi) +
           ": must be finite, the minimum at most the maximum");
  };
  box(log10_q_min, log10_q_max, "log10_q_min", "log10_q_max");
  box(log10_r_min, log10_r_max, "log10_r_min", "log10_r_max");
}

GaSearchResult ga_search(const std::function<double(const std::vector<double>&)>& cost, const std::vector<double>& lo,
                         const std::vector<double>& hi, const std::vector<double>& x0, const GaOptions& opt,
                         const std::string& problem_name) {
  if (lo.size() != hi.size() || x0.size() != lo.size())
    throw std::invalid_argument("ga_search: box and start differ in size");
  opt.validate();
  pagmo::problem prob{BoxProblem{cost, lo, hi, problem_name}};
  pagmo::algorithm algo{
      pagmo::sga(1, 0.9, 10.0, 0.1, 20.0, 2, "sbx", "polynomial", "tournament", static_cast<unsigned>(opt.seed))};
  pagmo::population pop{prob, static_cast<pagmo::population::size_type>(opt.population),
                        static_cast<unsigned>(opt.seed)};
  pop.set_x(0, x0);
  GaSearchResult res;
  res.initial_cost = pop.get_f()[0][0];
  pagmo::vector_double best_x = x0;
  double best_f = res.initial_cost;
  auto keep_best = [&] {
    if (pop.champion_f()[0] < best_f) {
      best_f = pop.champion_f()[0];
      best_x = pop.champion_x();
    }
  };
  keep_best();
  long evaluations = static_cast<long>(pop.get_problem().get_fevals());
  for (int g = 0; g < opt.generations; ++g) {
    pop = algo.evolve(pop);
    keep_best();
    if (opt.progress) opt.progress(static_cast<double>(g + 1) / opt.generations);
  }
  evaluations = std::max(evaluations, static_cast<long>(pop.get_problem().get_fevals()));
  res.x = best_x;
  res.cost = best_f;
  res.evaluations = static_cast<int>(evaluations);
  return res;
}

}  // namespace elevsim
