#pragma once
// The genetic algorithm every tuned controller gets (paper section 7): pagmo2's
// sga (tournament selection, simulated binary crossover, polynomial mutation)
// over a box, the hand-set point in the first generation, and the best point
// seen over all generations kept (sga replaces its parents, so a generation's
// champion may be worse than an earlier one). GA-LQR and GA-SMC run it with the
// same budget (population x generations) and seeds.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace elevsim {

struct GaOptions {
  int population = 24;
  int generations = 20;
  uint64_t seed = 1;
  double log10_q_min = -4, log10_q_max = 2;  // GA-LQR: bounds of each performance weight
  double log10_r_min = -5, log10_r_max = 1;  // GA-LQR: bounds of the force weight
  double warmup_s = 2;                       // start of the training record left out of the cost (s)
  std::function<void(double)> progress;      // 0..1, per generation

  // throws an InputError (common/input_error.h) naming the field, its value and
  // its range: {population} at least 2, {generations} non-negative, each log10
  // box finite with min <= max (warmup_s: any; <= 0 leaves nothing out)
  void validate() const;
};

struct GaSearchResult {
  std::vector<double> x;    // the best point
  double cost = 0;          // its cost
  double initial_cost = 0;  // the hand-set point's cost
  int evaluations = 0;      // cost evaluations spent
};

// minimises cost over lo <= x <= hi from x0 (inside the box); a non-finite
// cost counts as 1e6; opt.validate()s
GaSearchResult ga_search(const std::function<double(const std::vector<double>&)>& cost, const std::vector<double>& lo,
                         const std::vector<double>& hi, const std::vector<double>& x0, const GaOptions& opt,
                         const std::string& problem_name);

}  // namespace elevsim
