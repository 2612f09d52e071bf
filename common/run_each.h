#pragma once
// Independent pieces of work, each on a thread of its own or in turn: f(0)
// runs on the caller's thread, f(1)..f(n-1) on threads when `together`. In
// turn, the first failure stops the rest. Either way the failure of the lowest
// index is rethrown, as when they ran in turn.

#include <atomic>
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

// f(0)..f(n-1) on `jobs` threads (the caller's one of them), each index once,
// taken in order as threads come free; after a failure no new index starts,
// and the failure of the lowest index is rethrown
inline void run_pooled(size_t n, int jobs, const std::function<void(size_t)>& f) {
  std::vector<std::exception_ptr> errors(n);
  std::atomic<size_t> next{0};
  std::atomic<bool> failed{false};
  auto worker = [&] {
    for (size_t k = next++; k < n && !failed; k = next++) {
      try {
        f(k);
      } catch (...) {
        errors[k] = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> others;
  for (int j = 1; j < jobs && static_cast<size_t>(j) < n; ++j) others.emplace_back(worker);
  worker();
  for (auto& t : others) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace elevsim
