#pragma once
/// The smallest distance between two finite point sets (d_min of the valve paper §3.6 between
/// two leaflets' boundary vertices), by comparing every pair: the sets are a leaflet's
/// boundary vertices, a few hundred, so the brute force costs less than building a tree.

#include <mpi.h>

#include <vector>

namespace fsilab {

/// min |a_i - b_j| over the points of `a` and `b` (flattened, `dim` coordinates per point);
/// infinity when either set is empty.
double point_sets_distance(const std::vector<double>& a, const std::vector<double>& b, int dim);

/// The same for sets spread over the ranks: each rank passes its share of each set
/// (collective; the result is the same on every rank).
double point_sets_distance(MPI_Comm comm, const std::vector<double>& a, const std::vector<double>& b, int dim);

}  // namespace fsilab
