#pragma once
/// The Dirichlet–Neumann fixed-point map of one step (DESIGN §3.3) over two participants
/// (participant.hpp): the flow takes the interface motion, the structure the flow's load.
///   H(x): both participants back to t^{n-1} -> the flow moves its interface by x and solves ->
///         its interface load -> the structure solves with that load -> x̃ = its interface motion.
/// The scheme (fixed_point/) iterates x = H(x) within the step; begin_step starts each step.

#include "coupling/participant.hpp"
#include "fixed_point/acceleration.hpp"

namespace fsilab::coupling {

class DirichletNeumann {
 public:
  DirichletNeumann(Participant& flow, Participant& structure) : flow_(&flow), structure_(&structure) {}

  /// Step n from t - dt to t starts from the participants' current states.
  void begin_step(long n, double t, double dt);
  /// Both participants back to the states begin_step kept (a step that failed).
  void rewind();
  /// x̃ = H(x) for the step begun.
  void apply(const InterfaceVector& x, InterfaceVector& x_tilde);
  /// H as the schemes call it; refers to this object.
  fixed_point::FixedPointMap map();

  const Participant& flow() const { return *flow_; }
  const Participant& structure() const { return *structure_; }

 private:
  Participant* flow_;
  Participant* structure_;
  InterfaceLoad load_;
};

}  // namespace fsilab::coupling
