#pragma once
/// The iterate of a fixed-point iteration, split over ranks: each rank holds the values of the
/// unknowns it owns (the partitioned driver's interface displacement, the split iteration's
/// scaled (U, P)), in an order the caller chooses and keeps, and the vector knows the
/// communicator over which it is split.
///
/// Every reduction over ranks goes through the few functions declared here (preCICE's
/// utils::IntraComm::dot), so that the schemes read like their equations —
/// `omega = -omega * dot(r_old, dr) / dot(dr, dr)` — and are parallel-correct by construction.
/// Element-wise arithmetic acts on the rank-local part only and needs no communication.
///
/// Ownership: the communicator is not owned (it must outlive the vector); values are owned.
/// All ranks of the communicator must call a reduction together (they are collective).

#include <mpi.h>

#include <Eigen/Core>

namespace fsilab::fixed_point {

class Vector {
 public:
  Vector() = default;
  /// `local_size` zeros on this rank.
  Vector(MPI_Comm comm, Eigen::Index local_size);
  Vector(MPI_Comm comm, Eigen::VectorXd local_values);

  /// Zeros with the layout (communicator, local size) of `like`.
  static Vector zeros_like(const Vector& like);

  MPI_Comm comm() const { return comm_; }
  Eigen::Index local_size() const { return values_.size(); }
  Eigen::Index global_size() const;  ///< collective
  Eigen::VectorXd& local() { return values_; }
  const Eigen::VectorXd& local() const { return values_; }

  Vector& operator+=(const Vector& other);
  Vector& operator-=(const Vector& other);
  Vector& operator*=(double factor);

 private:
  MPI_Comm comm_ = MPI_COMM_NULL;
  Eigen::VectorXd values_;
};

Vector operator+(Vector a, const Vector& b);
Vector operator-(Vector a, const Vector& b);
Vector operator*(double factor, Vector a);

/// aᵀb over all ranks.
double dot(const Vector& a, const Vector& b);
/// Euclidean norm over all ranks.
double norm(const Vector& a);
/// max |a_i| over all ranks.
double max_norm(const Vector& a);
/// Whether every entry on every rank is finite (one reduction).
bool all_finite(const Vector& a);

// The reduction helpers themselves, for the schemes that reduce several numbers at once
// (IQN-ILS: Qᵀv is one reduction of m local dot products, not m reductions).
double sum_over_ranks(MPI_Comm comm, double local_value);
void sum_over_ranks(MPI_Comm comm, Eigen::Ref<Eigen::VectorXd> local_values);  ///< in place
double max_over_ranks(MPI_Comm comm, double local_value);

}  // namespace fsilab::fixed_point
