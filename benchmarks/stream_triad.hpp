#pragma once
/// A single-thread STREAM-like triad: the memory bandwidth that bounds every
/// bandwidth-limited kernel benchmarked beside it (sparse products, assembly of large
/// systems). Header-only, so that any benchmarks/bench_*.cpp can measure it in the same run.

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <limits>
#include <vector>

namespace fsilab::bench {

struct TriadResult {
  std::size_t elements = 0;
  int repetitions = 0;
  double best_seconds = 0.0;
  double gb_per_s = 0.0;  ///< 24 bytes per element (two loads, one store), as STREAM counts
};

/// a[i] = b[i] + s c[i] over arrays far larger than any cache (the default, 3 x 256 MiB);
/// the best of `repetitions` passes, as STREAM reports.
inline TriadResult stream_triad(std::size_t elements = std::size_t(1) << 25, int repetitions = 10) {
  // Value-initialised vectors: every page is touched before the clock starts.
  std::vector<double> a(elements), b(elements, 1.0), c(elements, 2.0);
  const double s = 3.0;
  double best = std::numeric_limits<double>::infinity();
  for (int r = 0; r < repetitions; ++r) {
    const auto start = std::chrono::steady_clock::now();
    double* __restrict pa = a.data();
    const double* __restrict pb = b.data();
    const double* __restrict pc = c.data();
    for (std::size_t i = 0; i < elements; ++i) pa[i] = pb[i] + s * pc[i];
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    best = std::min(best, t);
    // Feed the result back so that no pass is dead code.
    b[r % elements] = a[(r * 7919) % elements] * 1e-30;
  }
  TriadResult result;
  result.elements = elements;
  result.repetitions = repetitions;
  result.best_seconds = best;
  result.gb_per_s = 24.0 * static_cast<double>(elements) / best * 1e-9;
  return result;
}

}  // namespace fsilab::bench
