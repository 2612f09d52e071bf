#include "controllers/tuning/ga_search.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <exception>
#include <memory>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <unordered_map>

#include "common/input_error.h"
#include "common/number_text.h"

namespace elevsim {

namespace {

// the costs of the points a generation will ask for, evaluated ahead on
// several threads; shared by every copy of the problem (pagmo copies it into
// each population)
struct CostCache {
  bool recording = false;                    // a dry run: note the points, answer 0
  std::vector<std::vector<double>> pending;  // the points of the dry run, in order
  std::unordered_map<std::string, double> costs;

  static std::string key(const std::vector<double>& x) {  // the exact bits of x
    std::string k(x.size() * sizeof(double), '\0');
    if (!x.empty()) std::memcpy(k.data(), x.data(), k.size());
    return k;
  }
};

// a dry run while it lives
struct DryRun {
  explicit DryRun(CostCache& c) : cache(c) { cache.recording = true; }
  ~DryRun() { cache.recording = false; }
  CostCache& cache;
};

struct BoxProblem {
  std::function<double(const std::vector<double>&)> cost;
  std::vector<double> lo, hi;
  std::string name;
  std::shared_ptr<CostCache> cache;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    if (cache->recording) {
      cache->pending.push_back(x);
      return {0.0};
    }
    const auto it = cache->costs.find(CostCache::key(x));
    const double c = it != cache->costs.end() ? it->second : cost(x);
    return {std::isfinite(c) ? c : 1e6};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return {lo, hi}; }
  std::string get_name() const { return name; }
};

// the pending points' costs on `threads` threads, into the cache (the first
// exception is rethrown here, as on one thread)
void evaluate_pending(CostCache& cache, const std::function<double(const std::vector<double>&)>& cost, int threads) {
  std::vector<std::vector<double>> points;
  for (auto& x : cache.pending)
    if (!cache.costs.count(CostCache::key(x))) points.push_back(std::move(x));
  cache.pending.clear();
  std::vector<double> values(points.size());
  std::atomic<size_t> next{0};
  std::vector<std::exception_ptr> errors(points.size());
  auto worker = [&] {
    for (size_t i = next++; i < points.size(); i = next++) {
      try {
        values[i] = cost(points[i]);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  const size_t n = std::min(points.size(), static_cast<size_t>(threads));
  for (size_t j = 1; j < n; ++j) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  for (size_t i = 0; i < points.size(); ++i) {
    if (errors[i]) std::rethrow_exception(errors[i]);  // the first point in order, as on one thread
    cache.costs.emplace(CostCache::key(points[i]), values[i]);
  }
}

}  // namespace

void GaOptions::validate() const {
  auto fail = [](const std::string& text) { throw InputError::about_fields(text); };
  if (population < 2) fail("{population} " + std::to_string(population) + ": must be at least 2");
  if (generations < 0) fail("{generations} " + std::to_string(generations) + ": must be non-negative");
  if (threads < 1) fail("{threads} " + std::to_string(threads) + ": must be at least 1");
  auto box = [&](double lo, double hi, const std::string& lo_field, const std::string& hi_field) {
    if (!(std::isfinite(lo) && std::isfinite(hi) && lo <= hi))  // what pagmo refuses
      fail("{" + lo_field + "} " + number_text(lo) + ", {" + hi_field + "} " + number_text(hi) +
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
  auto cache = std::make_shared<CostCache>();
  const bool ahead = opt.threads > 1;  // evaluate each generation's points ahead, on the threads
  pagmo::problem prob{BoxProblem{cost, lo, hi, problem_name, cache}};
  pagmo::algorithm algo{
      pagmo::sga(1, 0.9, 10.0, 0.1, 20.0, 2, "sbx", "polynomial", "tournament", static_cast<unsigned>(opt.seed))};
  const auto size = static_cast<pagmo::population::size_type>(opt.population);
  if (ahead) {  // the first generation's points: the same seed draws the same ones
    {
      DryRun dry(*cache);
      pagmo::population first{prob, size, static_cast<unsigned>(opt.seed)};
    }
    cache->pending.push_back(x0);
    evaluate_pending(*cache, cost, opt.threads);
  }
  pagmo::population pop{prob, size, static_cast<unsigned>(opt.seed)};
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
    if (ahead) {  // a dry run of the generation on copies: sga draws its points before it evaluates any
      {
        DryRun dry(*cache);
        pagmo::algorithm copy = algo;  // with its random engine's state
        copy.evolve(pop);
      }
      evaluate_pending(*cache, cost, opt.threads);
    }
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
