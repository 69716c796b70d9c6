#pragma once
/// When a nonlinear iteration may keep the factorization of an earlier Jacobian (a chord
/// iteration) and when it must refactor: the policy behind `fluid.nonlinear.refactor_contraction`
/// and `unified.refactor_contraction`, one object per solver that lives across its steps.
///
/// contraction 0 is Newton: refactor every iteration. In (0, 1) the factorization is kept —
/// across iterations, coupling passes and steps — as long as each iteration shrinks the
/// increment by at least that factor, and redone at the next iteration once one does not, and
/// always when the step size changes (the Jacobian's mass term is 1/k; 0 for a steady solve).
///
/// The owner begins each step; core's NonlinearSolver asks refactor() before each assembly,
/// reports factored() and observes the largest increment measure of each update.

namespace fsilab {

class FactorizationReuse {
 public:
  explicit FactorizationReuse(double contraction) : contraction_(contraction) {}

  /// A step (or attempt) with step size k begins.
  void begin_step(double k) {
    k_ = k;
    refactor_ = contraction_ <= 0.0 || !factored_ || factored_k_ != k;
    previous_increment_ = 0.0;
  }
  /// Whether the coming iteration refactors.
  bool refactor() const { return refactor_; }
  /// The iteration did refactor.
  void factored() {
    factored_ = true;
    factored_k_ = k_;
  }
  /// After iteration `iteration` (0-based), whose increment measure was `increment`.
  void observe(int iteration, double increment) {
    if (contraction_ <= 0.0) return;
    refactor_ = iteration > 0 && increment > contraction_ * previous_increment_;
    previous_increment_ = increment;
  }

 private:
  double contraction_;
  bool factored_ = false, refactor_ = true;
  double k_ = 0.0, factored_k_ = 0.0, previous_increment_ = 0.0;
};

}  // namespace fsilab
