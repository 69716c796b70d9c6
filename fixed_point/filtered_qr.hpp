#pragma once
/// QR factorization with filtering of the columns of a matrix whose rows are split over
/// ranks (the IQN-ILS residual differences V), after preCICE's impl/QRFactorization.
///
/// Columns are taken in the given order and orthogonalized against the kept ones by
/// classical Gram–Schmidt with one reorthogonalization (CGS2: two passes give orthogonality to
/// working precision; each pass is one reduction of all the projections). A column whose
/// component orthogonal to the kept ones is small, |v⊥| < filter_tolerance · |v|, is dropped
/// — the QR2 filter of Haelterman et al. (2016), preCICE's `QR2` — and so is a zero column.
/// Dropping rather than keeping a (nearly) dependent column keeps R well conditioned, so
/// the least-squares coefficients stay bounded.

#include <mpi.h>

#include <Eigen/Core>
#include <vector>

namespace fsilab::fixed_point {

struct FilteredQR {
  Eigen::MatrixXd Q;      ///< local rows × kept columns, orthonormal over all ranks
  Eigen::MatrixXd R;      ///< kept × kept, upper triangular, the same on every rank
  std::vector<int> kept;  ///< indices of the kept columns, in order
  struct Dropped {
    int column;
    bool zero;     ///< |v| = 0
    double ratio;  ///< |v⊥| / |v| (0 for a zero column)
  };
  std::vector<Dropped> dropped;
};

/// Collective over comm. V: the rank-local rows of the columns.
FilteredQR filtered_qr(MPI_Comm comm, const Eigen::MatrixXd& V, double filter_tolerance);

}  // namespace fsilab::fixed_point
