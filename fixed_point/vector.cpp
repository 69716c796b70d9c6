#include "fixed_point/vector.hpp"

#include <cassert>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace fsilab::fixed_point {

Vector::Vector(MPI_Comm comm, Eigen::Index local_size) : comm_(comm), values_(Eigen::VectorXd::Zero(local_size)) {}

Vector::Vector(MPI_Comm comm, Eigen::VectorXd local_values) : comm_(comm), values_(std::move(local_values)) {}

Vector Vector::zeros_like(const Vector& like) { return Vector(like.comm_, like.local_size()); }

Eigen::Index Vector::global_size() const {
  long long local = values_.size(), global = 0;
  MPI_Allreduce(&local, &global, 1, MPI_LONG_LONG, MPI_SUM, comm_);
  return static_cast<Eigen::Index>(global);
}

Vector& Vector::operator+=(const Vector& other) {
  assert(other.local_size() == local_size());
  values_ += other.values_;
  return *this;
}

Vector& Vector::operator-=(const Vector& other) {
  assert(other.local_size() == local_size());
  values_ -= other.values_;
  return *this;
}

Vector& Vector::operator*=(double factor) {
  values_ *= factor;
  return *this;
}

Vector operator+(Vector a, const Vector& b) { return a += b; }
Vector operator-(Vector a, const Vector& b) { return a -= b; }
Vector operator*(double factor, Vector a) { return a *= factor; }

double sum_over_ranks(MPI_Comm comm, double local_value) {
  double global = 0.0;
  MPI_Allreduce(&local_value, &global, 1, MPI_DOUBLE, MPI_SUM, comm);
  return global;
}

void sum_over_ranks(MPI_Comm comm, Eigen::Ref<Eigen::VectorXd> local_values) {
  if (local_values.size() == 0) return;
  MPI_Allreduce(MPI_IN_PLACE, local_values.data(), static_cast<int>(local_values.size()), MPI_DOUBLE, MPI_SUM, comm);
}

double max_over_ranks(MPI_Comm comm, double local_value) {
  double global = 0.0;
  MPI_Allreduce(&local_value, &global, 1, MPI_DOUBLE, MPI_MAX, comm);
  return global;
}

double dot(const Vector& a, const Vector& b) {
  assert(a.local_size() == b.local_size());
  return sum_over_ranks(a.comm(), a.local().dot(b.local()));
}

double norm(const Vector& a) { return std::sqrt(dot(a, a)); }

double max_norm(const Vector& a) {
  const double local = a.local_size() ? a.local().cwiseAbs().maxCoeff() : 0.0;
  return max_over_ranks(a.comm(), local);
}

bool all_finite(const Vector& a) {
  const double bad = a.local().allFinite() ? 0.0 : 1.0;
  return max_over_ranks(a.comm(), bad) == 0.0;
}

}  // namespace fsilab::fixed_point
