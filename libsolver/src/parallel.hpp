#pragma once
// Runs body(id) on threads threads (id 0 on the calling one), joins them, and rethrows the
// first exception any of them threw (internal).

#include <exception>
#include <thread>
#include <vector>

namespace qmcrad::solver::detail {

template <class Body>
void run_threads(unsigned threads, Body&& body) {
  std::vector<std::exception_ptr> errors(threads);
  auto guarded = [&](unsigned id) {
    try {
      body(id);
    } catch (...) {
      errors[id] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (unsigned k = 1; k < threads; ++k) pool.emplace_back(guarded, k);
  guarded(0);
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace qmcrad::solver::detail
