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
  // threads the cost is evaluated on, a generation at a time; the result does
  // not depend on it (the cost must be safe to call from several threads)
  int threads = 1;

  // throws an InputError (common/input_error.h) naming the field, its value and
  // its range: {population} at least 2, {generations} non-negative, each log10
  // box finite with min <= max, {threads} at least 1 (warmup_s: any; <= 0
  // leaves nothing out)
  void validate() const;
};

struct GaSearchResult {
  std::vector<double> x;    // the best point
  double cost = 0;          // its cost
  double initial_cost = 0;  // the hand-set point's cost
  int evaluations = 0;      // cost evaluations spent
};

// what a tuning returns: the tuned value (LQR weights, IM-SMC's options,
// skyhook's options), its cost J (m/s^2), the hand-set point's and the cost
// evaluations spent
template <class Tuned>
struct GaTuned {
  Tuned tuned;
  double cost = 0;
  double initial_cost = 0;
  int evaluations = 0;
};

// g with its best point turned into the tuned value by from(g.x)
template <class Tuned, class FromPoint>
GaTuned<Tuned> tuned_from(const GaSearchResult& g, FromPoint&& from) {
  return {from(g.x), g.cost, g.initial_cost, g.evaluations};
}

// minimises cost over lo <= x <= hi from x0 (inside the box); a non-finite
// cost counts as 1e6; opt.validate()s. With opt.threads > 1 each generation's
// points are found first by a dry run of the generation on a copy of the
// algorithm (sga draws them before it evaluates any), evaluated on the
// threads, and handed to the real generation: the same points, costs and
// random draws as on one thread, byte for byte
GaSearchResult ga_search(const std::function<double(const std::vector<double>&)>& cost, const std::vector<double>& lo,
                         const std::vector<double>& hi, const std::vector<double>& x0, const GaOptions& opt,
                         const std::string& problem_name);

}  // namespace elevsim
