#pragma once
/// Extrapolating predictor of the interface state: the first iterate of step n + 1 from the
/// converged states x_n, x_{n−1}, ... of the last steps (constant step size), by Lagrange
/// extrapolation of the given order:
///   order 0   x_{n+1}^0 = x_n
///   order 1   x_{n+1}^0 = 2 x_n − x_{n−1}
///   order 2   x_{n+1}^0 = 3 x_n − 3 x_{n−1} + x_{n−2}
/// A better first iterate lowers the first residual, and so the coupling iterations; for
/// explicit coupling it is the whole solution. While fewer than order + 1 states are known the
/// order drops to what they allow. The states kept are what carries across steps (restart).

#include <array>
#include <deque>

#include "coupling/interface_vector.hpp"

namespace fsilab::coupling {

/// The extrapolation of that order as weights on the newest states first (x_n, x_{n−1},
/// x_{n−2}): {1, 0, 0}, {2, −1, 0}, {3, −3, 1}. Order outside 0..2 throws.
std::array<double, 3> extrapolation_weights(int order);

class InterfacePredictor {
 public:
  explicit InterfacePredictor(int order = 1);  ///< 0, 1 or 2

  /// The converged state of the step just finished.
  void push(const InterfaceVector& x);
  /// The first iterate of the next step; requires at least one pushed state.
  InterfaceVector predict() const;

  int order() const { return order_; }
  const std::deque<InterfaceVector>& states() const { return states_; }  ///< newest first
  void restore(std::deque<InterfaceVector> states);

 private:
  int order_;
  std::deque<InterfaceVector> states_;  ///< newest first, at most order + 1
};

}  // namespace fsilab::coupling
