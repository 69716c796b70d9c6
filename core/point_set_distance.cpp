#include "core/point_set_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fsilab {

namespace {

/// Every rank's `local`, in rank order, on every rank.
std::vector<double> gathered(MPI_Comm comm, const std::vector<double>& local) {
  int size = 1;
  MPI_Comm_size(comm, &size);
  const int n = static_cast<int>(local.size());
  std::vector<int> counts(static_cast<std::size_t>(size)), offsets(static_cast<std::size_t>(size), 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  for (int r = 1; r < size; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
  std::vector<double> all(static_cast<std::size_t>(offsets.back() + counts.back()));
  MPI_Allgatherv(local.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, comm);
  return all;
}

}  // namespace

double point_sets_distance(const std::vector<double>& a, const std::vector<double>& b, int dim) {
  double d2 = std::numeric_limits<double>::infinity();
  const auto step = static_cast<std::size_t>(dim);
  for (std::size_t i = 0; i + step <= a.size(); i += step)
    for (std::size_t j = 0; j + step <= b.size(); j += step) {
      double s = 0.0;
      for (std::size_t k = 0; k < step; ++k) s += (a[i + k] - b[j + k]) * (a[i + k] - b[j + k]);
      d2 = std::min(d2, s);
    }
  return std::sqrt(d2);
}

double point_sets_distance(MPI_Comm comm, const std::vector<double>& a, const std::vector<double>& b, int dim) {
  return point_sets_distance(gathered(comm, a), gathered(comm, b), dim);
}

}  // namespace fsilab
