#pragma once
/// Interface quasi-Newton with an approximation of the inverse Jacobian from a least-squares
/// model, IQN-ILS (Degroote, Bathe & Vierendeels 2009, Comput. Struct. 87, §3).
///
/// With r_k = x̃_k − x_k, iteration k ≥ 1 adds the columns
///   v = r_k − r_{k−1}  to V   and   w = x̃_k − x̃_{k−1}  to W   (newest first),
/// solves the least-squares problem  c = argmin |V c + r_k|  by a QR factorization of V
/// (filtered_qr.hpp), and updates
///   x_{k+1} = x̃_k + W c,
/// the step that would zero the residual if the residual were linear in x on span V. On a
/// linear map of dimension n the columns span the space after n differences, so the
/// iteration converges in at most n + 1 updates (n + 2 evaluations of H) in exact arithmetic.
///
/// The first iteration of a step has no column of its own: it is relaxed with
/// initial_relaxation, x_1 = x_0 + ω0 r_0, unless columns reused from past steps exist, which
/// then give a quasi-Newton step at once. What carries across steps: the columns of the last
/// reused_steps steps (Degroote's reuse q; 0 keeps none), at most max_columns in all, the
/// oldest dropped first. Each least-squares solve filters (nearly) dependent and zero columns
/// (QR2, filter_tolerance) out of V and W for good, and says so in the update's notes.

#include <deque>

#include "fixed_point/acceleration.hpp"

namespace fsilab::fixed_point {

struct IqnIlsSettings {
  double initial_relaxation = 0.1;  ///< ω0 of a first iteration without columns
  int max_columns = 100;            ///< columns used at most (preCICE max-used-iterations)
  int reused_steps = 0;             ///< q: past steps whose columns are kept
  double filter_tolerance = 1e-3;   ///< QR2 filter: drop v when |v⊥| < tol · |v|
};

class IqnIls final : public Acceleration {
 public:
  explicit IqnIls(const IqnIlsSettings& settings = {});
  std::string name() const override { return "iqn-ils"; }
  nlohmann::json settings() const override;

  void begin_step(const Vector& x0) override;
  AccelerationInfo accelerate(Vector& x, const Vector& x_tilde) override;
  /// Keeps the converged iteration's columns too.
  void end_step(const Vector& x, const Vector& x_tilde) override;

  /// values {"step", "column_steps", "column_iterations"}; vectors v_0, w_0, v_1, w_1, ...
  /// (newest first).
  CarriedState carried_state() const override;
  void restore(const CarriedState& state) override;
  void reset() override;

  int columns() const { return static_cast<int>(columns_.size()); }

 private:
  struct Column {
    Eigen::VectorXd v, w;  ///< Δr and Δx̃, rank-local
    long step;             ///< the step that made it
    int iteration;         ///< and its iteration
  };
  void add_column(const Vector& r, const Vector& x_tilde);
  void drop_expired_columns();

  IqnIlsSettings settings_;
  std::deque<Column> columns_;  ///< newest first
  long step_ = -1;              ///< the current step, counted by begin_step
  int iteration_ = 0;           ///< evaluations of H seen in this step
  Vector previous_residual_, previous_x_tilde_;
  MPI_Comm comm_ = MPI_COMM_NULL;  ///< of the interface (not owned)
};

}  // namespace fsilab::fixed_point
