#pragma once
// Independent pieces of work, each on a thread of its own or in turn: f(0)
// runs on the caller's thread, f(1)..f(n-1) on threads when `together`. In
// turn, the first failure stops the rest. Either way the failure of the lowest
// index is rethrown, as when they ran in turn.

#include <cstddef>
#include <exception>
#include <functional>
#include <thread>
#include <vector>

namespace elevsim {

inline void run_each(size_t n, bool together, const std::function<void(size_t)>& f) {
  std::vector<std::exception_ptr> errors(n);
  auto one = [&](size_t k) {
    try {
      f(k);
    } catch (...) {
      errors[k] = std::current_exception();
    }
  };
  std::vector<std::thread> others;
  if (together)
    for (size_t k = 1; k < n; ++k) others.emplace_back(one, k);
  if (n > 0) one(0);
  for (auto& t : others) t.join();
  if (!together)
    for (size_t k = 1; k < n && !errors[0]; ++k) one(k);
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace elevsim
