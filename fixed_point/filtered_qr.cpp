#include "fixed_point/filtered_qr.hpp"

#include <cmath>

#include "fixed_point/vector.hpp"

namespace fsilab::fixed_point {

FilteredQR filtered_qr(MPI_Comm comm, const Eigen::MatrixXd& V, double filter_tolerance) {
  const Eigen::Index rows = V.rows(), columns = V.cols();
  FilteredQR qr;
  qr.Q.resize(rows, columns);
  qr.R = Eigen::MatrixXd::Zero(columns, columns);
  Eigen::Index kept = 0;
  for (Eigen::Index j = 0; j < columns; ++j) {
    Eigen::VectorXd v = V.col(j);
    const double v_norm = std::sqrt(sum_over_ranks(comm, v.squaredNorm()));
    Eigen::VectorXd s = Eigen::VectorXd::Zero(kept);
    for (int pass = 0; pass < 2 && kept > 0; ++pass) {
      Eigen::VectorXd projection = qr.Q.leftCols(kept).transpose() * v;
      sum_over_ranks(comm, projection);
      v -= qr.Q.leftCols(kept) * projection;
      s += projection;
    }
    const double v_perp = std::sqrt(sum_over_ranks(comm, v.squaredNorm()));
    if (v_norm == 0.0 || v_perp < filter_tolerance * v_norm) {
      qr.dropped.push_back({static_cast<int>(j), v_norm == 0.0, v_norm == 0.0 ? 0.0 : v_perp / v_norm});
      continue;
    }
    qr.Q.col(kept) = v / v_perp;
    qr.R.col(kept).head(kept) = s;
    qr.R(kept, kept) = v_perp;
    qr.kept.push_back(static_cast<int>(j));
    ++kept;
  }
  qr.Q.conservativeResize(rows, kept);
  qr.R.conservativeResize(kept, kept);
  return qr;
}

}  // namespace fsilab::fixed_point
